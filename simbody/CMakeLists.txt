# subtask::simbody — the arm as a Simbody MultibodySystem: the reference dynamics the core is
# checked against, and the plant engine "simbody". The only library that links Simbody.
subtask_add_library(simbody src/simbody_system.cpp src/simbody_arm.cpp src/simbody_plant.cpp)
target_include_directories(subtask_simbody SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(subtask_simbody PUBLIC subtask::core PRIVATE ${Simbody_LIBRARIES})
# Debian's Simbody was built without NDEBUG; its headers crash realizeTopology() with it.
target_compile_options(subtask_simbody PRIVATE -UNDEBUG)
subtask_add_plant_engine(simbody)
