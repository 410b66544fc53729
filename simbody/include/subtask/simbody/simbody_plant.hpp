// The simulated arm on Simbody's forward dynamics (its articulated-body operator,
// calcAccelerationIgnoringConstraints, with its gravity force element), stepped by the shared
// fixed-step loop of FixedStepPlant (subtask/plant.hpp); registered as the engine "simbody"
// (subtask/plant_engine.hpp).
//
// The fixed-step loop is ours rather than a SimTK::Integrator: on Debian's Simbody (built with
// its checks on) stepping its Integrator and applying torque through DiscreteForces cost more
// than the four operator calls of one RK4 step.
#pragma once

#include <memory>

#include "subtask/plant.hpp"

namespace subtask::simbody {

class SimbodyPlant final : public FixedStepPlant {
 public:
  // Throws std::invalid_argument for bad parameters (dt, vector sizes).
  SimbodyPlant(const RobotModel& model, PlantParams params);
  ~SimbodyPlant() override;
  SimbodyPlant(const SimbodyPlant&) = delete;
  SimbodyPlant& operator=(const SimbodyPlant&) = delete;

 private:
  void forward_dynamics(const VectorN& q, const VectorN& qd, const VectorN& tau, VectorN& qdd) override;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace subtask::simbody
