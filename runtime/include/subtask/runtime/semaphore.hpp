// A counting semaphore whose post() never blocks (it is async-signal-safe) and whose waits end
// at a deadline on the steady clock: how a thread that must never wait (a control loop, a
// middleware listener) wakes one that may. POSIX's sem_t; std::counting_semaphore is C++20.
#pragma once

#include <semaphore.h>

#include <cerrno>
#include <chrono>
#include <ctime>

namespace subtask::runtime {

class Semaphore {
 public:
  Semaphore() { sem_init(&count_, 0, 0); }
  ~Semaphore() { sem_destroy(&count_); }
  Semaphore(const Semaphore&) = delete;
  Semaphore& operator=(const Semaphore&) = delete;

  void post() { sem_post(&count_); }
  // Takes one count, waiting for it until `deadline`; false if none came by then.
  bool wait_until(std::chrono::steady_clock::time_point deadline) {
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline.time_since_epoch()).count();
    const timespec until{static_cast<std::time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
    // steady_clock is CLOCK_MONOTONIC on Linux.
    while (sem_clockwait(&count_, CLOCK_MONOTONIC, &until) != 0) {
      if (errno != EINTR) return false;
    }
    return true;
  }

 private:
  sem_t count_;
};

}  // namespace subtask::runtime
