# subtask::controller_node — the controller node's rules without middleware (ControllerLoop);
# controller_node is the loop on DDS.
subtask_add_library(controller_node src/controller_loop.cpp)
target_link_libraries(subtask_controller_node PUBLIC subtask::runtime)

add_executable(controller_node main.cpp)
target_link_libraries(controller_node PRIVATE subtask::controller_node subtask::dds subtask_warnings)
