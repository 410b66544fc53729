add_executable(controller_node main.cpp)
target_link_libraries(controller_node PRIVATE subtask::dds subtask_warnings)
