// Process-wide stop request, set by SIGINT/SIGTERM (async-signal-safe).
#pragma once

namespace subtask::dds {

// Installs SIGINT and SIGTERM handlers that request a stop.
void install_stop_handlers();
bool stop_requested();

}  // namespace subtask::dds
