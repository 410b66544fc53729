# subtask::plant_node — the plant node kit: the device interface, the simulated arm as a device,
# the realtime loop (no middleware) and the plant node on DDS for any device. A driver links it
# and supplies a device and a factory; plant_node is the kit around the simulated arm.
subtask_add_library(plant_node src/plant_tick.cpp src/realtime_loop.cpp src/simulated_arm.cpp src/callback_device.cpp
  src/plant_node.cpp)
target_link_libraries(subtask_plant_node PUBLIC subtask::dds_node)

add_executable(plant_node main.cpp)
target_link_libraries(plant_node PRIVATE subtask::plant_node subtask::plant_engines subtask_warnings)
