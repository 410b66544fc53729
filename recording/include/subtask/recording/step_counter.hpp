// Checks a stream of step indices k for gaps and repeats (a recording's, or a topic's).
#pragma once

#include <cstdint>

namespace subtask::recording {

struct StepCounter {
  std::int64_t first = 0, last = -1;  // the first and the highest k seen
  std::uint64_t missing = 0;          // steps skipped between first and last
  std::uint64_t repeated = 0;         // samples whose k was not above the highest so far
  bool any = false;

  void add(std::int64_t k) {
    if (!any) {
      first = k;
    } else if (k <= last) {
      ++repeated;
    } else if (k > last + 1) {
      missing += static_cast<std::uint64_t>(k - last - 1);
    }
    any = true;
    if (k > last) last = k;
  }
};

}  // namespace subtask::recording
