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
      watchdog_(config.safety.command_timeout) {
  periods_.reserve(static_cast<std::size_t>(std::max(0L, config.steps())));
}

RealtimeReport RealtimeLoop::run(const runtime::JointTorque& first, const runtime::JointState& state0,
                                 const std::function<bool()>& stop) {
  held_ = first;
  // A device that misses its cycles for as long as the controller may miss its commands is lost.
  const auto patience = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(config_.safety.command_timeout + config_.plant.dt));
  PlantTick tick;
  tick.state = state0;
  Clock::time_point last = Clock::now();
  watchdog_.feed(last);
  long k = 0;
  for (; k < config_.steps() && !safety_.safe_phase_over(k, device_.qd()); ++k) {
    if (stop()) {
      stopped_ = true;
      break;
    }
    if (!device_.wait_cycle(last + patience)) {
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
      ++k;
      break;
    }
    const Clock::time_point now = Clock::now();
    tick.period_us = microseconds(now - last);
    last = now;
    this->tick(k, now, tick);
    tick.final = k + 1 >= config_.steps() || safety_.safe_phase_over(k + 1, device_.qd());
    periods_.push_back(tick.period_us);
    ticks_.try_push(tick);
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

void RealtimeLoop::tick(long k, Clock::time_point now, PlantTick& out) {
  bool fresh = true;  // step 0's command answers state 0; the safe state needs none
  if (k > 0 && !safety_.tripped()) {
    const double silence = watchdog_.silence(now);
    const bool got = commands_.read(newest_) && newest_.k > held_.k;
    if (got) {
      held_ = newest_;
      report_.longest_silence = std::max(report_.longest_silence, silence);
      watchdog_.feed(now);
    }
    fresh = got && held_.k == k;
    if (watchdog_.expired(now)) {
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
