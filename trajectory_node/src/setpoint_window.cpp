#include "subtask/trajectory_node/setpoint_window.hpp"

#include <algorithm>
#include <cmath>

namespace subtask::trajectory_node {

SetpointWindow::SetpointWindow(const runtime::RunConfig& config)
    : steps_(config.steps()),
      size_(config.mode == dds::Mode::lockstep
                ? kWindow
                : std::clamp<std::int64_t>(std::lround(kRealtimeLead / config.plant.dt), kWindow, kMaxWindow)) {}

std::int64_t SetpointWindow::first_end() const { return std::min(size_, steps_); }

std::optional<std::int64_t> SetpointWindow::due_after(std::int64_t k) const {
  if (next_ > k + size_ / 2) return std::nullopt;
  return std::min(k + size_, steps_);
}

}  // namespace subtask::trajectory_node
