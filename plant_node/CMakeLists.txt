add_executable(plant_node main.cpp)
target_link_libraries(plant_node PRIVATE subtask::dds subtask::simbody subtask_warnings)
