# subtask::runtime — configs, the components of a run, the run recorder, the in-process run.
# Shared by the CLI and the DDS nodes; no DDS and no Simbody here (a plant comes from the caller).
subtask_add_library(runtime
  src/command_line.cpp
  src/data_files.cpp
  src/sha256.cpp
  src/config_reader.cpp
  src/run_config.cpp
  src/components.cpp
  src/run_recorder.cpp
  src/in_process_run.cpp)
find_package(OpenSSL REQUIRED)  # SHA-256
find_package(CLI11 2 REQUIRED)  # every program's command line
target_link_libraries(subtask_runtime PUBLIC subtask::core nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE subtask::urdf OpenSSL::Crypto ${CMAKE_DL_LIBS})

# --version: the project's version and, in a git checkout, its revision (at configure time).
set(SUBTASK_GIT_REVISION "")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} describe --always --dirty
    OUTPUT_VARIABLE SUBTASK_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)
target_include_directories(subtask_runtime PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
