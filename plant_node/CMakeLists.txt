# subtask::plant — the Simbody arm: the reference dynamics and the simulated plant.
subtask_add_library(plant src/simbody_system.cpp src/simbody_arm.cpp src/simbody_plant.cpp)
target_include_directories(subtask_plant SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(subtask_plant PUBLIC subtask::core PRIVATE ${Simbody_LIBRARIES})
# Debian's Simbody was built without NDEBUG; its headers crash realizeTopology() with it.
target_compile_options(subtask_plant PRIVATE -UNDEBUG)

add_executable(plant_node main.cpp)
target_link_libraries(plant_node PRIVATE subtask::dds subtask_warnings)
