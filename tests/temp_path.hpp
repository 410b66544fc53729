// A temporary path of this test case and process alone: ctest runs the cases of one binary, and
// the suites of two builds, side by side.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

namespace subtask::test {

inline std::string temp_path(const std::string& stem) {
  return ::testing::TempDir() + stem + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
         std::to_string(getpid());
}

}  // namespace subtask::test
