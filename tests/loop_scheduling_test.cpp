// A loop's scheduling (runtime/loop_scheduling.hpp) where the process may not have it: refused
// with a message naming the key, what the system said and what to grant. Each case runs in a
// child process without privileges (root's child becomes nobody, which drops its capabilities)
// and with the limit at 0, as a user's shell on a stock system has it.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "subtask/runtime/config_reader.hpp"
#include "subtask/runtime/loop_scheduling.hpp"

namespace subtask::runtime {
namespace {

// In the child: no privileges and `limit` at 0; exits 2 printing the refusal, 0 if none came.
[[noreturn]] void schedule_unprivileged(const LoopScheduling& loop, int limit) {
  const rlimit zero{0, 0};
  if (setrlimit(limit, &zero) != 0 || (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0))) {
    std::fputs("could not drop privileges\n", stderr);
    std::exit(1);
  }
  try {
    apply_loop_scheduling(loop);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(2);
  }
  std::exit(0);
}

TEST(LoopScheduling, RealtimePriorityRefusedNamesTheKeyAndWhatToGrant) {
  LoopScheduling loop;
  loop.priority = 10;
  EXPECT_EXIT(schedule_unprivileged(loop, RLIMIT_RTPRIO), testing::ExitedWithCode(2),
              "plant.realtime_priority 10: SCHED_FIFO refused \\(.+\\): grant CAP_SYS_NICE or an rtprio limit "
              "\\(ulimit -r\\) of at least 10");
}

TEST(LoopScheduling, LockMemoryRefusedNamesTheKeyAndTheLimit) {
#ifdef SUBTASK_TEST_SANITIZED
  GTEST_SKIP() << "the sanitizers' runtime intercepts mlockall and makes it succeed";
#endif
  LoopScheduling loop;
  loop.lock_memory = true;
  EXPECT_EXIT(schedule_unprivileged(loop, RLIMIT_MEMLOCK), testing::ExitedWithCode(2),
              "plant.lock_memory: mlockall refused \\(.+\\): raise the memlock limit \\(ulimit -l\\) or grant "
              "CAP_IPC_LOCK");
}

TEST(LoopScheduling, DefaultsAskForNothing) {
  EXPECT_EXIT(schedule_unprivileged(LoopScheduling{}, RLIMIT_RTPRIO), testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace subtask::runtime
