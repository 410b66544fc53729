#include "subtask/recording/step_counter.hpp"

#include <gtest/gtest.h>

namespace subtask::recording {
namespace {

StepCounter count(std::initializer_list<std::int64_t> ks) {
  StepCounter c;
  for (std::int64_t k : ks) c.add(k);
  return c;
}

TEST(StepCounter, AnUnbrokenStreamHasNoGapsOrRepeats) {
  const StepCounter c = count({5, 6, 7, 8});
  EXPECT_EQ(c.first, 5);
  EXPECT_EQ(c.last, 8);
  EXPECT_EQ(c.missing, 0u);
  EXPECT_EQ(c.repeated, 0u);
}

TEST(StepCounter, CountsEveryMissingStepIncludingSingleOnes) {
  EXPECT_EQ(count({0, 1, 3}).missing, 1u);
  EXPECT_EQ(count({0, 2, 4, 10}).missing, 7u);
}

TEST(StepCounter, CountsRepeatsAndLateSamples) {
  const StepCounter c = count({0, 1, 1, 2, 0, 3});
  EXPECT_EQ(c.repeated, 2u);
  EXPECT_EQ(c.missing, 0u);
  EXPECT_EQ(c.last, 3);
}

TEST(StepCounter, IsEmptyUntilItSeesAStep) {
  EXPECT_FALSE(StepCounter{}.any);
  EXPECT_TRUE(count({0}).any);
}

}  // namespace
}  // namespace subtask::recording
