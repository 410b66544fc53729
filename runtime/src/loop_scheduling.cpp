#include "subtask/runtime/loop_scheduling.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "subtask/runtime/config_reader.hpp"

namespace subtask::runtime {

void apply_loop_scheduling(const LoopScheduling& loop) {
  if (loop.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    throw ConfigError(std::string("plant.lock_memory: mlockall refused (") + std::strerror(errno) +
                      "): raise the memlock limit (ulimit -l) or grant CAP_IPC_LOCK");
  }
  apply_thread_priority(loop.priority, "plant.realtime_priority");
}

void apply_thread_priority(int priority, const std::string& key) {
  if (priority == 0) return;
  sched_param param{};
  param.sched_priority = priority;
  const int e = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (e != 0) {
    throw ConfigError(key + " " + std::to_string(priority) + ": SCHED_FIFO refused (" + std::strerror(e) +
                      "): grant CAP_SYS_NICE or an rtprio limit (ulimit -r) of at least " + std::to_string(priority));
  }
}

}  // namespace subtask::runtime
