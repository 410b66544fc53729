// The node processes a launcher starts: spawned with posix_spawn, watched with waitpid, and
// stopped (SIGTERM, then SIGKILL after a grace period) on failure, timeout or Ctrl-C.
#pragma once

#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace subtask::cli {

class ChildProcesses {
 public:
  struct Child {
    std::string name;
    pid_t pid = -1;
    bool exited = false;
    int code = 0;    // exit code, when it exited normally
    int signal = 0;  // the signal that ended it, or 0
    bool stopped = false;  // stop_all() signalled it: its end is the launcher's doing

    bool failed() const { return exited && (signal != 0 || code != 0); }
    std::string describe() const;  // "plant_node exited with code 1", "... was killed by SIGKILL"
  };

  ChildProcesses() = default;
  ~ChildProcesses();  // stops whatever still runs
  ChildProcesses(const ChildProcesses&) = delete;
  ChildProcesses& operator=(const ChildProcesses&) = delete;

  // Throws std::runtime_error if the program cannot be started.
  void start(const std::string& name, const std::string& program, const std::vector<std::string>& args);
  // Reaps exited children without blocking; the first that failed, if any.
  std::optional<Child> reap();
  bool all_exited() const;
  // "controller_node and trajectory_node": the children still running, or "" if none.
  std::string running() const;
  // Waits up to timeout_s for every child to exit; false if some still run.
  bool wait_all(double timeout_s);
  // SIGTERM to all still running, SIGKILL to those alive after grace_s; true if any was killed.
  // The child named `last` (a recorder, which records until the others have left) is stopped
  // only after the others, with a grace of its own.
  bool stop_all(double grace_s, const std::string& last = "", double last_grace_s = 0.0);
  const std::vector<Child>& children() const { return children_; }

 private:
  std::vector<Child> children_;
};

// The folder of the running executable (the nodes are installed beside `subtask`).
std::string executable_dir();

}  // namespace subtask::cli
