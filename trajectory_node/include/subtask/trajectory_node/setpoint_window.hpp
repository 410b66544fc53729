// The trajectory's flow control without middleware (docs/topics.md, "The trajectory's flow
// control"): task_setpoint is kept up to a window of W steps ahead of the newest joint_state, so
// the controller never waits for it, and refilled half a window at a time, so the controller
// takes set points in bursts rather than one wake-up per step. In realtime the window spans
// kRealtimeLead of wall time: a realtime controller that finds no set point holds the arm for
// the rest of the run. The node reads joint_state from refill_state() on (its step filter), so
// the plant sends it one state per refill.
#pragma once

#include <cstdint>
#include <optional>

#include "subtask/runtime/run_config.hpp"

namespace subtask::trajectory_node {

class SetpointWindow {
 public:
  static constexpr std::int64_t kWindow = 64;     // lockstep [steps]
  static constexpr double kRealtimeLead = 0.25;   // [s]; a process descheduled this long keeps up
  static constexpr std::int64_t kMaxWindow = 512;  // < the step QoS's max_samples

  explicit SetpointWindow(const runtime::RunConfig& config);

  std::int64_t size() const { return size_; }  // W [steps]
  std::int64_t next() const { return next_; }  // the first step not published yet
  bool all_published() const { return next_ == steps_; }

  // The end (exclusive) of what to publish at the start: set points 0 .. W - 1.
  std::int64_t first_end() const;
  // After joint_state k: the end (exclusive) of the set points due, once the next unpublished
  // is at most k + W/2 (up to k + W - 1); nothing otherwise. Never past the run's steps.
  std::optional<std::int64_t> due_after(std::int64_t k) const;
  // The set points before `end` are out.
  void published_until(std::int64_t end) { next_ = end; }
  // The first joint_state the node needs: the one that calls for the next refill, or once every
  // set point is out, the final state.
  std::int64_t refill_state() const { return all_published() ? steps_ : next_ - size_ / 2; }

 private:
  std::int64_t steps_;
  std::int64_t size_;
  std::int64_t next_ = 0;
};

}  // namespace subtask::trajectory_node
