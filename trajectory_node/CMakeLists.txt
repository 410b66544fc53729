# subtask::trajectory_node — the trajectory's flow control without middleware (SetpointWindow);
# trajectory_node streams the curve on DDS through it.
subtask_add_library(trajectory_node src/setpoint_window.cpp)
target_link_libraries(subtask_trajectory_node PUBLIC subtask::runtime)

add_executable(trajectory_node main.cpp)
target_link_libraries(trajectory_node PRIVATE subtask::trajectory_node subtask::dds subtask_warnings)
