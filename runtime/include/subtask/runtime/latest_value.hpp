// The newest value one thread publishes for one other thread that must never wait: a control
// loop taking the newest command a middleware thread received (ros2_control's RealtimeBuffer
// does this with a try-lock; a triple buffer needs no lock at all). write() and read() are
// wait-free: one atomic exchange each, no lock, no allocation; write() also posts a semaphore
// (never blocks) for a consumer that chooses to wait, until a deadline, for the next value.
// T is copied by value, so it should be a fixed-capacity type (VectorN, runtime::JointTorque).
#pragma once

#include <atomic>
#include <chrono>

#include "subtask/runtime/semaphore.hpp"

namespace subtask::runtime {

template <typename T>
class LatestValue {
 public:
  // Producer (one thread): publishes `v`; a value the consumer has not read yet is replaced.
  void write(const T& v) {
    slots_[back_] = v;
    back_ = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel) & kSlot;
    written_.post();
  }
  // Consumer (one other thread): the newest value written since its last read() into `out`;
  // false, and `out` untouched, if none was written since.
  bool read(T& out) {
    if ((middle_.load(std::memory_order_acquire) & kFresh) == 0) return false;
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kSlot;
    out = slots_[front_];
    return true;
  }
  // Consumer: waits until a write() it has not waited for yet, or until `deadline`; false at
  // the deadline. Writes it did not wait for make it return at once, so read() after it.
  bool wait(std::chrono::steady_clock::time_point deadline) { return written_.wait_until(deadline); }

 private:
  static constexpr unsigned kSlot = 3, kFresh = 4;  // a slot index, and "written since read"
  T slots_[3]{};
  unsigned back_ = 0;               // the producer's slot
  unsigned front_ = 1;              // the consumer's slot
  std::atomic<unsigned> middle_{2};  // the slot between them, and kFresh
  Semaphore written_;                // counts the writes not yet waited for
};

}  // namespace subtask::runtime
