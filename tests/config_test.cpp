// Bad configs are refused with the key's path and what is allowed.
#include "subtask/runtime/run_config.hpp"
#include "test_support.hpp"

namespace subtask::runtime {
namespace {

std::string error_of(const std::string& json_text) {
  try {
    parse_run_config(parse_json(json_text, "run.json"), "run.json", test::source_path("configs"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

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

TEST(RunConfig, RefusesMalformedJsonAndMissingFiles) {
  EXPECT_EQ(error_of("{").rfind("run.json: not valid JSON", 0), 0u);
  try {
    load_run_config("/nonexistent.json");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent.json: cannot open the config file");
  }
}

TEST(RunConfig, OverridesSetNestedKeys) {
  const RunConfig c = load_run_config(test::source_path("configs/paper_sim1.json"),
                                      {"controller.kp=25", "controller.subtask=min_motion"});
  EXPECT_EQ(c.controller.params.kp, 25.0);
  EXPECT_EQ(c.controller.subtask, "min_motion");
  EXPECT_THROW(load_run_config(test::source_path("configs/paper_sim1.json"), {"controller.kp"}),
               ConfigError);
}

}  // namespace
}  // namespace subtask::runtime
