// What the plant publishes for one step, as plain fixed-capacity data: the control loop fills it
// in without allocating, and hands it to the thread that publishes it (plant_status k and
// joint_state k + 1; docs/topics.md).
#pragma once

#include <array>
#include <cstdint>

#include "subtask/plant.hpp"
#include "subtask/plant_node/device.hpp"
#include "subtask/runtime/components.hpp"
#include "subtask/safety.hpp"

namespace subtask::plant_node {

struct PlantTick {
  std::int64_t k = 0;          // the step this tick took
  double t = 0.0;              // its simulated time k dt [s]
  PlantStepStatus step;        // what the step did
  SafeState safe_state = SafeState::none;
  bool tripped_now = false;    // the safe state began at this step
  // The supervisor's reason once tripped, else the first limit left ("" if none), bounded as
  // plant_status.message is (128 characters).
  std::array<char, 129> message{};
  std::uint64_t clamped_steps = 0;   // so far
  std::uint64_t stale_commands = 0;  // realtime: so far
  double period_us = 0.0;            // realtime: this tick's period [us]
  double jitter_us = 0.0;            // realtime: |period - dt| [us]
  VectorN tau;                       // the torque commanded for the step [N m]
  runtime::JointState state;         // the state the step reached (k + 1)
  bool final = false;                // `state` is the run's final state (joint_state.last)
};

// Fills in `tick` from the supervisor after step k (the other fields are the loop's).
void describe_safety(const SafetySupervisor& safety, PlantTick& tick);
// Step k of `device` under tau [N m] through `safety`, with plant.dt `dt` [s], into `tick`: its
// step, time, torque, status, clamped count, safety and the state reached (k + 1). The realtime
// fields are the caller's. Both protocols step with it.
void take_step(Device& device, SafetySupervisor& safety, double dt, long k, const VectorN& tau, PlantTick& tick);
// The device's newest measured state as step k's (t = k dt).
runtime::JointState measured_state(const Device& device, long k, double dt);

}  // namespace subtask::plant_node
