cmake_minimum_required(VERSION 3.22)
project(subtask VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SUBTASK_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(SUBTASK_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SUBTASK_FUZZ "Build the libFuzzer targets in fuzz/ (clang; scripts/fuzz.sh)" OFF)
option(SUBTASK_BUILD_TESTS "Build the test suite" ON)
option(SUBTASK_BUILD_BENCH "Build the benchmark program (needs Google Benchmark and Orocos KDL)" ON)

# Warnings for the project's own targets only (never for imported ones).
add_library(subtask_warnings INTERFACE)
target_compile_options(subtask_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  $<$<BOOL:${SUBTASK_WERROR}>:-Werror>)
if(SUBTASK_SANITIZE)
  # Any undefined behaviour ends the program, so a test sees it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # One shared runtime for every program and library (GCC's default; clang links a static one
  # into each executable unless told): programs built without the sanitizers (Python, the Rust
  # tests, the installed C example) then load the sanitized libraries with that runtime
  # preloaded (tests/CMakeLists.txt), and their children share it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(runtime libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so)
    add_link_options(-shared-libsan)
  else()
    set(runtime libasan.so)
  endif()
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime}
    OUTPUT_VARIABLE SUBTASK_SANITIZER_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  get_filename_component(runtime_dir ${SUBTASK_SANITIZER_RUNTIME} DIRECTORY)
  add_link_options(-Wl,-rpath,${runtime_dir})
endif()
if(SUBTASK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SUBTASK_FUZZ needs clang (libFuzzer): CXX=clang++ CC=clang")
  endif()
endif()

# subtask_add_library(NAME source...): the library subtask_NAME, aliased subtask::NAME, with
# its public headers in include/ beside this call and the project's warnings.
function(subtask_add_library name)
  add_library(subtask_${name} ${ARGN})
  add_library(subtask::${name} ALIAS subtask_${name})
  target_include_directories(subtask_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(subtask_${name} PRIVATE subtask_warnings)
  set_target_properties(subtask_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# subtask::plant_engines: every plant engine of the build (subtask/plant_engine.hpp), each
# library linked whole so that its registration is not dropped. An engine's library adds itself
# with subtask_add_plant_engine(NAME); a program that makes plants links subtask::plant_engines
# and no engine library by name (the linker refuses one library linked both ways).
add_library(subtask_plant_engines INTERFACE)
add_library(subtask::plant_engines ALIAS subtask_plant_engines)
function(subtask_add_plant_engine name)
  target_link_libraries(subtask_plant_engines INTERFACE
    "$<BUILD_INTERFACE:$<LINK_LIBRARY:WHOLE_ARCHIVE,subtask_${name}>>"
    "$<INSTALL_INTERFACE:$<LINK_LIBRARY:WHOLE_ARCHIVE,subtask::${name}>>")
endfunction()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(Simbody REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(fastcdr REQUIRED)

# Every executable lands in build/bin, so the launcher finds the nodes beside itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_subdirectory(core)
add_subdirectory(simbody)
add_subdirectory(mujoco)
add_subdirectory(runtime)
add_subdirectory(recording)
add_subdirectory(live)
add_subdirectory(web)
add_subdirectory(idl)
add_subdirectory(dds)
add_subdirectory(plant_node)
add_subdirectory(examples/udp_arm)
add_subdirectory(controller_node)
add_subdirectory(trajectory_node)
add_subdirectory(cli)
add_subdirectory(python)
add_subdirectory(c)

include(cmake/install.cmake)

if(SUBTASK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SUBTASK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SUBTASK_FUZZ)
  add_subdirectory(fuzz)
endif()
