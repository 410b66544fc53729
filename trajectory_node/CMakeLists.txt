add_executable(trajectory_node main.cpp)
target_link_libraries(trajectory_node PRIVATE subtask::dds subtask_warnings)
