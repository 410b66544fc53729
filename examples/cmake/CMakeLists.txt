# Programs of your own on the installed libraries:
#   cmake --install build --prefix P
#   cmake -S examples/cmake -B /tmp/example -DCMAKE_PREFIX_PATH=P && cmake --build /tmp/example
#   /tmp/example/paper_run P/share/subtask/configs/paper_sim3.json
# and the example driver (docs/drivers.md) on the installed plant node kit, as a driver's own
# project builds it.
cmake_minimum_required(VERSION 3.22)
project(subtask_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(subtask 0.1 REQUIRED)
add_executable(paper_run paper_run.cpp)
target_link_libraries(paper_run PRIVATE subtask::runtime subtask::plant_engines)
add_executable(udp_arm_node ../udp_arm/udp_arm_node.cpp ../udp_arm/udp_arm.cpp)
target_link_libraries(udp_arm_node PRIVATE subtask::plant_node)
