# subtask::runtime — configs, the components of a run, recording, the in-process run.
# Shared by the CLI and the DDS nodes; no DDS here.
add_library(subtask_runtime
  src/sha256.cpp
  src/config_reader.cpp
  src/run_config.cpp
  src/components.cpp
  src/run_recorder.cpp
  src/in_process_run.cpp)
add_library(subtask::runtime ALIAS subtask_runtime)
target_include_directories(subtask_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(subtask_runtime PUBLIC subtask::core subtask::plant nlohmann_json::nlohmann_json
  PRIVATE subtask::urdf subtask_warnings)
# A config that names no robot gets the project's LWA 4D.
target_compile_definitions(subtask_runtime PRIVATE
  SUBTASK_DEFAULT_URDF="${PROJECT_SOURCE_DIR}/robots/lwa4d.urdf"
  SUBTASK_DEFAULT_DDS_PROFILES="${PROJECT_SOURCE_DIR}/configs/dds_profiles.xml")
