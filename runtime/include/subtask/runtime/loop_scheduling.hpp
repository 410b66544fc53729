// How a realtime loop is scheduled: the plant's control loop (plant.realtime_priority,
// plant.lock_memory, plant.answer_window) and, on the same keys, a device's own servo loop
// (examples/udp_arm); and a node's other threads, the middleware's among them
// (dds.realtime_priority). docs/safety.md, docs/drivers.md.
#pragma once

#include <string>

namespace subtask::runtime {

struct LoopScheduling {
  int priority = 0;          // 0: the default scheduler; 1-99: SCHED_FIFO at this priority
  bool lock_memory = false;  // mlockall(MCL_CURRENT | MCL_FUTURE) before the loop starts
  // How long into each cycle the loop waits for the answer to the state it has just published
  // before it holds the last command, as a fraction of plant.dt. 0: it never waits.
  double answer_window = 0.5;
};

// Gives the calling thread `loop`'s scheduling: mlockall first if lock_memory, then SCHED_FIFO at
// priority if > 0. Where the process may not (no CAP_SYS_NICE, no rtprio or memlock limit),
// ConfigError naming the key and the system's refusal.
void apply_loop_scheduling(const LoopScheduling& loop);

// Runs the calling thread, and every thread it starts after, SCHED_FIFO at `priority` (1-99; 0:
// nothing changes). Where the process may not, ConfigError naming `key` and the refusal.
void apply_thread_priority(int priority, const std::string& key);

}  // namespace subtask::runtime
