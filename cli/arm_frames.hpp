// The arm's shape over a recorded run, for `subtask plot`'s arm figure: the chain rebuilt from
// the recording's own robot description (recording/robot_description.hpp) and posed by the
// core's FK at the recorded joint states.
#pragma once

#include <string>

#include "subtask/recording/mcap_reader.hpp"

namespace subtask::cli {

// Writes `csv_path` with columns k, t [s], point, x, y, z [m, in B]: at `instants` joint states
// spread evenly from the first to the last, point 0 is B's origin, point i (1..n) joint i's
// origin, point n + 1 the end effector E. False (and no file) if the recording has no robot
// description; McapError, ModelError or DecodeError if it cannot be read.
bool write_arm_frames(const recording::McapContents& file, const std::string& csv_path, int instants);

}  // namespace subtask::cli
