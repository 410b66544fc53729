# `subtask`: the command-line program.
add_executable(subtask main.cpp model_command.cpp sim_command.cpp)
target_link_libraries(subtask PRIVATE subtask::urdf subtask::runtime nlohmann_json::nlohmann_json
  subtask_warnings)
