// A URDF changed the way a plant may differ from the controller's model (docs/model-error.md):
// each link's mass and inertia scaled, and a payload fixed to a link. The change is made in the
// URDF text, so every reader of the description (this project's, MuJoCo's) sees the same arm.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "subtask/robot_model.hpp"

namespace subtask {

// A rigid payload, in the frame of the link that carries it.
struct Payload {
  double mass = 0.0;               // [kg]; 0: none
  Vector3 p_LC = Vector3::Zero();  // centre of mass [m]
  Matrix3 I_C = Matrix3::Zero();   // rotational inertia about the centre of mass, link axes [kg m^2]
};

// The link a payload becomes, fixed to its carrier with the carrier's frame (so a chain that
// ends at it has the carrier's tip frame).
inline constexpr const char* kPayloadLink = "subtask_payload";

// `urdf` with the mass and inertia of each (link, factor) of `scales` multiplied by the factor
// (a link without <inertial> has none to scale), and, if payload.mass > 0, the payload as the
// link kPayloadLink fixed to `carrier`. Throws ModelError, prefixed by `source`, for text that
// is not a URDF, a link it lacks, or a URDF that already has a link named kPayloadLink.
std::string edited_urdf(const std::string& urdf, const std::string& source,
                        const std::vector<std::pair<std::string, double>>& scales, const std::string& carrier,
                        const Payload& payload);

}  // namespace subtask
