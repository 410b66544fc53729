// Private: the Simbody system of a RobotModel (pin joints, mass properties, gravity), shared by
// the reference arm and the plant. Force elements may be added before realizeTopology().
#pragma once

#include <Simbody.h>
#include <vector>

#include "subtask/robot_model.hpp"

namespace subtask::simbody {

struct SimbodySystem {
  explicit SimbodySystem(const RobotModel& model);

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Force::Gravity gravity;
  int dof;
  SimTK::Vec3 p_JE;  // E on the last body
  std::vector<SimTK::MobilizedBodyIndex> mobods;

  const SimTK::MobilizedBody& last_body() const { return matter.getMobilizedBody(mobods.back()); }
};

}  // namespace subtask::simbody
