# subtask::mujoco — the plant engine "mujoco" on Debian's MuJoCo (libmujoco-dev). The only
# library that links MuJoCo. Its CMake package names a qhull include folder Debian does not
# ship, so the library and header are found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_package(tinyxml2 REQUIRED)
subtask_add_library(mujoco src/mujoco_plant.cpp)
target_include_directories(subtask_mujoco SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(subtask_mujoco PUBLIC subtask::core PRIVATE ${MUJOCO_LIBRARY} tinyxml2::tinyxml2)
subtask_add_plant_engine(mujoco)
