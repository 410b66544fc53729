// The realtime loop's handoffs (runtime/latest_value.hpp, sample_queue.hpp) and its command
// watchdog (command_watchdog.hpp): neither handoff ever makes its realtime side wait, whatever
// the other side does, a side that chooses to wait does so until its deadline only, and the
// watchdog counts wall time.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <thread>

#include "subtask/runtime/command_watchdog.hpp"
#include "subtask/runtime/latest_value.hpp"
#include "subtask/runtime/sample_queue.hpp"

namespace subtask::runtime {
namespace {

using Clock = std::chrono::steady_clock;

// A value whose every field is the sequence number: a torn read shows as unequal fields.
struct Stamped {
  std::array<double, 16> v{};
  static Stamped of(int seq) {
    Stamped s;
    s.v.fill(seq);
    return s;
  }
};

TEST(LatestValue, ReadsNothingUntilWrittenThenTheNewestOnce) {
  LatestValue<int> value;
  int out = -1;
  EXPECT_FALSE(value.read(out));
  value.write(1);
  value.write(2);
  value.write(3);
  ASSERT_TRUE(value.read(out));
  EXPECT_EQ(out, 3);
  EXPECT_FALSE(value.read(out));
  EXPECT_EQ(out, 3);
  value.write(4);
  ASSERT_TRUE(value.read(out));
  EXPECT_EQ(out, 4);
}

// A consumer may wait for the next write until a deadline: a write wakes it (another thread's,
// within a generous 10 s), and without one it returns false at the deadline, not before.
TEST(LatestValue, AWaitEndsAtAWriteOrAtItsDeadline) {
  LatestValue<int> value;
  const Clock::time_point start = Clock::now();
  EXPECT_FALSE(value.wait(start + std::chrono::milliseconds(20)));
  EXPECT_GE(Clock::now() - start, std::chrono::milliseconds(20));
  std::thread producer([&] { value.write(7); });
  int out = 0;
  ASSERT_TRUE(value.wait(Clock::now() + std::chrono::seconds(10)));
  ASSERT_TRUE(value.read(out));
  EXPECT_EQ(out, 7);
  producer.join();
}

// A producer writing as fast as it can and a consumer reading as fast as it can: every value
// read is whole, none is older than one read before it, and the last one written is read.
TEST(LatestValue, NeverTearsOrGoesBackUnderContention) {
  LatestValue<Stamped> value;
  constexpr int kWrites = 200000;
  std::thread producer([&] {
    for (int i = 1; i <= kWrites; ++i) value.write(Stamped::of(i));
  });
  double last = 0;
  long reads = 0;
  Stamped s;
  while (last < kWrites) {
    if (!value.read(s)) continue;
    ++reads;
    for (double x : s.v) ASSERT_EQ(x, s.v[0]) << "a torn read";
    ASSERT_GT(s.v[0], last);
    last = s.v[0];
  }
  producer.join();
  EXPECT_EQ(last, kWrites);
  EXPECT_GT(reads, 0);
}

TEST(SampleQueue, KeepsOrderAndDropsWhatFindsItFull) {
  SampleQueue<int> queue(3);
  EXPECT_EQ(queue.capacity(), 3u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(queue.try_push(i), i < 3);
  EXPECT_EQ(queue.dropped(), 2u);
  int out = -1;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(queue.pop(out, Clock::now()));
    EXPECT_EQ(out, i);
  }
  EXPECT_FALSE(queue.pop(out, Clock::now()));
  EXPECT_TRUE(queue.try_push(7));
  ASSERT_TRUE(queue.pop(out, Clock::now()));
  EXPECT_EQ(out, 7);
}

// The consumer stalls for good (a publisher thread stuck in the middleware): the producer's
// pushes all return, the ones without room counted as dropped. Were a push to wait, this test
// would never end.
TEST(SampleQueue, AProducerNeverWaitsForAStalledConsumer) {
  SampleQueue<Stamped> queue(64);
  std::atomic<bool> release{false};
  std::thread consumer([&] {
    while (!release.load()) std::this_thread::yield();
    Stamped s;
    while (queue.pop(s, Clock::now())) {
    }
  });
  int pushed = 0;
  for (int i = 0; i < 10000; ++i) pushed += queue.try_push(Stamped::of(i));
  EXPECT_EQ(pushed, 64);
  EXPECT_EQ(queue.dropped(), 10000u - 64u);
  release = true;
  consumer.join();
}

// A consumer waiting with a deadline wakes for each sample in order, and at its deadline when
// none comes.
TEST(SampleQueue, AWaitingConsumerGetsEverySampleInOrder) {
  SampleQueue<int> queue(16);
  constexpr int kSamples = 50000;
  std::thread producer([&] {
    for (int i = 0; i < kSamples;) i += queue.try_push(i);  // retried only here, in the test
  });
  int out = -1;
  for (int i = 0; i < kSamples; ++i) {
    ASSERT_TRUE(queue.pop(out, Clock::now() + std::chrono::seconds(60)));
    ASSERT_EQ(out, i);
  }
  producer.join();
  const auto deadline = Clock::now() + std::chrono::milliseconds(20);
  EXPECT_FALSE(queue.pop(out, deadline));
  EXPECT_GE(Clock::now(), deadline);
}

TEST(CommandWatchdog, TripsAtItsTimeoutOfWallTimeAfterTheNewestCommand) {
  CommandWatchdog watchdog(0.02);
  const Clock::time_point t0 = Clock::now();
  EXPECT_FALSE(watchdog.expired(t0 + std::chrono::hours(1)));  // no command yet: nothing to miss
  EXPECT_EQ(watchdog.silence(t0), 0.0);
  watchdog.feed(t0);
  EXPECT_FALSE(watchdog.expired(t0 + std::chrono::microseconds(19999)));
  EXPECT_TRUE(watchdog.expired(t0 + std::chrono::milliseconds(20)));
  EXPECT_DOUBLE_EQ(watchdog.silence(t0 + std::chrono::milliseconds(5)), 0.005);
  watchdog.feed(t0 + std::chrono::milliseconds(15));
  EXPECT_FALSE(watchdog.expired(t0 + std::chrono::milliseconds(30)));
  EXPECT_TRUE(watchdog.expired(t0 + std::chrono::milliseconds(35)));
}

}  // namespace
}  // namespace subtask::runtime
