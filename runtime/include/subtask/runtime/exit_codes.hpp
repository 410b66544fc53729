// The exit codes of every program here: the `subtask` commands and the nodes.
#pragma once

namespace subtask::runtime {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;      // a run or command that failed (a peer, a file, the disk)
inline constexpr int kExitUsage = 2;        // bad usage, or a config, URDF or file that cannot be read
inline constexpr int kExitUnsafe = 3;       // a run that tripped the plant's safe state or left a limit
inline constexpr int kExitNoPeers = 4;      // a node that did not find its peers at start-up: nothing
                                            // moved, and `subtask run` starts the nodes again
inline constexpr int kExitInterrupted = 130;  // SIGINT or SIGTERM

}  // namespace subtask::runtime
