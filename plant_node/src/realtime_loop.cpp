#include "subtask/plant_node/realtime_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace subtask::plant_node {
namespace {

double microseconds(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

}  // namespace

RealtimeLoop::RealtimeLoop(Device& device, SafetySupervisor& safety, const runtime::RunConfig& config,
                           runtime::LatestValue<runtime::JointTorque>& commands,
                           runtime::SampleQueue<PlantTick>& ticks, std::string who)
    : device_(device), safety_(safety), config_(config), commands_(commands), ticks_(ticks), who_(std::move(who)),
      watchdog_(config.safety.command_timeout),
      answer_window_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config.loop.answer_window * config.plant.dt))) {
  periods_.reserve(static_cast<std::size_t>(std::max(0L, config.steps())));
}

RealtimeReport RealtimeLoop::run(const runtime::JointTorque& first, const runtime::JointState& state0,
                                 const std::function<bool()>& stop) {
  held_ = first;
  // A device that misses its cycles for as long as the controller may miss its commands is lost.
  const auto patience = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(config_.safety.command_timeout + config_.plant.dt));
  // A simulator's next state is known when it steps; a real arm's comes with its next cycle.
  const bool known_at_step = device_.state_follows_step();
  PlantTick tick;
  tick.state = state0;
  Clock::time_point last = Clock::now();  // the newest cycle's start
  double period_us = 0.0;
  const auto next_cycle = [&] {
    if (!device_.wait_cycle(last + patience)) return false;
    const Clock::time_point now = Clock::now();
    period_us = microseconds(now - last);
    last = now;
    return true;
  };
  watchdog_.feed(last);
  long k = 0;
  // Each pass: once the state of step k is known, step k - 1's tick is published with it; then
  // step k is taken with the answer to that state.
  for (;; ++k) {
    const bool cycled = k == 0 || known_at_step || next_cycle();
    if (k > 0) {
      const bool done = cycled && (k >= config_.steps() || safety_.safe_phase_over(k, device_.qd()));
      publish(tick, k, done);
      if (done) break;
    }
    if (!cycled || ((k == 0 || known_at_step) && !next_cycle())) {
      lost(k, last, tick);
      ++k;
      break;
    }
    if (stop()) {
      stopped_ = true;
      break;
    }
    tick.period_us = period_us;
    this->tick(k, last, tick);
  }
  report_.ticks = k;
  report_.stale = tick.stale_commands;
  report_.unpublished = ticks_.dropped();
  if (!periods_.empty()) {
    std::sort(periods_.begin(), periods_.end());
    const auto at = [&](double p) { return periods_[static_cast<std::size_t>(p * static_cast<double>(periods_.size() - 1))]; };
    report_.period_p50_us = at(0.5);
    report_.period_p99_us = at(0.99);
    report_.period_max_us = periods_.back();
  }
  return report_;
}

void RealtimeLoop::publish(PlantTick& tick, long k, bool final) {
  tick.state = measured_state(device_, k, config_.plant.dt);
  tick.final = final;
  periods_.push_back(tick.period_us);
  ticks_.try_push(tick);
}

void RealtimeLoop::lost(long k, Clock::time_point last, PlantTick& tick) {
  const std::string fault = device_.fault();
  char silent[32];
  std::snprintf(silent, sizeof silent, "%.1f ms", microseconds(Clock::now() - last) / 1e3);
  safety_.trip(k, "step " + std::to_string(k) + ": " + device_.name() + " began no cycle for " + silent +
                      (fault.empty() ? "" : " (" + fault + ")"));
  report_.device_lost = true;
  // Step k's status names the trip; the final state is the device's last measured one.
  tick.k = k;
  tick.t = static_cast<double>(k) * config_.plant.dt;
  tick.step = PlantStepStatus{};
  describe_safety(safety_, tick);
  tick.state = measured_state(device_, k + 1, config_.plant.dt);
  tick.final = true;
  ticks_.try_push(tick);
}

void RealtimeLoop::tick(long k, Clock::time_point cycle_start, PlantTick& out) {
  bool fresh = true;  // step 0's command answers state 0; the safe state needs none
  if (k > 0 && !safety_.tripped()) {
    const double silence = watchdog_.silence(cycle_start);
    // The answer to state k, waited for until the window closes; else the newest is held.
    const Clock::time_point window_end = cycle_start + answer_window_;
    bool got = false;
    do {
      if (commands_.read(newest_) && newest_.k > held_.k) {
        held_ = newest_;
        got = true;
      }
    } while (held_.k < k && Clock::now() < window_end && commands_.wait(window_end));
    if (got) {
      report_.longest_silence = std::max(report_.longest_silence, silence);
      watchdog_.feed(cycle_start);
    }
    fresh = got && held_.k == k;
    if (watchdog_.expired(cycle_start)) {
      report_.longest_silence = std::max(report_.longest_silence, silence);
      char text[160];
      std::snprintf(text, sizeof text, "%s sent no new joint_torque for %.1f ms (plant.command_timeout %g s)",
                    who_.c_str(), 1e3 * silence, config_.safety.command_timeout);
      safety_.trip(k, "step " + std::to_string(k) + ": " + text);
    }
  }
  take_step(device_, safety_, config_.plant.dt, k, held_.tau, out);
  out.stale_commands += !fresh;
  out.jitter_us = std::abs(out.period_us - 1e6 * config_.plant.dt);
}

}  // namespace subtask::plant_node
