// Builds a RobotModel from a URDF file (urdfdom): the serial chain from a base link to a tip link.
#pragma once

#include <string>

#include "subtask/robot_model.hpp"

namespace subtask {

struct UrdfChainOptions {
  std::string base_link;          // empty: the URDF's root link
  std::string tip_link;           // empty: the single leaf link (the flange)
  Matrix3 R_TE = Matrix3::Identity();  // tool offset: E in the tip link frame
  Vector3 p_TE = Vector3::Zero();      // [m]
};

// Throws ModelError naming the file and the problem: missing file, a file over 16 MiB,
// malformed XML or XML nested deeper than 100 elements, a number that does not parse or is not
// finite (naming the link or joint and the attribute), unknown link, no chain between the
// links, an unsupported joint type, missing limits, non-positive mass, physically invalid
// inertia, more than kMaxJoints joints.
RobotModel load_urdf(const std::string& path, const UrdfChainOptions& options = {});

// The URDF file's text (ModelError if it cannot be read or is over 16 MiB).
std::string read_urdf_file(const std::string& path);

// The same from URDF text; `source` names it in error messages.
RobotModel parse_urdf(const std::string& xml, const std::string& source,
                      const UrdfChainOptions& options = {});

}  // namespace subtask
