# subtask::controller_node — the controller node kit: the control law interface, the node's
# rules without middleware (ControllerLoop) and the node on DDS for any law; controller_node is
# the kit around the config's general subtask controller.
subtask_add_library(controller_node src/control_law.cpp src/controller_loop.cpp src/controller_node.cpp)
target_link_libraries(subtask_controller_node PUBLIC subtask::runtime PRIVATE subtask::dds_node)

add_executable(controller_node main.cpp)
target_link_libraries(controller_node PRIVATE subtask::controller_node subtask_warnings)
