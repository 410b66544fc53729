# The example driver (docs/drivers.md): an arm in a process of its own (udp_arm_device, on
# Simbody) and its driver on the plant node kit (udp_arm_node, which links no Simbody).
add_executable(udp_arm_device udp_arm_device.cpp)
target_link_libraries(udp_arm_device PRIVATE subtask::runtime subtask::simbody subtask_warnings)
add_executable(udp_arm_node udp_arm_node.cpp udp_arm.cpp)
target_link_libraries(udp_arm_node PRIVATE subtask::plant_node subtask_warnings)
