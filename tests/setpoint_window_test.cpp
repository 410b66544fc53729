// The trajectory's flow control (trajectory_node/setpoint_window.hpp) as docs/topics.md states
// it: W = 64 in lockstep, round(0.25 s / dt) clamped to [64, 512] in realtime; set points 0 ..
// W - 1 first, a refill up to k + W - 1 once the next unpublished is at most k + W/2, never past
// the run's steps, and the step filter from (next unpublished) - W/2, then the final state.
#include <gtest/gtest.h>

#include "subtask/trajectory_node/setpoint_window.hpp"
#include "test_support.hpp"

namespace subtask::trajectory_node {
namespace {

runtime::RunConfig config(std::vector<std::string> overrides) {
  return runtime::load_run_config(test::source_path("configs/paper_sim1.json"), overrides);
}

TEST(SetpointWindow, HasTheDocumentedSize) {
  EXPECT_EQ(SetpointWindow(config({})).size(), 64);
  EXPECT_EQ(SetpointWindow(config({"mode=realtime"})).size(), 250);                      // 1 kHz
  EXPECT_EQ(SetpointWindow(config({"mode=realtime", "plant.dt=0.01"})).size(), 64);      // 25, clamped
  EXPECT_EQ(SetpointWindow(config({"mode=realtime", "plant.dt=0.0001"})).size(), 512);   // 2500, clamped
}

TEST(SetpointWindow, RefillsHalfAWindowAtATimeFromTheStateThatCallsForIt) {
  SetpointWindow w(config({"duration=0.2"}));  // 200 steps
  EXPECT_EQ(w.first_end(), 64);
  w.published_until(w.first_end());
  EXPECT_EQ(w.refill_state(), 32);  // the filter passes states from 32 on
  for (std::int64_t k = 0; k < 32; ++k) EXPECT_FALSE(w.due_after(k)) << k;
  ASSERT_EQ(w.due_after(32), 96);   // set points 64 .. 95
  w.published_until(96);
  EXPECT_EQ(w.refill_state(), 64);
  EXPECT_FALSE(w.due_after(63));
  ASSERT_EQ(w.due_after(150), 200);  // never past the run's steps
  w.published_until(200);
  EXPECT_TRUE(w.all_published());
  EXPECT_EQ(w.refill_state(), 200);  // the final state
}

TEST(SetpointWindow, AShortRunGetsItsWholeCurveAtTheStart) {
  SetpointWindow w(config({"duration=0.01"}));  // 10 steps
  EXPECT_EQ(w.first_end(), 10);
  w.published_until(w.first_end());
  EXPECT_TRUE(w.all_published());
  EXPECT_EQ(w.refill_state(), 10);
}

}  // namespace
}  // namespace subtask::trajectory_node
