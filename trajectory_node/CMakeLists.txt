# subtask::trajectory_node — the trajectory node kit: the flow control without middleware
# (SetpointWindow) and the node on DDS for any source of set points; trajectory_node is the kit
# around the config's closed curve.
subtask_add_library(trajectory_node src/setpoint_window.cpp src/trajectory_node.cpp)
target_link_libraries(subtask_trajectory_node PUBLIC subtask::runtime PRIVATE subtask::dds_node)

add_executable(trajectory_node main.cpp)
target_link_libraries(trajectory_node PRIVATE subtask::trajectory_node subtask_warnings)
