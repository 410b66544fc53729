#include "subtask/urdf_loader.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <console_bridge/console.h>
#include <map>
#include <set>
#include <sstream>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>
#include <vector>

#include "subtask/bounded_read.hpp"

namespace subtask {
namespace {

// Collects urdfdom's console messages during one parse, so they end up in our error text
// instead of on stderr.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_ += (errors_.empty() ? "" : "; ") + text;
  }
  const std::string& errors() const { return errors_; }

 private:
  std::string errors_;
};

constexpr std::size_t kMaxUrdfBytes = std::size_t{16} << 20;  // a URDF of a few arms is well under 1 MiB

// The numeric attributes urdfdom reads the chain from, with how many numbers each holds.
const std::map<std::string, std::map<std::string, int>>& numeric_attributes() {
  static const std::map<std::string, std::map<std::string, int>> table{
      {"origin", {{"xyz", 3}, {"rpy", 3}}},
      {"axis", {{"xyz", 3}}},
      {"mass", {{"value", 1}}},
      {"inertia", {{"ixx", 1}, {"ixy", 1}, {"ixz", 1}, {"iyy", 1}, {"iyz", 1}, {"izz", 1}}},
      {"limit", {{"lower", 1}, {"upper", 1}, {"effort", 1}, {"velocity", 1}}}};
  return table;
}

// Whether `text` is exactly `count` finite numbers separated by spaces.
bool finite_numbers(const char* text, int count) {
  const char* p = text;
  const char* end = text + std::strlen(text);
  for (int i = 0; i < count; ++i) {
    while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
    double x = 0.0;
    const auto [next, error] = std::from_chars(p, end, x);
    if (error != std::errc() || !std::isfinite(x)) return false;
    p = next;
  }
  while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
  return p == end;
}

// The link or joint an element belongs to, for a message: "link 'arm_3_link'".
std::string owner_of(const tinyxml2::XMLElement* e) {
  for (; e; e = e->Parent() ? e->Parent()->ToElement() : nullptr) {
    const std::string name = e->Name();
    if ((name == "link" || name == "joint") && e->Attribute("name")) return name + " '" + e->Attribute("name") + "'";
  }
  return "the robot";
}

// Checks what urdfdom would accept silently: tinyxml2 refuses nesting deeper than
// TINYXML2_MAX_ELEMENT_DEPTH (urdfdom's TinyXML recurses until the stack overflows), and every
// number must parse and be finite (urdfdom drops an <inertial> it cannot read).
void check_xml(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw ModelError(source + ": not valid XML (" + doc.ErrorStr() + ")");
  }
  std::vector<const tinyxml2::XMLElement*> todo{doc.RootElement()};
  while (!todo.empty()) {
    const tinyxml2::XMLElement* e = todo.back();
    todo.pop_back();
    if (!e) continue;
    const auto attributes = numeric_attributes().find(e->Name());
    if (attributes != numeric_attributes().end()) {
      for (const auto& [attribute, count] : attributes->second) {
        const char* value = e->Attribute(attribute.c_str());
        if (value && !finite_numbers(value, count)) {
          throw ModelError(source + ": " + owner_of(e) + ": <" + e->Name() + " " + attribute + "=\"" + value +
                           "\">: not " + (count == 1 ? "a finite number" : std::to_string(count) + " finite numbers"));
        }
      }
    }
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) todo.push_back(c);
  }
}

struct Transform {
  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();
  Transform operator*(const Transform& other) const { return {R * other.R, p + R * other.p}; }
};

Transform to_transform(const urdf::Pose& pose) {
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                pose.rotation.z);
  return {quat.normalized().toRotationMatrix(),
          Vector3(pose.position.x, pose.position.y, pose.position.z)};
}

class ChainBuilder {
 public:
  ChainBuilder(const urdf::ModelInterface& urdf, std::string source)
      : urdf_(urdf), source_(std::move(source)) {}

  RobotModel build(const UrdfChainOptions& options) {
    require_tree();
    const std::string base = options.base_link.empty() ? root_name() : options.base_link;
    const std::string tip = options.tip_link.empty() ? single_leaf(base) : options.tip_link;
    require_link(base, "base");
    require_link(tip, "tip");

    RobotModel model;
    model.name = urdf_.getName();
    model.base_link = base;
    model.tip_link = tip;

    Transform pending;  // fixed transforms since the last revolute joint (or B)
    int moving = -1;    // index of the joint whose body the current link belongs to
    for (const urdf::Joint* joint : chain(base, tip)) {
      const Transform origin = to_transform(joint->parent_to_joint_origin_transform);
      const urdf::LinkConstSharedPtr child = urdf_.getLink(joint->child_link_name);
      if (joint->type == urdf::Joint::FIXED) {
        pending = pending * origin;
        if (moving >= 0) add_inertial(*child, pending, model.joints[static_cast<std::size_t>(moving)]);
        continue;
      }
      if (joint->type != urdf::Joint::REVOLUTE) {
        fail("joint '" + joint->name + "' is " + type_name(joint->type) +
             "; only revolute and fixed joints are supported");
      }
      if (moving + 1 >= kMaxJoints) {
        fail("the chain has more than " + std::to_string(kMaxJoints) + " revolute joints");
      }
      // A joint is named in messages, the config's per-joint keys and every recorded column.
      if (joint->name.empty()) fail("a revolute joint of the chain has an empty name");
      ++moving;
      JointModel& out = model.joints[static_cast<std::size_t>(moving)];
      const Transform X = pending * origin;
      out.name = joint->name;
      out.link = joint->child_link_name;
      out.R_PJ = X.R;
      out.p_PJ = X.p;
      out.axis = Vector3(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!(out.axis.norm() > 1e-12)) fail("joint '" + joint->name + "' has a zero axis");
      out.axis.normalize();
      out.limits = limits_of(*joint);
      pending = Transform{};
      add_inertial(*child, pending, out);
    }
    model.dof = moving + 1;
    if (model.dof == 0) fail("no revolute joint between '" + base + "' and '" + tip + "'");
    for (int i = 0; i < model.dof; ++i) {
      if (!(model.joint(i).body.mass > 0.0)) {
        fail("the body moved by joint '" + model.joint(i).name +
             "' has no mass (give its link an <inertial> with mass > 0)");
      }
    }
    const Transform tool{options.R_TE, options.p_TE};
    const Transform E = pending * tool;
    model.R_JE = E.R;
    model.p_JE = E.p;
    return model;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw ModelError(source_ + ": " + what);
  }

  std::string root_name() const {
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) fail("the URDF has no root link");
    return root->name;
  }

  void require_link(const std::string& name, const char* role) const {
    if (!urdf_.getLink(name)) fail(std::string("unknown ") + role + " link '" + name + "'");
  }

  // urdfdom links a link into the tree once for every joint that names it as the child: a link
  // with two parents makes a graph that the walks below would visit exponentially often, and a
  // loop one they would never leave. One parent each, and every walk stays within the links.
  void require_tree() const {
    std::map<std::string, std::string> parent_joint;  // by child link
    for (const auto& [name, joint] : urdf_.joints_) {
      const auto [first, added] = parent_joint.emplace(joint->child_link_name, name);
      if (!added) {
        fail("link '" + joint->child_link_name + "' is the child of joints '" + first->second + "' and '" + name +
             "': a URDF is a tree");
      }
    }
  }

  // The only leaf below `base`; several leaves need an explicit tip.
  std::string single_leaf(const std::string& base) const {
    require_link(base, "base");
    std::vector<std::string> leaves;
    std::set<std::string> seen;
    std::vector<urdf::LinkConstSharedPtr> stack{urdf_.getLink(base)};
    while (!stack.empty()) {
      const urdf::LinkConstSharedPtr link = stack.back();
      stack.pop_back();
      if (!seen.insert(link->name).second) {
        fail("the links below '" + base + "' form a loop through '" + link->name + "'");
      }
      if (link->child_links.empty()) leaves.push_back(link->name);
      for (const auto& child : link->child_links) stack.push_back(child);
    }
    if (leaves.size() != 1) {
      std::string names;
      for (const auto& leaf : leaves) names += (names.empty() ? "" : ", ") + leaf;
      fail("the tree below '" + base + "' is not a chain (leaves: " + names +
           "); name the tip link");
    }
    return leaves.front();
  }

  // Joints from base to tip, walking up from the tip.
  std::vector<const urdf::Joint*> chain(const std::string& base, const std::string& tip) const {
    std::vector<const urdf::Joint*> joints;
    for (urdf::LinkConstSharedPtr link = urdf_.getLink(tip); link->name != base;) {
      const urdf::JointSharedPtr parent_joint = link->parent_joint;
      if (!parent_joint || joints.size() >= urdf_.links_.size()) {  // no parent, or a loop
        fail("link '" + tip + "' is not below link '" + base + "'");
      }
      joints.push_back(parent_joint.get());
      link = urdf_.getLink(parent_joint->parent_link_name);
    }
    return {joints.rbegin(), joints.rend()};
  }

  JointLimits limits_of(const urdf::Joint& joint) const {
    if (!joint.limits) fail("joint '" + joint.name + "' has no <limit>");
    const urdf::JointLimits& l = *joint.limits;
    if (!(l.lower < l.upper)) {
      fail("joint '" + joint.name + "' has no position range (lower " + std::to_string(l.lower) +
           " must be below upper " + std::to_string(l.upper) + ")");
    }
    if (!(l.velocity > 0.0)) fail("joint '" + joint.name + "' needs a velocity limit > 0");
    if (!(l.effort > 0.0)) fail("joint '" + joint.name + "' needs an effort limit > 0");
    return {l.lower, l.upper, l.velocity, l.effort};
  }

  // Adds a link's inertial, given the link frame in the body's joint frame, to that body.
  void add_inertial(const urdf::Link& link, const Transform& X_JL, JointModel& joint) const {
    if (!link.inertial) return;
    const urdf::Inertial& in = *link.inertial;
    if (!(in.mass > 0.0)) {
      fail("link '" + link.name + "' has non-positive mass " + std::to_string(in.mass));
    }
    Matrix3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    check_inertia(link.name, I);
    const Transform X_JC = X_JL * to_transform(in.origin);
    BodyInertia& body = joint.body;
    const double m = body.mass + in.mass;
    const Vector3 c = (body.mass * body.p_JC + in.mass * X_JC.p) / m;
    const auto shifted = [](double mass, const Vector3& d) {
      return (mass * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose())).eval();
    };
    body.I_C = body.I_C + shifted(body.mass, body.p_JC - c) +
               X_JC.R * I * X_JC.R.transpose() + shifted(in.mass, X_JC.p - c);
    body.mass = m;
    body.p_JC = c;
  }

  // A rotational inertia is physical iff its principal moments are non-negative and each is
  // at most the sum of the other two.
  void check_inertia(const std::string& link, const Matrix3& I) const {
    const Eigen::SelfAdjointEigenSolver<Matrix3> eig(I, Eigen::EigenvaluesOnly);
    const Vector3 d = eig.eigenvalues();
    const double tol = 1e-12 + 1e-9 * d.cwiseAbs().maxCoeff();
    const bool ok = d.minCoeff() >= -tol && d[0] + d[1] >= d[2] - tol;
    if (!I.allFinite() || !ok) {
      std::ostringstream msg;
      msg << "link '" << link << "' has a physically invalid inertia (principal moments "
          << d.transpose() << "; each must be >= 0 and at most the sum of the other two)";
      fail(msg.str());
    }
  }

  static std::string type_name(int type) {
    switch (type) {
      case urdf::Joint::CONTINUOUS: return "continuous";
      case urdf::Joint::PRISMATIC: return "prismatic";
      case urdf::Joint::FLOATING: return "floating";
      case urdf::Joint::PLANAR: return "planar";
      default: return "of unknown type";
    }
  }

  const urdf::ModelInterface& urdf_;
  std::string source_;
};

}  // namespace

RobotModel parse_urdf(const std::string& xml, const std::string& source,
                      const UrdfChainOptions& options) {
  check_xml(xml, source);
  urdf::ModelInterfaceSharedPtr urdf;
  {
    const CapturedLog log;
    urdf = urdf::parseURDF(xml);
    if (!urdf) {
      throw ModelError(source + ": not a valid URDF" +
                       (log.errors().empty() ? std::string() : " (" + log.errors() + ")"));
    }
  }
  return ChainBuilder(*urdf, source).build(options);
}

std::string read_urdf_file(const std::string& path) {
  try {
    return read_bounded_file(path, kMaxUrdfBytes, "URDF");
  } catch (const std::runtime_error& e) {
    throw ModelError(e.what());
  }
}

RobotModel load_urdf(const std::string& path, const UrdfChainOptions& options) {
  return parse_urdf(read_urdf_file(path), path, options);
}

}  // namespace subtask
