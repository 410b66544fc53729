# subtask::runtime — configs, the components of a run, the run recorder, the in-process run.
# Shared by the CLI and the DDS nodes; no DDS and no Simbody here (a plant comes from the caller).
subtask_add_library(runtime
  src/sha256.cpp
  src/config_reader.cpp
  src/run_config.cpp
  src/components.cpp
  src/run_recorder.cpp
  src/in_process_run.cpp)
target_link_libraries(subtask_runtime PUBLIC subtask::core nlohmann_json::nlohmann_json
  PRIVATE subtask::urdf)
# A config that names no robot gets the project's LWA 4D.
target_compile_definitions(subtask_runtime PRIVATE
  SUBTASK_DEFAULT_URDF="${PROJECT_SOURCE_DIR}/robots/lwa4d.urdf"
  SUBTASK_DEFAULT_DDS_PROFILES="${PROJECT_SOURCE_DIR}/configs/dds_profiles.xml")
