// Samples a control loop hands to a publisher thread (ros2_control's RealtimePublisher pattern,
// without its lock): a single-producer, single-consumer ring allocated once. The producer never
// waits: a sample that finds the ring full is dropped and counted, so a publisher held up by
// the middleware (a reader that lags, a peer's shared-memory port lock) costs the loop nothing.
// The consumer waits for samples on a semaphore with a deadline (its post, the producer's only
// system call, never blocks).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "subtask/runtime/semaphore.hpp"

namespace subtask::runtime {

template <typename T>
class SampleQueue {
 public:
  // Room for `capacity` samples (>= 1), allocated here and never after.
  explicit SampleQueue(std::size_t capacity) : slots_(capacity + 1) {
    if (capacity == 0) throw std::invalid_argument("SampleQueue: capacity must be at least 1");
  }
  SampleQueue(const SampleQueue&) = delete;
  SampleQueue& operator=(const SampleQueue&) = delete;

  // Producer: queues a copy of `sample`; false (the sample dropped and counted) if full.
  bool try_push(const T& sample) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    const std::size_t next = (tail + 1) % slots_.size();
    if (next == head_.load(std::memory_order_acquire)) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    slots_[tail] = sample;
    tail_.store(next, std::memory_order_release);
    queued_.post();
    return true;
  }

  // Consumer: the oldest sample into `out`, waiting for one until `deadline`; false if none
  // came by then.
  bool pop(T& out, std::chrono::steady_clock::time_point deadline) {
    if (!queued_.wait_until(deadline)) return false;
    const std::size_t head = head_.load(std::memory_order_relaxed);
    out = slots_[head];
    head_.store((head + 1) % slots_.size(), std::memory_order_release);
    return true;
  }

  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }  // so far
  std::size_t capacity() const { return slots_.size() - 1; }

 private:
  std::vector<T> slots_;  // one more than the capacity: head == tail is empty
  alignas(64) std::atomic<std::size_t> head_{0};  // the consumer's next slot
  alignas(64) std::atomic<std::size_t> tail_{0};  // the producer's next slot
  std::atomic<std::uint64_t> dropped_{0};
  Semaphore queued_;  // counts the samples queued and not yet popped
};

}  // namespace subtask::runtime
