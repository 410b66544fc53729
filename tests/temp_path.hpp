// A temporary path of this test case and process alone: ctest runs the cases of one binary, and
// the suites of two builds, side by side.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

namespace subtask::test {

// TempDir()/SUITE.CASE_PID_NAME: NAME last, so that its extension stays the file's.
inline std::string temp_path(const std::string& name) {
  const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
  return ::testing::TempDir() + t->test_suite_name() + "." + t->name() + "_" + std::to_string(getpid()) + "_" + name;
}

}  // namespace subtask::test
