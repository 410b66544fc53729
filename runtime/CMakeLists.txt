# subtask::runtime — configs, the components of a run, the run recorder, the in-process run and
# the sweep over it.
# Shared by the CLI and the DDS nodes; no DDS and no Simbody here (a plant comes from the caller).
subtask_add_library(runtime
  src/command_line.cpp
  src/data_files.cpp
  src/python_script.cpp
  src/sha256.cpp
  src/config_reader.cpp
  src/run_config.cpp
  src/loop_scheduling.cpp
  src/components.cpp
  src/run_recorder.cpp
  src/in_process_run.cpp
  src/sweep_grid.cpp
  src/sweep.cpp)
find_package(OpenSSL REQUIRED)  # SHA-256
find_package(CLI11 2 REQUIRED)  # every program's command line
target_link_libraries(subtask_runtime PUBLIC subtask::core subtask::dds_config nlohmann_json::nlohmann_json CLI11::CLI11
  PRIVATE subtask::urdf OpenSSL::Crypto ${CMAKE_DL_LIBS})

# --version: the project's version and, in a git checkout, its revision (at every build).
set(version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp)
add_custom_target(subtask_version
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/src/version.hpp.in -DOUT=${version_header}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPROJECT_VERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${version_header}
  COMMENT "version.hpp"
  VERBATIM)
add_dependencies(subtask_runtime subtask_version)
target_include_directories(subtask_runtime PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
