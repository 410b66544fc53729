// Bad configs are refused with the key's path and what is allowed.
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "subtask/runtime/run_config.hpp"
#include "temp_path.hpp"
#include "test_support.hpp"

namespace subtask::runtime {
namespace {

std::string error_of(const nlohmann::json& root);
std::string error_of(const std::string& json_text) {
  try {
    return error_of(parse_json(json_text, "run.json"));
  } catch (const ConfigError& e) {
    return e.what();
  }
}
std::string error_of(const char* json_text) { return error_of(std::string(json_text)); }

TEST(RunConfig, ThePaperConfigsHoldThePapersValues) {
  for (int sim = 1; sim <= 3; ++sim) {
    const RunConfig c = load_run_config(test::source_path("configs/paper_sim" + std::to_string(sim) + ".json"));
    EXPECT_EQ(c.controller.params.kp, 100.0);
    EXPECT_EQ(c.controller.params.kv, 100.0);
    EXPECT_EQ(c.controller.params.K_N, VectorN::Constant(7, 100.0));
    EXPECT_EQ(c.controller.gains.manipulability, 50.0);
    EXPECT_FALSE(c.controller.params.coriolis_compensation);
    EXPECT_NEAR(c.q0[1], -25.0 * M_PI / 180.0, 1e-15);
    EXPECT_NEAR(c.q0[3], -35.0 * M_PI / 180.0, 1e-15);
    EXPECT_EQ(c.controller.subtask, std::vector<std::string>({"none", "min_motion", "manipulability"})[sim - 1]);
  }
}

TEST(RunConfig, EveryKeyIsOptional) {
  const RunConfig c = parse_run_config(nlohmann::json::object(), "run.json", test::source_path("configs"));
  EXPECT_EQ(c.model.dof, 7);
  EXPECT_EQ(c.plant.dt, 1e-3);
  EXPECT_EQ(c.steps(), 12000);
}

TEST(RunConfig, RefusesUnknownKeysWithTheirPath) {
  EXPECT_EQ(error_of(R"({"controller": {"kq": 1}})").rfind("run.json: controller.kq: unknown key (known here: ", 0), 0u)
      << error_of(R"({"controller": {"kq": 1}})");
  EXPECT_EQ(error_of(R"({"colour": "red"})").rfind("run.json: colour: unknown key", 0), 0u);
}

TEST(RunConfig, RefusesWrongTypes) {
  EXPECT_EQ(error_of(R"({"controller": {"kp": "fast"}})"),
            "run.json: controller.kp: must be a number in [0, 1e+06], got \"fast\"");
  EXPECT_EQ(error_of(R"({"controller": {"coriolis_compensation": 1}})"),
            "run.json: controller.coriolis_compensation: must be true or false, got 1");
  EXPECT_EQ(error_of(R"({"plant": []})"), "run.json: plant must be a JSON object, got []");
  EXPECT_EQ(error_of(R"({"plant": {"seed": 1.5}})"),
            "run.json: plant.seed: must be an integer in [0, 4.29497e+09], got 1.5");
}

TEST(RunConfig, RefusesOutOfRangeValuesWithTheRange) {
  EXPECT_EQ(error_of(R"({"plant": {"dt": 0}})"),
            "run.json: plant.dt: 0 is outside the allowed range [1e-06, 0.1]");
  EXPECT_EQ(error_of(R"({"controller": {"K_N": [1, 2, 3]}})"),
            "run.json: controller.K_N: must be an array of 7 numbers in [0, 1e+06], got [1,2,3]");
  EXPECT_EQ(error_of(R"({"controller": {"K_N": [1, 2, 3, 4, 5, 6, -7]}})"),
            "run.json: controller.K_N[6]: -7 is outside the allowed range [0, 1e+06]");
  EXPECT_EQ(error_of(R"({"controller": {"subtask": "fly"}})"),
            "run.json: controller.subtask: 'fly' is not one of none, min_motion, manipulability, "
            "joint_limits");
  EXPECT_EQ(error_of(R"({"initial_q_deg": [0, -125, 0, -35, 0, 0, 0]})").rfind(
                "run.json: initial_q_deg[1]: -125.000000 is outside joint 'arm_2_joint' range [-121.467", 0),
            0u)
      << error_of(R"({"initial_q_deg": [0, -125, 0, -35, 0, 0, 0]})");
}

TEST(RunConfig, NamesABadRobotFile) {
  EXPECT_EQ(error_of(R"({"robot": {"urdf": "missing.urdf"}})"),
            "run.json: robot: " + test::source_path("configs/missing.urdf") +
                ": cannot open the URDF file");
}

// plant.robot: the plant's arm differs from the controller's model as the config says, and
// only the plant's. A payload joins the last body (its mass and centre of mass), a scale
// multiplies each body's mass and inertia; the digests tell the two models apart.
TEST(RunConfig, PlantRobotGivesThePlantAnArmOfItsOwn) {
  const std::string file = test::source_path("configs/paper_sim1.json");
  const RunConfig same = load_run_config(file);
  EXPECT_EQ(same.plant_robot_digest, same.robot_digest);
  EXPECT_EQ(same.plant_model_differs, "");
  EXPECT_EQ(same.plant.robot_description, same.urdf_text);
  const RunConfig c = load_run_config(file, {"plant.robot.payload.mass=2", "plant.robot.payload.com=[0.01,0,0.05]",
                                             "plant.robot.payload.inertia=[0.003,0.003,0.002,0,0,0]",
                                             "plant.robot.mass_scale=[1,1,1,1,1,1.5,2]"});
  EXPECT_NE(c.plant_robot_digest, c.robot_digest);
  EXPECT_EQ(c.plant_model_differs,
            "link masses and inertias scaled by [1, 1, 1, 1, 1, 1.5, 2]; a payload of 2 kg at arm_flange_link");
  EXPECT_EQ(c.model.joint(6).body.mass, same.model.joint(6).body.mass);  // the controller's is untouched
  ASSERT_EQ(c.plant_model.dof, 7);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(c.plant_model.joint(i).body.mass, same.model.joint(i).body.mass) << i;
  EXPECT_DOUBLE_EQ(c.plant_model.joint(5).body.mass, 1.5 * same.model.joint(5).body.mass);
  EXPECT_TRUE(c.plant_model.joint(5).body.I_C.isApprox(1.5 * same.model.joint(5).body.I_C, 1e-15));
  // Joint 7's body: its link twice over, and the payload at the flange (whose frame is E's).
  const BodyInertia& seven = same.model.joint(6).body;
  const double m = 2 * seven.mass + 2.0;
  EXPECT_DOUBLE_EQ(c.plant_model.joint(6).body.mass, m);
  const Vector3 payload_com = same.model.p_JE + same.model.R_JE * Vector3(0.01, 0.0, 0.05);
  EXPECT_TRUE(c.plant_model.joint(6).body.p_JC.isApprox((2 * seven.mass * seven.p_JC + 2.0 * payload_com) / m, 1e-14));
  // The tip frame, which only the controller uses, is the same.
  EXPECT_TRUE(c.plant_model.p_JE.isApprox(same.model.p_JE, 1e-15));
}

TEST(RunConfig, PlantRobotRefusesAnArmTheControllerCannotDrive) {
  const std::string urdf = test::temp_path("other.urdf");
  {
    std::ifstream in(test::source_path("robots/lwa4d.urdf"));
    std::ostringstream text;
    text << in.rdbuf();
    std::ofstream(urdf) << std::regex_replace(text.str(), std::regex("arm_3_joint"), "elbow_joint");
  }
  const std::string message = error_of(nlohmann::json{{"plant", {{"robot", {{"urdf", urdf}}}}}});
  EXPECT_EQ(message, "run.json: plant.robot: " + urdf + ": joint 3 of the plant's chain is 'elbow_joint', "
                     "the controller's is 'arm_3_joint' (the plant and the controller move the same joints)");
  std::remove(urdf.c_str());
  EXPECT_EQ(error_of(R"({"plant": {"robot": {"urdf": "missing.urdf"}}})"),
            "run.json: plant.robot: " + test::source_path("configs/missing.urdf") + ": cannot open the URDF file");
  const std::string bad_inertia = error_of(R"({"plant": {"robot": {"payload": {"mass": 1, "inertia": [-1, 1, 1, 0, 0, 0]}}}})");
  EXPECT_EQ(bad_inertia.rfind("run.json: plant.robot: ", 0), 0u) << bad_inertia;
  EXPECT_NE(bad_inertia.find("subtask_payload"), std::string::npos) << bad_inertia;
  EXPECT_EQ(error_of(R"({"plant": {"robot": {"mass_scale": 0}}})"),
            "run.json: plant.robot.mass_scale: 0 is outside the allowed range [0.01, 100]");
}

// The second body's mass lies on its joint's axis (no rotational inertia, its centre on z):
// the chain loads, but its mass matrix is singular, so no plant could integrate it.
TEST(RunConfig, RefusesAnArmWhoseMassMatrixIsSingularAtTheStart) {
  const std::string urdf = test::temp_path("point_mass.urdf");
  std::ofstream(urdf) << R"(<robot name="arm"><link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
  <link name="l1"><inertial><origin xyz="0.1 0 0"/><mass value="1"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j2" type="revolute"><origin xyz="0 0 0.2"/><parent link="l1"/><child link="l2"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="10"/></joint>
  <link name="l2"><inertial><origin xyz="0 0 0.1"/><mass value="0.5"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link></robot>)";
  const std::string message = error_of(nlohmann::json{{"robot", {{"urdf", urdf}}}});
  EXPECT_NE(message.find("robot: the mass matrix at initial_q_deg is singular"), std::string::npos) << message;
  EXPECT_NE(message.find("joint 'j2' moves no inertia there"), std::string::npos) << message;
  std::remove(urdf.c_str());
}

TEST(RunConfig, RefusesMalformedJsonAndMissingFiles) {
  EXPECT_EQ(error_of("{").rfind("run.json: not valid JSON", 0), 0u);
  const std::string overflow = error_of(R"({"duration": 1e400})");
  EXPECT_EQ(overflow.rfind("run.json: not valid JSON ([json.exception.out_of_range.406] number overflow", 0), 0u)
      << overflow;
  try {
    load_run_config("/nonexistent.json");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent.json: cannot open the config file");
  }
  try {
    load_run_config("/dev/zero");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero: more than 1 MiB: not a config file");
  }
}

// `levels` nested arrays in an unknown key: refused for its depth past kMaxJsonDepth (up to a
// 1 MiB file, 100 times past it and more), for its key within.
std::string nested(int levels) {
  const auto n = static_cast<std::size_t>(levels);
  return R"({"x": )" + std::string(n, '[') + std::string(n, ']') + "}";
}

TEST(RunConfig, RefusesNestingPastTheLimitBeforeReadingAnyKey) {
  EXPECT_EQ(error_of(nested(kMaxJsonDepth - 1)).rfind("run.json: x: unknown key", 0), 0u);
  for (const int levels : {kMaxJsonDepth, 10 * kMaxJsonDepth, 100 * kMaxJsonDepth, 500'000}) {
    EXPECT_EQ(error_of(nested(levels)), "run.json: nested deeper than 32 levels") << levels;
  }
  std::string objects;  // {"a": {"a": ... 0}}, 100,000 deep
  for (int i = 0; i < 100'000; ++i) objects += R"({"a": )";
  EXPECT_EQ(error_of(objects + "0" + std::string(100'000, '}')), "run.json: nested deeper than 32 levels");
}

TEST(RunConfig, OverridesStayWithinTheNestingLimit) {
  nlohmann::json root = nlohmann::json::object();
  std::string deep_key = "a";
  for (int i = 1; i < 100'000; ++i) deep_key += ".a";
  try {
    apply_override(root, deep_key + "=1");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("the key is nested deeper than 32 levels"), std::string::npos) << e.what();
  }
  EXPECT_THROW(apply_override(root, "plant.x=" + std::string(31, '[') + std::string(31, ']')), ConfigError);
  apply_override(root, "plant.x=" + std::string(30, '[') + std::string(30, ']'));
  EXPECT_EQ(error_of(root).rfind("run.json: plant.x: unknown key", 0), 0u) << error_of(root);
  apply_override(root, "duration=1e400");  // not JSON (past a double's range): a string
  EXPECT_EQ(root["duration"], "1e400");
  nlohmann::json null_config;
  EXPECT_THROW(apply_override(null_config, "duration=1"), ConfigError);
}

TEST(RunConfig, OverridesSetNestedKeys) {
  const RunConfig c = load_run_config(test::source_path("configs/paper_sim1.json"),
                                      {"controller.kp=25", "controller.subtask=min_motion"});
  EXPECT_EQ(c.controller.params.kp, 25.0);
  EXPECT_EQ(c.controller.subtask, "min_motion");
  EXPECT_THROW(load_run_config(test::source_path("configs/paper_sim1.json"), {"controller.kp"}),
               ConfigError);
}

TEST(RunConfig, TopicNamesGiveBackTheirSession) {
  dds::DdsConfig d;
  for (const std::string session : {"", "run-42", "a_b"}) {
    d.session = session;
    EXPECT_EQ(dds::DdsConfig{}.session_of(d.topic_name("announce"), "announce"), session);
  }
  d.ros2 = true;
  d.session = "run_42";
  EXPECT_EQ(d.session_of(d.topic_name("announce"), "announce"), "run_42");
  EXPECT_EQ(d.session_of("subtask/run_42/announce", "announce"), std::nullopt);  // no "rt/"
  const dds::DdsConfig plain;
  for (const char* other : {"other/run/announce", "subtask/run/joint_state", "subtask/a/b/announce",
                            "subtask/run/xannounce", "subtask//announce", "subtask/r n/announce", "announce"}) {
    EXPECT_EQ(plain.session_of(other, "announce"), std::nullopt) << other;
  }
}

TEST(RunConfig, Ros2NamesTopicsAsRos2AndRefusesNamesRos2Refuses) {
  const std::string paper = test::source_path("configs/paper_sim1.json");
  const RunConfig c = load_run_config(paper, {"dds.ros2=true", "dds.session=run_42"});
  EXPECT_EQ(c.dds.topic_name("joint_state"), "rt/subtask/run_42/joint_state");
  EXPECT_EQ(load_run_config(paper).dds.topic_name("joint_state"), "subtask/joint_state");
  for (const char* bad : {"dds.prefix=sub-task/", "dds.prefix=subtask", "dds.prefix=1st/", "dds.session=run-42"}) {
    try {
      load_run_config(paper, {"dds.ros2=true", bad});
      ADD_FAILURE() << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("ROS 2"), std::string::npos) << e.what();
    }
  }
}

// The accepted keys, read off the reader itself (run_config_keys()).
bool numeric(const KeyInfo& key) {
  return key.kind == "number" || key.kind == "integer" || key.kind == "per_joint" || key.kind == "numbers";
}

// {"a": {"b": value}} for the path "a.b"; an array of n copies for array-valued keys.
nlohmann::json config_with(const KeyInfo& key, double value) {
  nlohmann::json root = nlohmann::json::object();
  const nlohmann::json scalar = key.kind == "integer" ? nlohmann::json(std::llround(value)) : nlohmann::json(value);
  const nlohmann::json v =
      key.kind == "numbers" ? nlohmann::json(std::vector<nlohmann::json>(static_cast<std::size_t>(key.size), scalar))
                            : scalar;
  apply_override(root, key.path + "=" + v.dump());
  return root;
}

std::string error_of(const nlohmann::json& root) {
  try {
    parse_run_config(root, "run.json", test::source_path("configs"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(RunConfigKeys, EveryNumericKeyRefusesValuesJustOutsideItsRangeNamingTheKey) {
  int checked = 0;
  for (const KeyInfo& key : run_config_keys()) {
    if (!numeric(key)) continue;
    ++checked;
    const double step = key.kind == "integer" ? 1.0 : 1e-6 * std::max(1.0, std::abs(key.hi));
    for (double outside : {key.hi + step, key.lo - (key.kind == "integer" ? 1.0 : 1e-6 * std::max(1.0, std::abs(key.lo)))}) {
      const std::string error = error_of(config_with(key, outside));
      EXPECT_EQ(error.rfind("run.json: " + key.path, 0), 0u) << key.path << " = " << outside << ": '" << error << "'";
      EXPECT_NE(error.find("outside"), std::string::npos) << key.path << ": " << error;
    }
  }
  EXPECT_GE(checked, 20);
}

TEST(RunConfigKeys, EveryNumericKeyAcceptsBothEndsOfItsRange) {
  for (const KeyInfo& key : run_config_keys()) {
    // initial_q_deg is narrowed further by the joint limits (tested above).
    if (!numeric(key) || key.path == "initial_q_deg") continue;
    for (double end : {key.lo, key.hi}) {
      EXPECT_EQ(error_of(config_with(key, end)), "") << key.path << " = " << end;
    }
  }
}

TEST(RunConfigKeys, SafetyRelevantRangesAreTheDocumentedOnes) {
  // Widening one of these lets a config command an absurd arm; they are the spec.
  const std::map<std::string, std::pair<double, double>> spec{
      {"plant.dt", {1e-6, 0.1}},          {"duration", {1e-3, 3600}},
      {"controller.kp", {0, 1e6}},        {"controller.kv", {0, 1e6}},
      {"controller.K_N", {0, 1e6}},       {"controller.sigma_threshold", {0, 1}},
      {"controller.lambda_max", {0, 1}},  {"trajectory.radius", {0, 0.5}},
      {"trajectory.height", {0, 0.5}},    {"dds.peer_timeout", {0.1, 3600}},
      {"initial_q_deg", {-360, 360}}};
  int found = 0;
  for (const KeyInfo& key : run_config_keys()) {
    const auto it = spec.find(key.path);
    if (it == spec.end()) continue;
    ++found;
    EXPECT_EQ(key.lo, it->second.first) << key.path;
    EXPECT_EQ(key.hi, it->second.second) << key.path;
  }
  EXPECT_EQ(found, static_cast<int>(spec.size()));
}

// Every field read_controller() fills, for comparing two controllers' configs.
void expect_same_controller(const ControllerConfig& a, const ControllerConfig& b, const std::string& what) {
  EXPECT_EQ(a.subtask, b.subtask) << what;
  EXPECT_EQ(a.params.kp, b.params.kp) << what;
  EXPECT_EQ(a.params.kv, b.params.kv) << what;
  EXPECT_EQ(a.params.K_N, b.params.K_N) << what;
  EXPECT_EQ(a.params.coriolis_compensation, b.params.coriolis_compensation) << what;
  EXPECT_EQ(a.params.null_space_law, b.params.null_space_law) << what;
  EXPECT_EQ(a.params.task, b.params.task) << what;
  EXPECT_EQ(a.params.damping.sigma_threshold, b.params.damping.sigma_threshold) << what;
  EXPECT_EQ(a.params.damping.lambda_max, b.params.damping.lambda_max) << what;
  EXPECT_EQ(a.gains.manipulability, b.gains.manipulability) << what;
  EXPECT_EQ(a.gains.joint_limits, b.gains.joint_limits) << what;
}

// The gains the subtask registry's entries take, by config key.
std::map<std::string, SubtaskGain> registry_gains() {
  std::map<std::string, SubtaskGain> gains;
  for (const SubtaskEntry& e : subtask_registry()) {
    for (const SubtaskGain& g : e.gains) gains.emplace(g.key, g);
  }
  return gains;
}

// A subtask's gain is a config key from its registry entry alone: its range, and its default
// SubtaskGains' field.
TEST(RunConfigKeys, EachSubtasksGainIsTheKeyItsRegistryEntryNames) {
  const SubtaskGains defaults;
  ASSERT_EQ(registry_gains().size(), 2u);  // k (manipulability) and joint_limit_gain
  for (const auto& [name, g] : registry_gains()) {
    const KeyInfo& key = config_key("controller." + name);
    EXPECT_EQ(key.kind, "number") << name;
    EXPECT_EQ(key.lo, g.lo) << name;
    EXPECT_EQ(key.hi, g.hi) << name;
    EXPECT_EQ(key.fallback.get<double>(), defaults.*g.field) << name;
  }
}

// A running controller's gains (the C ABI's subtask_controller_set_gain) are the config's keys:
// setting each numeric key of "controller" gives what a config with that value reads.
TEST(RunConfigKeys, EveryControllerGainSetsWhatTheConfigWouldRead) {
  const RunConfig base = parse_run_config(nlohmann::json::object(), "run.json", test::source_path("configs"));
  int checked = 0;
  for (const KeyInfo& key : run_config_keys()) {
    if (key.path.rfind("controller.", 0) != 0 || !numeric(key)) continue;
    ++checked;
    const std::string name = key.path.substr(std::string("controller.").size());
    const double value = key.lo + 0.37 * std::min(key.hi - key.lo, 10.0);
    ControllerConfig set = base.controller;
    const bool subtask_gain = set_controller_gain(set, name, VectorN::Constant(1, value), 7);
    EXPECT_EQ(subtask_gain, registry_gains().count(name) == 1) << name;
    expect_same_controller(set, parse_run_config(config_with(key, value), "run.json", test::source_path("configs")).controller,
                           key.path);
    if (key.kind == "per_joint") {
      VectorN per_joint(7);
      per_joint << 1, 2, 3, 4, 5, 6, 7;
      set_controller_gain(set, name, per_joint, 7);
      nlohmann::json root = nlohmann::json::object();
      apply_override(root, key.path + "=[1,2,3,4,5,6,7]");
      expect_same_controller(set, parse_run_config(root, "run.json", test::source_path("configs")).controller, key.path);
    }
    EXPECT_THROW(set_controller_gain(set, name, VectorN::Constant(1, key.hi * 2 + 1), 7), ConfigError) << name;
    EXPECT_THROW(set_controller_gain(set, name, VectorN::Constant(1, std::nan("")), 7), ConfigError) << name;
    EXPECT_THROW(set_controller_gain(set, name, VectorN::Constant(2, value), 7), ConfigError) << name;
  }
  EXPECT_EQ(checked, 7);
  ControllerConfig c = base.controller;
  for (const char* not_a_gain : {"subtask", "coriolis_compensation", "null_space_law", "kq"}) {
    EXPECT_THROW(set_controller_gain(c, not_a_gain, VectorN::Constant(1, 1.0), 7), ConfigError) << not_a_gain;
  }
  try {
    set_controller_gain(c, "kp", VectorN::Constant(1, 2e6), 7);
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "controller.kp: 2e+06 is outside the allowed range [0, 1e+06]");
  }
}

TEST(RunConfigKeys, TheSubtaskKeyAllowsExactlyTheRegistrysSubtasks) {
  EXPECT_EQ(config_key("controller.subtask").allowed, subtask_names());
}

// The subtasks' names as the docs list them: the quoted or back-quoted words on the line of
// `file` that holds `marker`.
std::vector<std::string> listed_names(const std::string& file, const std::string& marker) {
  std::ifstream in(test::source_path(file));
  std::string line;
  while (std::getline(in, line)) {
    if (line.find(marker) == std::string::npos) continue;
    const std::string rest = line.substr(line.find(marker) + marker.size());
    std::vector<std::string> names;
    std::smatch m;
    for (auto it = rest.cbegin(); std::regex_search(it, rest.cend(), m, std::regex("[\"`]([a-z_]+)[\"`]"));
         it = m.suffix().first) {
      names.push_back(m[1]);
    }
    return names;
  }
  return {};
}

TEST(RunConfigKeys, EveryProseListOfSubtasksIsTheRegistrys) {
  EXPECT_EQ(listed_names("docs/configuration.md", "| `controller.subtask` | `none` |"), subtask_names());
  EXPECT_EQ(listed_names("c/include/subtask.h", "const char* subtask;"), subtask_names());
  EXPECT_EQ(listed_names("rust/subtask/src/controller.rs", "/// The subtask:"), subtask_names());
}

TEST(RunConfigKeys, EveryAcceptedKeyIsDocumentedInTheConfigsReadme) {
  std::ifstream file(test::source_path("docs/configuration.md"));
  std::ostringstream text;
  text << file.rdbuf();
  int checked = 0;
  for (const KeyInfo& key : run_config_keys()) {
    if (key.kind == "object") continue;
    ++checked;
    EXPECT_TRUE(text.str().find("`" + key.path + "`") != std::string::npos)
        << key.path << " is missing from docs/configuration.md";
  }
  EXPECT_GE(checked, 30);
}

}  // namespace
}  // namespace subtask::runtime
