find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per layer; `ctest` runs them all.
function(subtask_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main subtask_warnings)
  target_compile_definitions(${name} PRIVATE SUBTASK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

subtask_test(urdf_loader_test urdf_loader_test.cpp)
target_link_libraries(urdf_loader_test PRIVATE subtask::urdf)

subtask_test(kinematics_test kinematics_test.cpp)
target_link_libraries(kinematics_test PRIVATE subtask::urdf)

subtask_test(dynamics_test dynamics_test.cpp)
target_link_libraries(dynamics_test PRIVATE subtask::urdf subtask::plant)

# Replaces malloc for the whole process, so it gets an executable of its own.
subtask_test(no_allocation_test no_allocation_test.cpp)
target_link_libraries(no_allocation_test PRIVATE subtask::urdf)
