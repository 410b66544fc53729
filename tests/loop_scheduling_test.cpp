// A loop's scheduling (runtime/loop_scheduling.hpp) where the process may not have it: refused
// with a message naming the key, what the system said and what to grant. Each case runs in a
// child process without privileges (root's child becomes nobody, which drops its capabilities)
// and with the limit at 0, as a user's shell on a stock system has it. Where it may, the
// threads a node starts after inherit its priority.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <thread>

#include "subtask/runtime/config_reader.hpp"
#include "subtask/runtime/loop_scheduling.hpp"

namespace subtask::runtime {
namespace {

// In the child: no privileges and `limit` at 0, then `apply`; exits 2 printing the refusal, 0 if
// none came.
template <class Apply>
[[noreturn]] void unprivileged(int limit, Apply apply) {
  const rlimit zero{0, 0};
  if (setrlimit(limit, &zero) != 0 || (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0))) {
    std::fputs("could not drop privileges\n", stderr);
    std::exit(1);
  }
  try {
    apply();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(2);
  }
  std::exit(0);
}

TEST(LoopScheduling, RealtimePriorityRefusedNamesTheKeyAndWhatToGrant) {
  LoopScheduling loop;
  loop.priority = 10;
  EXPECT_EXIT(unprivileged(RLIMIT_RTPRIO, [&] { apply_loop_scheduling(loop); }), testing::ExitedWithCode(2),
              "plant.realtime_priority 10: SCHED_FIFO refused \\(.+\\): grant CAP_SYS_NICE or an rtprio limit "
              "\\(ulimit -r\\) of at least 10");
}

TEST(LoopScheduling, LockMemoryRefusedNamesTheKeyAndTheLimit) {
#ifdef SUBTASK_TEST_SANITIZED
  GTEST_SKIP() << "the sanitizers' runtime intercepts mlockall and makes it succeed";
#endif
  LoopScheduling loop;
  loop.lock_memory = true;
  EXPECT_EXIT(unprivileged(RLIMIT_MEMLOCK, [&] { apply_loop_scheduling(loop); }), testing::ExitedWithCode(2),
              "plant.lock_memory: mlockall refused \\(.+\\): raise the memlock limit \\(ulimit -l\\) or grant "
              "CAP_IPC_LOCK");
}

TEST(LoopScheduling, ThreadPriorityRefusedNamesItsKey) {
  EXPECT_EXIT(unprivileged(RLIMIT_RTPRIO, [] { apply_thread_priority(7, "dds.realtime_priority"); }),
              testing::ExitedWithCode(2),
              "dds.realtime_priority 7: SCHED_FIFO refused \\(.+\\): grant CAP_SYS_NICE or an rtprio limit "
              "\\(ulimit -r\\) of at least 7");
}

// Whether this process may run SCHED_FIFO (asked in a child, which then ends).
bool may_run_fifo() {
  const pid_t child = fork();
  if (child == 0) {
    sched_param param{};
    param.sched_priority = 7;
    _exit(sched_setscheduler(0, SCHED_FIFO, &param) == 0 ? 0 : 1);
  }
  int status = 0;
  return child > 0 && waitpid(child, &status, 0) == child && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// Where the process may: the threads it starts after (the middleware's) inherit the priority.
TEST(LoopScheduling, ThreadPriorityReachesThreadsStartedAfter) {
  if (!may_run_fifo()) GTEST_SKIP() << "this process may not run SCHED_FIFO";
  const auto inherit = [] {
    apply_thread_priority(7, "dds.realtime_priority");
    int policy = 0;
    sched_param param{};
    std::thread([&] { pthread_getschedparam(pthread_self(), &policy, &param); }).join();
    std::fprintf(stderr, "policy %s priority %d\n", policy == SCHED_FIFO ? "SCHED_FIFO" : "other",
                 param.sched_priority);
    std::exit(0);
  };
  EXPECT_EXIT(inherit(), testing::ExitedWithCode(0), "policy SCHED_FIFO priority 7");
}

TEST(LoopScheduling, DefaultsAskForNothing) {
  EXPECT_EXIT(unprivileged(RLIMIT_RTPRIO, [] { apply_loop_scheduling(LoopScheduling{}); }), testing::ExitedWithCode(0),
              "");
}

}  // namespace
}  // namespace subtask::runtime
