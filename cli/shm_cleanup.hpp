// Shared-memory leftovers of Fast DDS participants killed with SIGKILL.
#pragma once

namespace subtask::cli {

// Runs `fastdds shm clean`, then removes the port files (and their semaphores) of DDS domain
// `domain` that no live process maps any more: `fastdds shm clean` leaves the ports a killed
// participant held. Call it after this process's own participants are gone. Returns how many
// files it removed.
int clean_shared_memory(int domain);

}  // namespace subtask::cli
