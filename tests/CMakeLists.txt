find_package(GTest REQUIRED)
include(GoogleTest)
# Under the sanitizers, programs built without them (Python, a C compiler's, cargo's test
# programs: cargo runs them through its runner) get their runtime preloaded to load the
# sanitized libraries (CMakeLists.txt). Not cargo and rustc themselves: rustc frees with free()
# what it allocated with new.
if(SUBTASK_SANITIZE)
  set(preload "LD_PRELOAD=${SUBTASK_SANITIZER_RUNTIME}")
  set(cargo_runner "CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUNNER=env ${preload}")
endif()

# Every test that starts DDS participants gets a domain of its own from this one counter, so
# that tests running side by side never meet (their topics also carry the build's name:
# tests/common.sh). subtask_test_domains(VAR [COUNT]): VAR is the first of COUNT (1) domains.
set_property(GLOBAL PROPERTY subtask_next_domain 40)
function(subtask_test_domains var)
  set(count 1)
  if(ARGC GREATER 1)
    set(count ${ARGV1})
  endif()
  get_property(first GLOBAL PROPERTY subtask_next_domain)
  math(EXPR next "${first} + ${count}")
  if(next GREATER 233)
    message(FATAL_ERROR "more tests with DDS than domains (0..232)")
  endif()
  set_property(GLOBAL PROPERTY subtask_next_domain ${next})
  set(${var} ${first} PARENT_SCOPE)
endfunction()

# One executable per layer; `ctest` runs them all. At -O1 in an optimised build: the tests spend
# their time in the libraries, which keep the build type's flags, and build a quarter faster.
function(subtask_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main subtask_warnings)
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  target_compile_definitions(${name} PRIVATE SUBTASK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    $<$<BOOL:${SUBTASK_SANITIZE}>:SUBTASK_TEST_SANITIZED>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

subtask_test(urdf_loader_test urdf_loader_test.cpp)
target_link_libraries(urdf_loader_test PRIVATE subtask::urdf)

subtask_test(kinematics_test kinematics_test.cpp)
target_link_libraries(kinematics_test PRIVATE subtask::urdf)

subtask_test(dynamics_test dynamics_test.cpp)
target_link_libraries(dynamics_test PRIVATE subtask::urdf subtask::simbody)

subtask_test(panda_test panda_test.cpp)
target_link_libraries(panda_test PRIVATE subtask::urdf)

subtask_test(urdf_visuals_test urdf_visuals_test.cpp)
target_link_libraries(urdf_visuals_test PRIVATE urdfdom::urdfdom_model Eigen3::Eigen)

# Replaces malloc for the whole process, so it gets an executable of its own (and none under
# AddressSanitizer, which replaces malloc itself).
if(NOT SUBTASK_SANITIZE)
  subtask_test(no_allocation_test no_allocation_test.cpp)
  target_link_libraries(no_allocation_test PRIVATE subtask::urdf subtask::c subtask::plant_node)
endif()

subtask_test(controller_test controller_test.cpp)
target_link_libraries(controller_test PRIVATE subtask::urdf)

# The controller against a second, textbook implementation of Eq. 9 and 14.
subtask_test(reference_controller_test reference_controller_test.cpp reference_controller.cpp)
target_link_libraries(reference_controller_test PRIVATE subtask::urdf subtask::simbody)

subtask_test(safety_test safety_test.cpp)
target_link_libraries(safety_test PRIVATE subtask::urdf subtask::plant_engines)

subtask_test(mujoco_plant_test mujoco_plant_test.cpp)
# MuJoCo directly too: its own integrator is the reference for ours.
target_include_directories(mujoco_plant_test SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(mujoco_plant_test PRIVATE subtask::runtime subtask::plant_engines ${MUJOCO_LIBRARY})

subtask_test(foxglove_protocol_test foxglove_protocol_test.cpp)
target_link_libraries(foxglove_protocol_test PRIVATE subtask::live nlohmann_json::nlohmann_json)

subtask_test(page_serving_test page_serving_test.cpp)
target_link_libraries(page_serving_test PRIVATE subtask::web)

subtask_test(simulation_test simulation_test.cpp)
target_link_libraries(simulation_test PRIVATE subtask::runtime subtask::plant_engines)

subtask_test(pose_task_test pose_task_test.cpp)
target_link_libraries(pose_task_test PRIVATE subtask::runtime subtask::urdf subtask::plant_engines)

subtask_test(step_counter_test step_counter_test.cpp)
target_link_libraries(step_counter_test PRIVATE subtask::recording)

subtask_test(cdr_decoder_test cdr_decoder_test.cpp)
target_link_libraries(cdr_decoder_test PRIVATE subtask::recording)

subtask_test(robot_description_test robot_description_test.cpp)
target_link_libraries(robot_description_test PRIVATE subtask::recording)

subtask_test(recovery_test recovery_test.cpp)
target_link_libraries(recovery_test PRIVATE subtask::recording)

subtask_test(cdr_encoder_test cdr_encoder_test.cpp)
target_link_libraries(cdr_encoder_test PRIVATE subtask::recording subtask::idl)

# The C ABI (c/): against the core bit for bit; as a C99 program sees it, under AddressSanitizer
# (nothing leaks); and the C example.
subtask_test(c_abi_test c/c_abi_test.cpp)
target_link_libraries(c_abi_test PRIVATE subtask::c subtask::urdf subtask::runtime)
add_executable(c_header_test c/c_header_test.c)
target_link_libraries(c_header_test PRIVATE subtask::c)
set_target_properties(c_header_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(c_header_test PRIVATE -Wall -Wextra -pedantic -Werror -fsanitize=address -fno-omit-frame-pointer)
target_link_options(c_header_test PRIVATE -fsanitize=address)
subtask_test_domains(domain)
add_test(NAME c_header_test COMMAND c_header_test ${PROJECT_SOURCE_DIR}/robots/lwa4d.urdf
  ${PROJECT_SOURCE_DIR}/configs/paper_sim1.json dds.domain=${domain})
# Fast DDS 2.9 deletes its statistics readers through the base class of another size: ASan's
# new/delete size check fires inside libfastrtps, not here.
set_tests_properties(c_header_test PROPERTIES ENVIRONMENT "ASAN_OPTIONS=new_delete_type_mismatch=0")
add_executable(c_line_trajectory ${PROJECT_SOURCE_DIR}/examples/c/line_trajectory.c)
target_link_libraries(c_line_trajectory PRIVATE subtask::c)
set_target_properties(c_line_trajectory PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(c_line_trajectory PRIVATE -Wall -Wextra -pedantic -Werror)
add_executable(c_controller_node ${PROJECT_SOURCE_DIR}/examples/c/controller_node.c)
target_link_libraries(c_controller_node PRIVATE subtask::c)
set_target_properties(c_controller_node PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(c_controller_node PRIVATE -Wall -Wextra -pedantic -Werror)
add_executable(c_controller_step ${PROJECT_SOURCE_DIR}/examples/c/controller_step.c)
target_link_libraries(c_controller_step PRIVATE subtask::c)
set_target_properties(c_controller_step PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
if(SUBTASK_SANITIZE)  # the C++ library's UBSan checks need the C++ runtime of UBSan
  set_target_properties(c_header_test c_controller_step c_line_trajectory c_controller_node PROPERTIES
    LINKER_LANGUAGE CXX)
endif()
add_test(NAME c_example COMMAND c_controller_step ${PROJECT_SOURCE_DIR}/robots/lwa4d.urdf)
# The installed library (cmake --install --component c): the example builds with pkg-config
# against it, outside the build tree, and runs.
add_test(NAME c_install COMMAND bash -c
  "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --component c --prefix $d >/dev/null; export PKG_CONFIG_PATH=$(dirname $(find $d -name subtask.pc)); cc -std=c99 ${PROJECT_SOURCE_DIR}/examples/c/controller_step.c $(pkg-config --cflags --libs subtask) -o $d/step; LD_LIBRARY_PATH=$(pkg-config --variable=libdir subtask) $d/step ${PROJECT_SOURCE_DIR}/robots/lwa4d.urdf")
set_tests_properties(c_install PROPERTIES PASS_REGULAR_EXPRESSION "7 joints" ENVIRONMENT "${preload}")
# Seven torques, and no error at its own position (CMake's regular expressions have no {7}).
string(REPEAT " -?[0-9]+[.][0-9]+" 7 seven_torques)
set_tests_properties(c_example PROPERTIES PASS_REGULAR_EXPRESSION "tau \\[N m\\]:${seven_torques}\ne = \\(0, 0, 0\\) m")

# The whole package (cmake --install): relocatable, and a CMake project builds against it.
subtask_test_domains(domain)
add_test(NAME cmake_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_BINARY_DIR}
  ${PROJECT_SOURCE_DIR} ${domain})
set_tests_properties(cmake_package PROPERTIES TIMEOUT 600)
if(SUBTASK_SANITIZE)  # the example links the sanitized libraries (CMake takes CXX and LDFLAGS)
  set_tests_properties(cmake_package PROPERTIES ENVIRONMENT
    "CXX=${CMAKE_CXX_COMPILER};LDFLAGS=-fsanitize=address,undefined -shared-libsan -Wl,-rpath,${runtime_dir}")
endif()

# Every `sh` block of README.md and the docs' pages in order, in namespaces of its own
# (tests/readme_test.sh). Not under the sanitizers: the pages' C program, cargo's and Python
# would need their runtime preloaded, which no reader of them does.
add_test(NAME readme_commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.sh ${CMAKE_BINARY_DIR}
  ${PROJECT_SOURCE_DIR})
set_tests_properties(readme_commands PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
if(SUBTASK_SANITIZE)
  set_tests_properties(readme_commands PROPERTIES DISABLED TRUE)
endif()

# The documentation site builds without a warning (a broken link among them).
find_program(MKDOCS mkdocs)
if(MKDOCS)
  add_test(NAME docs_site COMMAND bash -c "d=$(mktemp -d) && ${MKDOCS} build --strict --quiet -f ${PROJECT_SOURCE_DIR}/mkdocs.yml -d $d/site; code=$?; rm -rf $d; exit $code")
endif()

# The figures of docs/results.md are this build's (tests/docs_figures_test.sh). Not under the
# sanitizers: matplotlib's Python would need their runtime preloaded.
if(NOT SUBTASK_SANITIZE)
  add_test(NAME docs_figures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_figures_test.sh
    ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_figures PROPERTIES TIMEOUT 600)
endif()

# The core's answers for the Rust crate's tests (rust/subtask/tests/against_cpp.rs).
add_executable(subtask_reference c/reference_dump.cpp)
target_link_libraries(subtask_reference PRIVATE subtask::urdf subtask::runtime subtask_warnings)
target_compile_definitions(subtask_reference PRIVATE SUBTASK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The Rust crates (rust/) with Debian's cargo and rustc, offline, against this build.
if(EXISTS /usr/bin/cargo AND EXISTS /usr/bin/rustc AND EXISTS /usr/bin/rustdoc)
  add_test(NAME rust_crates COMMAND /usr/bin/cargo test --offline --manifest-path ${PROJECT_SOURCE_DIR}/rust/Cargo.toml)
  set_tests_properties(rust_crates PROPERTIES TIMEOUT 600 ENVIRONMENT
    "RUSTC=/usr/bin/rustc;RUSTDOC=/usr/bin/rustdoc;CARGO_TARGET_DIR=${CMAKE_BINARY_DIR}/rust-target;SUBTASK_BUILD_DIR=${CMAKE_BINARY_DIR};${cargo_runner}")
  subtask_test_domains(domain)
  add_test(NAME rust_controller_node COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rust_test.sh ${CMAKE_BINARY_DIR}
    ${PROJECT_SOURCE_DIR} ${domain})
  # Both build in rust-target: one after the other.
  set_tests_properties(rust_controller_node PROPERTIES TIMEOUT 600 DEPENDS rust_crates RESOURCE_LOCK rust_target
    ENVIRONMENT "${cargo_runner}")
  set_tests_properties(rust_crates PROPERTIES RESOURCE_LOCK rust_target)
endif()

subtask_test(config_test config_test.cpp)
target_link_libraries(config_test PRIVATE subtask::runtime)

subtask_test(loop_scheduling_test loop_scheduling_test.cpp)
target_link_libraries(loop_scheduling_test PRIVATE subtask::runtime)

subtask_test(realtime_handoff_test realtime_handoff_test.cpp)
target_link_libraries(realtime_handoff_test PRIVATE subtask::runtime)

subtask_test(controller_loop_test controller_loop_test.cpp)
target_link_libraries(controller_loop_test PRIVATE subtask::controller_node)

subtask_test(setpoint_window_test setpoint_window_test.cpp)
target_link_libraries(setpoint_window_test PRIVATE subtask::trajectory_node)
subtask_test(setpoint_source_test setpoint_source_test.cpp)
target_link_libraries(setpoint_source_test PRIVATE subtask::trajectory_node)

subtask_test(realtime_loop_test realtime_loop_test.cpp)
target_link_libraries(realtime_loop_test PRIVATE subtask::plant_node subtask::plant_engines)

subtask_test(topics_test topics_test.cpp)
target_link_libraries(topics_test PRIVATE subtask::dds subtask::urdf)

subtask_test(step_collector_test step_collector_test.cpp)
target_link_libraries(step_collector_test PRIVATE subtask::dds_recording)

# Only the plant links Simbody and MuJoCo: the controller and trajectory nodes know a plant by
# its topics.
add_test(NAME nodes_link_simbody_only_in_the_plant COMMAND bash -c
  "ldd $<TARGET_FILE:plant_node> | grep -q libSimTK && ! ldd $<TARGET_FILE:controller_node> $<TARGET_FILE:trajectory_node> | grep libSimTK")
add_test(NAME nodes_link_mujoco_only_in_the_plant COMMAND bash -c
  "ldd $<TARGET_FILE:plant_node> | grep -q libmujoco && ! ldd $<TARGET_FILE:controller_node> $<TARGET_FILE:trajectory_node> | grep libmujoco")

# No node links the recording tools (subtask::dds_recording) or the MCAP writer: a node publishes,
# the launcher and `subtask record` record.
add_test(NAME nodes_link_no_recording_tools COMMAND bash -c
  "! nm -C $<TARGET_FILE:plant_node> $<TARGET_FILE:controller_node> $<TARGET_FILE:trajectory_node> | grep -E 'subtask::recording::|subtask::dds::(Recorder|StepCollector)'")

# The transport knows a run config only by its dds section (subtask::dds_config): no symbol of
# the runtime's in it, so a node of another kind (a tool, a bridge) links it without the runtime.
add_test(NAME dds_transport_links_no_runtime COMMAND bash -c
  "nm -C --undefined-only $<TARGET_FILE:subtask_dds> | grep -q 'subtask::dds::' && ! nm -C --undefined-only $<TARGET_FILE:subtask_dds> | grep 'subtask::runtime::'")

add_test(NAME cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:subtask>
  ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_test PROPERTIES TIMEOUT 120)
add_test(NAME cli_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.sh $<TARGET_FILE:subtask> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_sweep PROPERTIES TIMEOUT 300)

# A ROS 2-style subscriber of the plant's joint states (dds_ros2_wire), from Fast DDS and ROS 2's
# message definitions only.
add_executable(ros2_subscriber ros2_subscriber.cpp)
target_link_libraries(ros2_subscriber PRIVATE subtask::idl)
set_target_properties(ros2_subscriber PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The DDS system, process by process (tests/dds_test.sh, a function case_NAME per case).
foreach(case lockstep_matches_in_process transports_agree realtime watchdog_lockstep subtask_switch two_hosts
    nodes_by_hand concurrent_runs commands_in_order plant_memory_flat handshake start_race watchdog_realtime
    watchdog_by_hand secure ros2_wire start_again udp_arm thread_priority plant_model lingering_node)
  subtask_test_domains(domain)
  add_test(NAME dds_${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dds_test.sh ${case}
    ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${domain})
  set_tests_properties(dds_${case} PROPERTIES TIMEOUT 400 SKIP_RETURN_CODE 77)
endforeach()
# start_race's five concurrent runs each have a domain of their own: its own and four more.
subtask_test_domains(spare 4)
math(EXPR spare_last "${spare} + 3")
foreach(d RANGE ${spare} ${spare_last})
  list(APPEND spare_domains ${d})
endforeach()
string(REPLACE ";" "," spare_domains "${spare_domains}")
set_tests_properties(dds_start_race PROPERTIES ENVIRONMENT SUBTASK_TEST_SPARE_DOMAINS=${spare_domains})
# Its nodes' threads on SCHED_FIFO would keep the cores from tests beside it that time a peer.
set_tests_properties(dds_thread_priority PROPERTIES RUN_SERIAL TRUE)
if(SUBTASK_SANITIZE)  # AddressSanitizer holds freed memory in quarantine: resident size tells nothing
  set_tests_properties(dds_plant_memory_flat PROPERTIES DISABLED TRUE)
  set_tests_properties(dds_lockstep_matches_in_process dds_watchdog_realtime PROPERTIES ENVIRONMENT
    SUBTASK_TEST_SANITIZED=1)
endif()

# The realtime bench (bench/realtime_bench.py) runs, briefly, and prints its one JSON line: on
# the default scheduler, and on SCHED_FIFO with the memory locked where the process may (77:
# skipped). Its figures are measured by hand (docs/performance.md), never asserted.
foreach(scheduling default fifo)
  subtask_test_domains(domain)
  set(name realtime_bench_runs)
  set(guard "")
  set(sets "")
  if(scheduling STREQUAL fifo)
    set(name realtime_bench_runs_fifo)
    set(guard "chrt -f 80 true && [ $(id -u) = 0 ] || exit 77\n")
    set(sets "--set dds.realtime_priority=70 --set plant.realtime_priority=80 --set plant.lock_memory=true")
  endif()
  add_test(NAME ${name} COMMAND bash -c "${guard}exec /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/realtime_bench.py \
    ${CMAKE_BINARY_DIR} --seconds 1 --domain ${domain} ${sets}")
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
    PASS_REGULAR_EXPRESSION "\"driver_paused_trip_ms\": [0-9]")
endforeach()

# The sweep bench (bench/sweep_bench.py, docs/sweeps.md) runs, on a tiny grid, and prints its one
# JSON line (it fails if its three ways give different tables); its figures are measured by hand.
if(TARGET subtask_python)
  add_test(NAME sweep_bench_runs COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/sweep_bench.py ${CMAKE_BINARY_DIR}
    --points 4 --duration 0.2 --repeats 1)
  set_tests_properties(sweep_bench_runs PROPERTIES TIMEOUT 300 ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;${preload}"
    PASS_REGULAR_EXPRESSION "\"dask_points_per_s\": [0-9]")
endif()

# The live view, met by Foxglove's WebSocket protocol client (tests/live_test.sh; npm packages).
subtask_test_domains(domain)
add_test(NAME live_foxglove_client COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_test.sh ${CMAKE_BINARY_DIR}/bin
  ${PROJECT_SOURCE_DIR} ${domain} ${CMAKE_BINARY_DIR})
set_tests_properties(live_foxglove_client PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
if(SUBTASK_SANITIZE)  # it leaves `run --live`, the views' feed from another tap, to the Release suite
  set_tests_properties(live_foxglove_client PROPERTIES ENVIRONMENT SUBTASK_TEST_SANITIZED=1)
endif()

# The built-in page in Debian's headless Chromium, live and on replay (tests/page_test.sh; its
# screenshots stay in BUILD/page_test).
subtask_test_domains(domain)
add_test(NAME live_page_chromium COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/page_test.sh ${CMAKE_BINARY_DIR}/bin
  ${PROJECT_SOURCE_DIR} ${domain} ${CMAKE_BINARY_DIR})
set_tests_properties(live_page_chromium PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)

# The live view's bench (bench/live_bench.py, docs/live.md) runs, briefly, and prints its one JSON
# line; its figures are measured by hand.
subtask_test_domains(domain)
add_test(NAME live_bench_runs COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/live_bench.py ${CMAKE_BINARY_DIR}
  --rounds 1 --duration 0.5 --domain ${domain})
set_tests_properties(live_bench_runs PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "\"live_over_without_median\": [0-9]")

# Recordings (tests/recording_test.sh).
foreach(case counts_match_steps paused_recorder paused_recorder_realtime killed_recorder bad_input damaged_files foxglove_reader plot_report
    disk_full sim_matches_run)
  subtask_test_domains(domain)
  add_test(NAME recording_${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/recording_test.sh ${case}
    ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${domain} ${CMAKE_BINARY_DIR})
  set_tests_properties(recording_${case} PROPERTIES TIMEOUT 600)
endforeach()

# The Python front end (tests/python, pytest), where the module is built: one test per file.
if(TARGET subtask_python)
  # Under the sanitizers the Python sweep runs on threads only: its Dask cases add no C++ of
  # ours (the bindings are the threads' too) and Dask's worker processes are slow there. The
  # Python nodes' whole runs for bit-identity are the Release suite's: their kits' code runs
  # under the sanitizers in the shorter cases.
  if(SUBTASK_SANITIZE)
    set(python_sweep_selection -k test_threads_equal_the_cli)
    set(python_nodes_selection -k "not gives_the_cpp_bits and not replaces_the_cpp_one")
  endif()
  foreach(part core runs nodes docs sweep)
    subtask_test_domains(python_domain)
    add_test(NAME python_${part} COMMAND ${SUBTASK_PYTHON} -m pytest -q -p no:cacheprovider
      ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${part}.py ${python_${part}_selection})
    set_tests_properties(python_${part} PROPERTIES TIMEOUT 900 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SUBTASK_SOURCE_DIR=${PROJECT_SOURCE_DIR};SUBTASK_BIN_DIR=${CMAKE_BINARY_DIR}/bin;SUBTASK_TEST_DDS_DOMAIN=${python_domain};${preload}")
  endforeach()
  # The installed package (cmake --install) imports and runs outside the build tree.
  add_test(NAME python_install COMMAND bash -c
    "set -e; d=$(mktemp -d); trap 'rm -rf $d' EXIT; ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --component python --prefix $d >/dev/null; cd $d; PYTHONPATH=$d/${SUBTASK_PYTHON_INSTALL_DIR} ${SUBTASK_PYTHON} -c \"import subtask, sys; assert subtask.__file__.startswith('$d'), subtask.__file__; r = subtask.simulate('${PROJECT_SOURCE_DIR}/configs/paper_sim1.json', set={'duration': 0.01}); assert r.q.shape == (10, 7); help(subtask)\" >/dev/null")
  set_tests_properties(python_install PROPERTIES ENVIRONMENT "${preload}")
endif()

# A new build folder has no test timings yet (ctest keeps them in Testing/Temporary): the longest
# cases start first, so that none of them runs alone at the end. Rough seconds on two cores.
foreach(case_cost readme_commands:240 docs_figures:180 dds_plant_memory_flat:120 dds_lockstep_matches_in_process:110
    python_nodes:85 python_docs:70 live_page_chromium:60 rust_crates:60 live_foxglove_client:55 recording_plot_report:50
    recording_killed_recorder:45 cmake_package:35)
  string(REPLACE ":" ";" case_cost ${case_cost})
  list(GET case_cost 0 case)
  list(GET case_cost 1 cost)
  if(TEST ${case})
    set_tests_properties(${case} PROPERTIES COST ${cost})
  endif()
endforeach()
