# subtask::core — Eigen only: model, kinematics, dynamics, the subtask controller, subtasks,
# trajectory, plant and its safety supervision.
subtask_add_library(core
  src/bounded_read.cpp
  src/kinematics.cpp
  src/manipulability.cpp
  src/dynamics.cpp
  src/plant.cpp
  src/plant_engine.cpp
  src/pseudo_inverse.cpp
  src/safety.cpp
  src/subtask.cpp
  src/subtask_controller.cpp
  src/task.cpp
  src/trajectory.cpp)
target_link_libraries(subtask_core PUBLIC Eigen3::Eigen)

# subtask::urdf — builds a RobotModel from URDF through urdfdom (kept out of the math core), and
# edits a URDF's inertials (a plant that differs from the controller's model).
subtask_add_library(urdf src/urdf_loader.cpp src/urdf_edit.cpp)
# tinyxml2 checks the XML first: its depth limit and every number urdfdom would read.
find_package(tinyxml2 REQUIRED)
target_link_libraries(subtask_urdf PUBLIC subtask::core PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2)
