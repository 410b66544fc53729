// Process-wide stop request, set by SIGINT/SIGTERM (async-signal-safe) or by code.
#pragma once

namespace subtask::dds {

// Installs SIGINT and SIGTERM handlers that request a stop.
void install_stop_handlers();
void request_stop();
bool stop_requested();

}  // namespace subtask::dds
