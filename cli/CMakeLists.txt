# `subtask`: the command-line program.
add_executable(subtask main.cpp model_command.cpp sim_command.cpp run_command.cpp set_subtask_command.cpp record_command.cpp
  recording_commands.cpp plot_command.cpp sweep_command.cpp view_command.cpp live_feed.cpp arm_frames.cpp child_processes.cpp shm_cleanup.cpp security_command.cpp)
target_link_libraries(subtask PRIVATE subtask::urdf subtask::runtime subtask::plant_engines subtask::dds_recording subtask::web nlohmann_json::nlohmann_json
  subtask_warnings)
# `subtask run` starts the nodes from beside itself.
add_dependencies(subtask plant_node controller_node trajectory_node)
