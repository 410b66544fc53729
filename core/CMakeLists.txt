# subtask::core — Eigen only: model, kinematics, dynamics (and, later, controller and subtasks).
add_library(subtask_core
  src/kinematics.cpp
  src/manipulability.cpp
  src/dynamics.cpp
  src/pseudo_inverse.cpp
  src/subtask.cpp
  src/subtask_controller.cpp
  src/trajectory.cpp)
add_library(subtask::core ALIAS subtask_core)
target_include_directories(subtask_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(subtask_core PUBLIC Eigen3::Eigen PRIVATE subtask_warnings)
set_target_properties(subtask_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# subtask::urdf — builds a RobotModel from URDF through urdfdom (kept out of the math core).
add_library(subtask_urdf src/urdf_loader.cpp)
add_library(subtask::urdf ALIAS subtask_urdf)
target_link_libraries(subtask_urdf PUBLIC subtask::core PRIVATE urdfdom::urdfdom_model subtask_warnings)
set_target_properties(subtask_urdf PROPERTIES POSITION_INDEPENDENT_CODE ON)
