// The plant's command watchdog on the wall clock: the time since the loop last took a new
// command, measured in the loop itself. A count of the loop's own ticks cannot see a silent
// controller while the loop is held elsewhere (the hazard docs/safety.md describes); wall time
// can. The loop's own stalls do not trip it: a controller that answered during the stall has a
// new command waiting when the loop wakes, and that is taken before the watchdog is asked.
#pragma once

#include <chrono>

namespace subtask::runtime {

class CommandWatchdog {
 public:
  using Clock = std::chrono::steady_clock;

  // Trips after `timeout` [s] (plant.command_timeout) without a new command.
  explicit CommandWatchdog(double timeout)
      : timeout_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout))) {}

  // A new command was taken at `now`.
  void feed(Clock::time_point now) {
    last_ = now;
    fed_ = true;
  }
  // The time since the last new command [s] (0 before the first).
  double silence(Clock::time_point now) const {
    return fed_ ? std::chrono::duration<double>(now - last_).count() : 0.0;
  }
  // Whether `timeout` has passed without a new command, once one has come.
  bool expired(Clock::time_point now) const { return fed_ && now - last_ >= timeout_; }

 private:
  Clock::duration timeout_;
  Clock::time_point last_{};
  bool fed_ = false;
};

}  // namespace subtask::runtime
