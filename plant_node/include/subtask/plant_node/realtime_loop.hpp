// The realtime plant's control loop, without middleware: each cycle it hands the state of step
// k to a SampleQueue (with step k - 1's tick), takes the answer to it from a LatestValue, checks
// the command watchdog on the wall clock and steps the device through the safety supervisor.
// Nothing in a cycle locks, allocates (a test counts its allocations) or waits on another
// thread beyond the answer window, so neither a peer that stalls nor a publisher thread held
// up in the middleware can delay it: only the device paces it.
//
// A command is fresh if it answers the state of the step it drives (its k is the tick's k).
// The loop waits for it until plant.answer_window after the cycle began (libfranka's shape: a
// real arm's state comes with its cycle, and the answer must reach it before the next one);
// then the newest command is held, as a drive holds its last setpoint, and the tick is stale.
// A simulator's state is known when it steps (Device::state_follows_step), so it is published
// a cycle early and its answer has the whole period. No new command for plant.command_timeout
// of wall time trips the supervisor's safe state.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "subtask/plant_node/device.hpp"
#include "subtask/plant_node/plant_tick.hpp"
#include "subtask/runtime/command_watchdog.hpp"
#include "subtask/runtime/latest_value.hpp"
#include "subtask/runtime/sample_queue.hpp"

namespace subtask::plant_node {

// How a realtime run went, for the node's last line on stderr.
struct RealtimeReport {
  long ticks = 0;
  std::uint64_t stale = 0;          // ticks without a fresh command
  std::uint64_t unpublished = 0;    // ticks the publisher thread had no room for (not sent)
  double longest_silence = 0.0;     // the longest wall time without a new command [s]
  double period_p50_us = 0.0, period_p99_us = 0.0, period_max_us = 0.0;
  bool device_lost = false;         // the device stopped cycling (the supervisor says why)
};

class RealtimeLoop {
 public:
  // `who` names the command's publisher in the watchdog's message ("controller_node").
  RealtimeLoop(Device& device, SafetySupervisor& safety, const runtime::RunConfig& config,
               runtime::LatestValue<runtime::JointTorque>& commands, runtime::SampleQueue<PlantTick>& ticks,
               std::string who);

  // Runs from step 0's command `first` (the answer to state 0, taken before the clock starts)
  // for the config's steps, until the supervisor's safe phase is over, or until `stop()`
  // (checked once a tick) says so. `state0` is the state published before it.
  RealtimeReport run(const runtime::JointTorque& first, const runtime::JointState& state0,
                     const std::function<bool()>& stop);
  bool stopped() const { return stopped_; }  // run() ended on stop()
  const runtime::JointTorque& held() const { return held_; }  // the last command given

 private:
  void tick(long k, Clock::time_point cycle_start, PlantTick& out);
  void publish(PlantTick& tick, long k, bool final);  // `tick` with the state of step k
  void lost(long k, Clock::time_point last, PlantTick& tick);  // the device began no cycle k

  Device& device_;
  SafetySupervisor& safety_;
  const runtime::RunConfig& config_;
  runtime::LatestValue<runtime::JointTorque>& commands_;
  runtime::SampleQueue<PlantTick>& ticks_;
  std::string who_;
  runtime::CommandWatchdog watchdog_;
  Clock::duration answer_window_;
  runtime::JointTorque held_, newest_;
  std::vector<double> periods_;  // [us], reserved for every tick
  RealtimeReport report_;
  bool stopped_ = false;
};

}  // namespace subtask::plant_node
