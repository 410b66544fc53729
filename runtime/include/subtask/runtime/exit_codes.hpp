// The exit codes of every program here (the `subtask` commands and the nodes), and the errors
// that end a node with them.
#pragma once

#include <stdexcept>

namespace subtask::runtime {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;      // a run or command that failed (a peer, a file, the disk)
inline constexpr int kExitUsage = 2;        // bad usage, or a config, URDF or file that cannot be read
inline constexpr int kExitUnsafe = 3;       // a run that tripped the plant's safe state or left a limit
inline constexpr int kExitNoPeers = 4;      // a node that did not find its peers at start-up: nothing
                                            // moved, and `subtask run` starts the nodes again
inline constexpr int kExitInterrupted = 130;  // SIGINT or SIGTERM


// A run that cannot go on (a peer vanished, a sample was lost); exit code 1.
class NodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A node that did not find its peers within dds.peer_timeout at start-up, before the run's
// first step; exit code 4.
class PeersNotFound : public NodeError {
 public:
  using NodeError::NodeError;
};

}  // namespace subtask::runtime
