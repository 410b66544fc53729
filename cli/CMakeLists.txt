# `subtask`: the command-line program.
add_executable(subtask main.cpp model_command.cpp)
target_link_libraries(subtask PRIVATE subtask::urdf nlohmann_json::nlohmann_json subtask_warnings)
