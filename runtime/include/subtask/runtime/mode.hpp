// How a run is paced (docs/topics.md): in lockstep the plant waits for each torque, so a run is
// bit for bit the in-process one; in realtime it steps on the wall clock and holds the last
// torque when an answer is late.
#pragma once

#include <string>

namespace subtask::runtime {

enum class Mode { lockstep, realtime };

// "lockstep" or "realtime", the config's names.
const char* mode_name(Mode mode);
bool mode_named(const std::string& name, Mode& mode);

}  // namespace subtask::runtime
