// The simulated arm on MuJoCo's forward dynamics, a third engine independent of the core and of
// Simbody: MuJoCo compiles the run's URDF itself (PlantParams::robot_description), the torque
// goes in through qfrc_applied, and mj_forward's qacc is stepped by the shared fixed-step loop of
// FixedStepPlant (subtask/plant.hpp), as the other engines are. Registered as the engine
// "mujoco" (subtask/plant_engine.hpp).
//
// The model is the URDF's and nothing else: inertials taken as given (no balancing, none from
// geometry), no link merged away, and MuJoCo's constraints (joint limits, contacts, joint
// friction loss) and passive forces (the URDF's damping) off. Friction is the plant's own
// (plant.viscous, plant.coulomb), as on every engine. docs/controller.md, "The plant".
#pragma once

#include <memory>

#include "subtask/plant.hpp"

namespace subtask::mujoco {

class MujocoPlant final : public FixedStepPlant {
 public:
  // Throws ModelError naming the problem when MuJoCo cannot compile params.robot_description
  // or it is not the model's chain (a joint missing or not a hinge, a moving joint the chain
  // lacks); std::invalid_argument for bad parameters (dt, vector sizes).
  MujocoPlant(const RobotModel& model, PlantParams params);
  ~MujocoPlant() override;
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

 private:
  // Throws std::domain_error for a non-finite state, which MuJoCo would silently reset.
  void forward_dynamics(const VectorN& q, const VectorN& qd, const VectorN& tau, VectorN& qdd) override;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace subtask::mujoco
