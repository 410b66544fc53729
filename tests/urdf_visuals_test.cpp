// Both arms' <visual> shapes against their kinematics, so that a viewer posing the URDF
// (Foxglove's 3-D panel, from a recording's robot.urdf) draws the arm the controller moves: each
// link's cylinders span its joint-to-joint segments (an axis from the link's origin to each
// child joint's origin) and house its joint (a cylinder on the joint's axis, centred on it).
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace {

struct Cylinder {
  Eigen::Vector3d a, b;  // the axis' ends in the link frame [m]
  double radius;         // [m]
};

Eigen::Vector3d vec(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

std::vector<Cylinder> cylinders(const urdf::Link& link) {
  std::vector<Cylinder> out;
  for (const auto& visual : link.visual_array) {
    const auto c = std::dynamic_pointer_cast<urdf::Cylinder>(visual->geometry);
    if (!c) continue;
    const auto& r = visual->origin.rotation;
    const Eigen::Vector3d half = Eigen::Quaterniond(r.w, r.x, r.y, r.z) * Eigen::Vector3d(0, 0, c->length / 2);
    const Eigen::Vector3d centre = vec(visual->origin.position);
    out.push_back({centre - half, centre + half, c->radius});
  }
  return out;
}

// Whether a cylinder's axis runs from `from` to `to` (either way round), to 1e-9 m.
bool spans(const std::vector<Cylinder>& shapes, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  for (const auto& c : shapes) {
    if (((c.a - from).norm() < 1e-9 && (c.b - to).norm() < 1e-9) ||
        ((c.a - to).norm() < 1e-9 && (c.b - from).norm() < 1e-9)) {
      return true;
    }
  }
  return false;
}

// Whether a cylinder is centred on the link's origin with its axis along `axis`.
bool houses(const std::vector<Cylinder>& shapes, const Eigen::Vector3d& axis) {
  for (const auto& c : shapes) {
    if ((c.a + c.b).norm() < 1e-9 && (c.b - c.a).normalized().cross(axis.normalized()).norm() < 1e-9) return true;
  }
  return false;
}

void check_visuals(const std::string& file) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(std::string(SUBTASK_SOURCE_DIR) + "/robots/" + file);
  ASSERT_TRUE(model) << file;
  int segments = 0;
  for (const auto& [name, link] : model->links_) {
    const std::vector<Cylinder> shapes = cylinders(*link);
    for (const auto& c : shapes) EXPECT_TRUE(c.radius > 0 && c.radius <= 0.1) << name << ": radius " << c.radius;
    for (const auto& visual : link->visual_array) {
      ASSERT_TRUE(visual->material) << name << ": a visual without a material";
      EXPECT_GT(visual->material->color.a, 0.0) << name << ": material " << visual->material->name;
    }
    for (const auto& joint : link->child_joints) {
      const Eigen::Vector3d to = vec(joint->parent_to_joint_origin_transform.position);
      if (to.norm() == 0.0) continue;  // the next joint sits on this one
      EXPECT_TRUE(spans(shapes, Eigen::Vector3d::Zero(), to)) << name << ": no cylinder spans it to " << joint->name;
      ++segments;
    }
    if (link->parent_joint && link->parent_joint->type == urdf::Joint::REVOLUTE) {
      EXPECT_TRUE(houses(shapes, vec(link->parent_joint->axis))) << name << ": no housing on " << link->parent_joint->name;
    }
  }
  EXPECT_GE(segments, 4) << file;
}

TEST(UrdfVisuals, Lwa4dLinksSpanTheirJointToJointSegments) { check_visuals("lwa4d.urdf"); }

TEST(UrdfVisuals, PandaLinksSpanTheirJointToJointSegments) { check_visuals("panda.urdf"); }

}  // namespace
