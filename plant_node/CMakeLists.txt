# subtask::plant — the Simbody arm (reference dynamics and, later, the simulated plant).
add_library(subtask_plant src/simbody_system.cpp src/simbody_arm.cpp src/simbody_plant.cpp)
add_library(subtask::plant ALIAS subtask_plant)
target_include_directories(subtask_plant PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_include_directories(subtask_plant SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(subtask_plant PUBLIC subtask::core PRIVATE ${Simbody_LIBRARIES} subtask_warnings)
# Debian's Simbody was built without NDEBUG; its headers crash realizeTopology() with it.
target_compile_options(subtask_plant PRIVATE -UNDEBUG)

add_executable(plant_node main.cpp)
target_link_libraries(plant_node PRIVATE subtask::dds subtask_warnings)
