// A plant as its driver sees it: a device with a cycle of its own. The plant node (plant_node.hpp)
// runs every device alike: once a cycle it takes the newest command, lets the safety supervisor
// (subtask/safety.hpp) decide what the arm gets, writes that to the device and publishes the
// state the device measured. A driver for a real arm implements this interface and a factory;
// docs/drivers.md shows how.
//
// One cycle, in the order the node calls it:
//   wait_cycle(deadline)          the device's next cycle begins (a real arm: its state packet or
//                                 bus cycle; the simulated arm: the wall clock's next period in
//                                 realtime, at once in lockstep); q(), qd() are the state
//                                 measured then, which the node publishes
//   step(tau) or step_braked()    this cycle's command, through the supervisor (Arm's interface):
//                                 in realtime the answer to that state if it comes within
//                                 plant.answer_window, the last command otherwise
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "subtask/plant.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::plant_node {

using Clock = std::chrono::steady_clock;

class Device : public Arm {
 public:
  // What the device is, for messages ("the simulated arm (simbody)", "udp arm at 127.0.0.1:9000").
  virtual std::string name() const = 0;
  // Whether the device can wait for each command (a simulator, in lockstep); a real arm cannot.
  virtual bool can_lockstep() const = 0;
  // Whether step() leaves the next cycle's state in q(), qd() at once (a simulator integrates
  // the step when commanded), so that the node can publish it a cycle early; a real arm's next
  // state comes with its next cycle.
  virtual bool state_follows_step() const { return false; }
  // Realtime: blocks until the device's next cycle begins, or until `deadline`; false if the
  // device was silent until then (it has stopped cycling: the node exits kExitUnsafe naming
  // it). Lockstep: returns true at once. Never called from more than one thread.
  virtual bool wait_cycle(Clock::time_point deadline) = 0;
  // What went wrong with the device, for the message when wait_cycle() fails ("" if nothing is
  // known beyond its silence).
  virtual std::string fault() const { return ""; }
};

// Makes the device a run config asks for; throws (ConfigError, std::runtime_error) with a
// message naming what was wrong.
using DeviceFactory = std::function<std::unique_ptr<Device>(const runtime::RunConfig& config)>;

}  // namespace subtask::plant_node
