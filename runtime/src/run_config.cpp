#include "subtask/runtime/run_config.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <regex>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "subtask/bounded_read.hpp"
#include "subtask/dynamics.hpp"
#include "subtask/named.hpp"
#include "subtask/runtime/data_files.hpp"
#include "subtask/runtime/sha256.hpp"
#include "subtask/urdf_edit.hpp"
#include "subtask/urdf_loader.hpp"

namespace subtask::runtime {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

std::string hex_sha256(const std::string& text) {
  Sha256 h;
  h.update(text.data(), text.size());
  return h.hex_digest();
}

// The digest the start handshake compares (docs/topics.md says how to compute it).
std::string chain_digest(const std::string& urdf, const UrdfChainOptions& options) {
  std::ostringstream text;
  text << urdf << '\n' << options.base_link << '\n' << options.tip_link << '\n' << std::setprecision(17)
       << options.p_TE.x() << ' ' << options.p_TE.y() << ' ' << options.p_TE.z();
  return hex_sha256(text.str());
}

// `path` as the config means it: a relative path is taken from the config file's folder.
std::string resolved(const std::string& path, const std::string& base_dir) {
  if (!std::filesystem::path(path).is_relative()) return path;
  return (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

// The "robot" section: c.model, c.urdf_path, c.urdf_text, c.tool_offset and c.robot_digest; the
// chain as given.
UrdfChainOptions read_robot(ObjectReader robot, const std::string& base_dir, RunConfig& c) {
  c.urdf_path = resolved(robot.string("urdf", data_file("robots/lwa4d.urdf")), base_dir);
  UrdfChainOptions options;
  options.base_link = robot.string("base_link", "");
  options.tip_link = robot.string("tip_link", "");
  options.p_TE = robot.numbers("tool_offset", 3, Vector3::Zero(), -10.0, 10.0);
  robot.finish();
  c.tool_offset = options.p_TE;
  c.urdf_text = read_urdf_file(c.urdf_path);
  c.model = parse_urdf(c.urdf_text, c.urdf_path, options);
  c.robot_digest = chain_digest(c.urdf_text, options);
  return options;
}

// The plant and the controller move the same joints, in the same order.
void require_same_joints(const RobotModel& controller, const RobotModel& plant, const std::string& path) {
  for (int i = 0; i < std::max(controller.dof, plant.dof); ++i) {
    const std::string mine = i < controller.dof ? controller.joint(i).name : "(none)";
    const std::string plants = i < plant.dof ? plant.joint(i).name : "(none)";
    if (mine != plants) {
      throw ModelError(path + ": joint " + std::to_string(i + 1) + " of the plant's chain is '" + plants +
                       "', the controller's is '" + mine + "' (the plant and the controller move the same joints)");
    }
  }
}

// The "plant.robot" section: the arm the plant simulates, c.plant_model, with its description
// (c.plant.robot_description), digest and what differs from the controller's model.
void read_plant_robot(ObjectReader robot, const std::string& base_dir, const UrdfChainOptions& chain, RunConfig& c) {
  const int n = c.model.dof;
  const std::string urdf = robot.string("urdf", "");
  ObjectReader payload_reader = robot.object("payload");
  Payload payload;
  payload.mass = payload_reader.number("mass", 0.0, 0.0, 1000.0);
  payload.p_LC = payload_reader.numbers("com", 3, Vector3::Zero(), -10.0, 10.0);
  const VectorN I = payload_reader.numbers("inertia", 6, VectorN::Zero(6), -1e3, 1e3);  // ixx iyy izz ixy ixz iyz
  payload_reader.finish();
  payload.I_C << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
  const VectorN mass_scale = robot.per_joint("mass_scale", n, 1.0, 0.01, 100.0);
  robot.finish();
  const std::string path = urdf.empty() ? c.urdf_path : resolved(urdf, base_dir);
  std::vector<std::string> changes;
  if (!urdf.empty()) changes.push_back("its own URDF " + path);
  const std::string text = urdf.empty() ? c.urdf_text : read_urdf_file(path);
  // The plant's chain is the controller's by its links; a payload lengthens it by a fixed link.
  UrdfChainOptions plant_chain = chain;
  plant_chain.base_link = c.model.base_link;
  plant_chain.tip_link = c.model.tip_link;
  const RobotModel as_read = parse_urdf(text, path, plant_chain);
  require_same_joints(c.model, as_read, path);
  std::vector<std::pair<std::string, double>> scales;
  for (int i = 0; i < n; ++i) {
    if (mass_scale[i] != 1.0) scales.emplace_back(as_read.joint(i).link, mass_scale[i]);
  }
  if (!scales.empty()) {
    std::ostringstream text_of;
    text_of << "link masses and inertias scaled by [";
    for (int i = 0; i < n; ++i) text_of << (i ? ", " : "") << mass_scale[i];
    changes.push_back(text_of.str() + "]");
  }
  if (payload.mass > 0.0) {
    std::ostringstream text_of;
    text_of << "a payload of " << payload.mass << " kg at " << c.model.tip_link;
    changes.push_back(text_of.str());
    plant_chain.tip_link = kPayloadLink;
  }
  if (changes.empty()) {
    c.plant_model = c.model;
    c.plant_robot_digest = c.robot_digest;
    c.plant.robot_description = c.urdf_text;
    return;
  }
  c.plant.robot_description =
      scales.empty() && payload.mass <= 0.0 ? text : edited_urdf(text, path, scales, c.model.tip_link, payload);
  c.plant_model = parse_urdf(c.plant.robot_description, path, plant_chain);
  UrdfChainOptions digest_chain = chain;
  if (payload.mass > 0.0) digest_chain.tip_link = kPayloadLink;
  c.plant_robot_digest = chain_digest(c.plant.robot_description, digest_chain);
  for (const std::string& change : changes) c.plant_model_differs += (c.plant_model_differs.empty() ? "" : "; ") + change;
}

void read_plant(ObjectReader plant, int n, PlantParams& p, SafetyParams& safety, LoopScheduling& loop) {
  p.engine = plant.choice("engine", p.engine, {"simbody", "core", "mujoco"});
  p.dt = plant.number("dt", p.dt, 1e-6, 0.1);
  integrator_named(plant.choice("integrator", integrator_name(p.integrator),
                                {integrator_name(Integrator::rk4), integrator_name(Integrator::euler)}),
                   p.integrator);
  p.viscous = plant.per_joint("viscous", n, kNone, 0.0, 1e4);
  p.coulomb = plant.per_joint("coulomb", n, kNone, 0.0, 1e4);
  p.coulomb_velocity = plant.number("coulomb_velocity", p.coulomb_velocity, 1e-6, 10.0);
  p.disturbance = plant.per_joint("disturbance", n, kNone, 0.0, 1e4);
  p.seed = static_cast<unsigned>(plant.integer("seed", p.seed, 0, 4294967295L));
  safety.command_timeout = plant.number("command_timeout", safety.command_timeout, 1e-4, 60.0);
  const std::string on_loss = plant.choice("on_command_loss", safe_state_name(safety.on_command_loss), {"hold", "brake"});
  safety.on_command_loss = on_loss == "brake" ? SafeState::brake : SafeState::hold;
  safety.enforce_limits = plant.boolean("enforce_limits", safety.enforce_limits);
  loop.priority = static_cast<int>(plant.integer("realtime_priority", loop.priority, 0, 99));
  loop.lock_memory = plant.boolean("lock_memory", loop.lock_memory);
  loop.answer_window = plant.number("answer_window", loop.answer_window, 0.0, 0.95);
  plant.finish();
}

// The controller's own scalar gains and their fields, for the reader and for
// set_controller_gain(); the subtasks' gains come from their registry entries.
struct ScalarGain {
  const char* key;
  double lo, hi;
  double& (*field)(ControllerConfig& c);
};
constexpr ScalarGain kScalarGains[] = {
    {"kp", 0.0, 1e6, [](ControllerConfig& c) -> double& { return c.params.kp; }},
    {"kv", 0.0, 1e6, [](ControllerConfig& c) -> double& { return c.params.kv; }},
    {"sigma_threshold", 0.0, 1.0, [](ControllerConfig& c) -> double& { return c.params.damping.sigma_threshold; }},
    {"lambda_max", 0.0, 1.0, [](ControllerConfig& c) -> double& { return c.params.damping.lambda_max; }},
};

void read_controller(ObjectReader ctrl, int n, ControllerConfig& c) {
  c.subtask = ctrl.choice("subtask", c.subtask, subtask_names());
  for (const ScalarGain& g : kScalarGains) g.field(c) = ctrl.number(g.key, g.field(c), g.lo, g.hi);
  for (const SubtaskEntry& e : subtask_registry()) {
    for (const SubtaskGain& g : e.gains) c.gains.*g.field = ctrl.number(g.key, c.gains.*g.field, g.lo, g.hi);
  }
  c.params.K_N = ctrl.per_joint("K_N", n, kPaperNullSpaceGain, 0.0, 1e6);  // the one per-joint gain
  c.params.coriolis_compensation = ctrl.boolean("coriolis_compensation", c.params.coriolis_compensation);
  null_space_law_named(ctrl.choice("null_space_law", null_space_law_name(c.params.null_space_law),
                                   {null_space_law_name(NullSpaceLaw::paper), null_space_law_name(NullSpaceLaw::exact)}),
                       c.params.null_space_law);
  ctrl.finish();
}

void read_trajectory(ObjectReader traj, ClosedCurveParams& t) {
  t.duration = traj.number("duration", t.duration, 0.1, 3600.0);
  t.radius = traj.number("radius", t.radius, 0.0, 0.5);
  t.height = traj.number("height", t.height, 0.0, 0.5);
  t.tilt = traj.number("tilt_deg", t.tilt * 180.0 / M_PI, 0.0, 90.0) * M_PI / 180.0;
  const VectorN axis = traj.numbers("tilt_axis", 3, t.tilt_axis, -1.0, 1.0);
  if (axis.norm() < 1e-3) traj.fail("tilt_axis", "must not be zero");
  t.tilt_axis = axis.normalized();
  traj.finish();
}

void read_dds(ObjectReader dds, const std::string& base_dir, dds::DdsConfig& d) {
  d.profiles_file = resolved(dds.string("profiles_file", data_file("configs/dds_profiles.xml")), base_dir);
  d.profile = dds.string("profile", d.profile);
  d.domain = static_cast<int>(dds.integer("domain", d.domain, 0, 232));
  d.prefix = dds.string("prefix", d.prefix);
  d.session = dds.string("session", d.session);
  d.peer_timeout = dds.number("peer_timeout", d.peer_timeout, 0.1, 3600.0);
  d.resend_period = dds.number("resend_period", d.resend_period, 0.001, 1.0);
  d.recorders = static_cast<int>(dds.integer("recorders", d.recorders, 0, 16));
  d.realtime_priority = static_cast<int>(dds.integer("realtime_priority", d.realtime_priority, 0, 99));
  d.data_sharing = dds.boolean("data_sharing", d.data_sharing);
  d.ros2 = dds.boolean("ros2", d.ros2);
  if (d.ros2) {  // ROS 2 names: tokens of letters, digits and '_', not starting with a digit
    if (!std::regex_match(d.prefix, std::regex(R"(([A-Za-z_]\w*/)*)"))) {
      dds.fail("prefix", "'" + d.prefix + "' is not a ROS 2 namespace (dds.ros2): tokens of letters, digits and '_', each ending in '/'");
    }
  }
  if (const std::string problem = dds::session_problem(d.session, d.ros2); !problem.empty()) dds.fail("session", problem);
  d.security = dds.string("security", d.security);
  if (!d.security.empty()) d.security = resolved(d.security, base_dir);
  d.identity = dds.choice("identity", d.identity, {"", "plant", "controller", "trajectory", "recorder", "operator"});
  dds.finish();
}

// A mass matrix that is singular at q0 (a joint that moves no inertia there: its bodies' mass on
// its axis) is an arm no plant can integrate: refused, naming the joint, before any run.
void require_inertia_at_start(const RunConfig& c) {
  Kinematics kin;
  update_kinematics(c.model, c.q0, kin);
  Dynamics dynamics;
  dynamics.update(c.model, kin);
  MatrixN M;
  dynamics.mass_matrix(kin, M);
  const Eigen::SelfAdjointEigenSolver<MatrixN> eig(M);
  const double smallest = eig.eigenvalues()[0], largest = eig.eigenvalues()[c.model.dof - 1];
  if (smallest > 1e-9 * largest) return;
  int joint = 0;
  eig.eigenvectors().col(0).cwiseAbs().maxCoeff(&joint);
  std::ostringstream text;
  text << c.source << ": robot: the mass matrix at initial_q_deg is singular (eigenvalues " << smallest << " to "
       << largest << " kg m^2): joint '" << c.model.joint(joint).name
       << "' moves no inertia there, so no plant can simulate the arm (check its links' <inertial>)";
  throw ConfigError(text.str());
}

}  // namespace

constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;

long RunConfig::steps() const { return std::lround(duration / plant.dt); }

RunConfig parse_run_config(const nlohmann::json& root_json, const std::string& source,
                           const std::string& base_dir, KeyLog* log) {
  RunConfig c;
  c.source = source;
  c.config_digest = hex_sha256(root_json.dump());
  ObjectReader root(root_json, source, "", log);
  UrdfChainOptions chain;
  try {
    chain = read_robot(root.object("robot"), base_dir, c);
  } catch (const ModelError& e) {
    throw ConfigError(source + ": robot: " + e.what());
  }
  const int n = c.model.dof;
  ObjectReader plant = root.object("plant");
  try {
    read_plant_robot(plant.object("robot"), base_dir, chain, c);
  } catch (const ModelError& e) {
    throw ConfigError(source + ": plant.robot: " + e.what());
  }

  const VectorN q0_deg = root.numbers("initial_q_deg", n, VectorN::Zero(n), -360.0, 360.0);
  c.q0 = q0_deg * (M_PI / 180.0);
  for (int i = 0; i < n; ++i) {
    const JointLimits& l = c.model.joint(i).limits;
    if (c.q0[i] < l.lower || c.q0[i] > l.upper) {
      std::ostringstream range;
      range << "[" << l.lower * 180.0 / M_PI << ", " << l.upper * 180.0 / M_PI << "] deg";
      root.fail("initial_q_deg[" + std::to_string(i) + "]",
                std::to_string(q0_deg[i]) + " is outside joint '" + c.model.joint(i).name +
                    "' range " + range.str());
    }
  }
  require_inertia_at_start(c);
  c.duration = root.number("duration", c.duration, 1e-3, 3600.0);
  // The controller's task, which the trajectory's set points follow too.
  Task& task = c.controller.params.task;
  task_named(root.choice("task", task_name(task), {task_name(Task::position), task_name(Task::pose)}), task);
  read_plant(plant, n, c.plant, c.safety, c.loop);
  read_controller(root.object("controller"), n, c.controller);
  read_trajectory(root.object("trajectory"), c.trajectory);
  dds::mode_named(root.choice("mode", dds::mode_name(c.mode), {dds::mode_name(dds::Mode::lockstep), dds::mode_name(dds::Mode::realtime)}), c.mode);
  read_dds(root.object("dds"), base_dir, c.dds);
  root.finish();
  return c;
}

KeyLog run_config_keys() {
  KeyLog log;
  parse_run_config(nlohmann::json::object(), "(defaults)", ".", &log);
  return log;
}

const KeyInfo& config_key(const std::string& key_path) {
  static const KeyLog keys = run_config_keys();
  for (const KeyInfo& key : keys) {
    if (key.path == key_path) return key;
  }
  throw ConfigError(key_path + ": not a config key");
}

bool set_controller_gain(ControllerConfig& c, const std::string& name, const VectorN& values, int dof) {
  const KeyInfo& key = config_key("controller." + name);
  const bool per_joint = key.kind == "per_joint";
  if (key.kind != "number" && !per_joint) throw ConfigError(key.path + ": not a gain");
  if (values.size() != 1 && !(per_joint && values.size() == dof)) {
    throw ConfigError(key.path + ": takes 1 value" + (per_joint ? " or " + std::to_string(dof) : std::string()) +
                      ", got " + std::to_string(values.size()));
  }
  for (const double v : values) key.check(v);
  if (per_joint) {  // K_N
    c.params.K_N = values.size() == 1 ? VectorN::Constant(dof, values[0]) : values;
    return false;
  }
  for (const ScalarGain& g : kScalarGains) {
    if (name != g.key) continue;
    g.field(c) = values[0];
    return false;
  }
  for (const SubtaskEntry& e : subtask_registry()) {
    for (const SubtaskGain& g : e.gains) {
      if (name != g.key) continue;
      c.gains.*g.field = values[0];
      return true;
    }
  }
  throw ConfigError(key.path + ": not a gain");
}

RunConfig load_run_config(const std::string& path, const std::vector<std::string>& overrides) {
  std::string text;
  try {
    text = read_bounded_file(path, kMaxConfigBytes, "config");
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
  nlohmann::json root = parse_json(text, path);
  for (const std::string& o : overrides) apply_override(root, o);
  return parse_run_config(root, path, std::filesystem::path(path).parent_path().string());
}

}  // namespace subtask::runtime
