// A run's configuration: one JSON schema for the whole system, of which each node reads its
// own section ("robot" and "initial_q_deg" are shared):
//
//   { "robot":      { "urdf", "base_link", "tip_link", "tool_offset" },
//     "initial_q_deg": [7 numbers],         "duration": s,      "task": "position" | "pose",
//     "plant":      { "engine", "dt", "integrator", "viscous", "coulomb", "coulomb_velocity",
//                     "disturbance", "seed", "command_timeout", "on_command_loss",
//                     "enforce_limits", "realtime_priority", "lock_memory",
//                     "answer_window",
//                     "robot": { "urdf", "payload": { "mass", "com", "inertia" }, "mass_scale" } },
//     "controller": { "subtask", "kp", "kv", "K_N", "k", "joint_limit_gain",
//                     "coriolis_compensation", "null_space_law", "sigma_threshold",
//                     "lambda_max" },
//     "trajectory": { "duration", "radius", "height", "tilt_deg", "tilt_axis" },
//     "mode": "lockstep" | "realtime",
//     "dds":        { "profiles_file", "profile", "domain", "prefix", "session",
//                     "peer_timeout", "resend_period", "recorders", "realtime_priority",
//                     "data_sharing", "ros2", "security", "identity" } }
//
// Every key is optional (defaults are the paper's values, its position task among them; robot.urdf defaults to the project's
// robots/lwa4d.urdf, and a relative path is taken from the config file's folder). Unknown keys,
// wrong types and out-of-range values are refused with the key's path. docs/configuration.md lists
// every field.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "subtask/dds/config.hpp"
#include "subtask/plant.hpp"
#include "subtask/safety.hpp"
#include "subtask/runtime/config_reader.hpp"
#include "subtask/runtime/loop_scheduling.hpp"
#include "subtask/subtask_controller.hpp"
#include "subtask/trajectory.hpp"

namespace subtask::runtime {

struct ControllerConfig {
  std::string subtask = "none";
  ControllerParams params;  // params.task is the run's (the config's top-level "task")
  SubtaskGains gains;
};

struct RunConfig {
  std::string source;      // the file it came from
  std::string urdf_path;   // resolved against the config file's folder
  std::string urdf_text;   // the URDF as read (recordings carry it)
  Vector3 tool_offset = Vector3::Zero();  // robot.tool_offset: E's origin in the tip link's frame [m]
  std::string robot_digest;   // SHA-256 (hex) of the URDF text and the chain it was read with
  std::string config_digest;  // SHA-256 (hex) of the config as read, overrides applied
  RobotModel model;        // the controller's model of the arm (robot)
  // The arm the plant simulates (plant.robot): the controller's model unless the plant has a
  // URDF of its own, a payload or scaled link inertials; the same joints, by name. Its URDF text
  // is plant.robot_description.
  RobotModel plant_model;
  std::string plant_robot_digest;   // as robot_digest, of the plant's URDF text and chain
  std::string plant_model_differs;  // "": the plant's model is the controller's; else how it differs
  VectorN q0;              // initial joint positions [rad], at rest
  double duration = 12.0;  // simulated time [s]
  PlantParams plant;
  SafetyParams safety;     // the plant's supervision (read from "plant")
  LoopScheduling loop;     // the plant's control loop (read from "plant")
  ControllerConfig controller;
  ClosedCurveParams trajectory;
  dds::Mode mode = dds::Mode::lockstep;
  dds::DdsConfig dds;

  long steps() const;  // duration / dt, rounded
};

// Reads and validates a config file (and the URDF it names); throws ConfigError or ModelError.
RunConfig load_run_config(const std::string& path, const std::vector<std::string>& overrides = {});
// The same from parsed JSON; relative paths resolve against `base_dir`.
// `log`, if given, receives every key the reader accepts.
RunConfig parse_run_config(const nlohmann::json& root, const std::string& source,
                           const std::string& base_dir, KeyLog* log = nullptr);

// Every key a config may hold, with its kind, range and default (read off the reader itself).
KeyLog run_config_keys();

// The key at `key_path` ("controller.kp"); throws ConfigError if the config has none.
const KeyInfo& config_key(const std::string& key_path);

// Sets the gain `name` of a running controller, a numeric key of the config's "controller"
// section ("kp", "K_N", "k", "sigma_threshold", ...: docs/configuration.md), to `values`: one
// value, or for a per-joint key one or `dof` (one sets every joint). Held to the config's range;
// throws ConfigError naming the key otherwise. Returns true when the gain is the subtask's (it
// takes effect once the subtask is made again from `c.gains`).
bool set_controller_gain(ControllerConfig& c, const std::string& name, const VectorN& values, int dof);

}  // namespace subtask::runtime
