# The example driver (docs/drivers.md): an arm in a process of its own (udp_arm_device, on
# Simbody) and its driver on the plant node kit (udp_arm_node, which links no Simbody).
add_executable(udp_arm_device udp_arm_device.cpp)
target_link_libraries(udp_arm_device PRIVATE subtask::runtime subtask::plant_engines subtask_warnings)
add_executable(udp_arm_node udp_arm_node.cpp udp_arm.cpp)
target_link_libraries(udp_arm_node PRIVATE subtask::plant_node subtask_warnings)
# The same driver in C99, on the C ABI's kit (subtask_plant_node_run).
add_executable(udp_arm_driver udp_arm_driver.c)
target_link_libraries(udp_arm_driver PRIVATE subtask::c)
set_target_properties(udp_arm_driver PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(udp_arm_driver PRIVATE -Wall -Wextra -pedantic $<$<BOOL:${SUBTASK_WERROR}>:-Werror>)
if(SUBTASK_SANITIZE)  # the C++ library's UBSan checks need the C++ runtime of UBSan
  set_target_properties(udp_arm_driver PROPERTIES LINKER_LANGUAGE CXX)
endif()
