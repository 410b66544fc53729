find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

# Timings gate nothing; CI only builds this. Run: build/bin/model_bench --benchmark_repetitions=9
add_executable(model_bench model_bench.cpp)
target_include_directories(model_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(model_bench PRIVATE subtask::urdf subtask::simbody benchmark::benchmark
  ${orocos_kdl_LIBRARIES} nlohmann_json::nlohmann_json subtask_warnings)
target_compile_definitions(model_bench PRIVATE SUBTASK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(controller_bench controller_bench.cpp)
target_link_libraries(controller_bench PRIVATE subtask::runtime subtask::plant_engines subtask::c benchmark::benchmark
  nlohmann_json::nlohmann_json subtask_warnings)
target_compile_definitions(controller_bench PRIVATE SUBTASK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(dds_bench dds_bench.cpp)
target_link_libraries(dds_bench PRIVATE subtask::dds_node subtask::plant_engines subtask::recording nlohmann_json::nlohmann_json subtask_warnings)
target_compile_definitions(dds_bench PRIVATE SUBTASK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SUBTASK_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(dds_bench plant_node controller_node trajectory_node subtask)
