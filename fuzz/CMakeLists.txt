# libFuzzer targets (clang, SUBTASK_FUZZ=ON; scripts/fuzz.sh builds and runs them). Every input
# must end in the reader's own error, never in a crash, a hang or a sanitizer report. Seed
# corpora: corpus/<target>/.

# Coverage for the readers the targets call, and only for them: the whole project instrumented
# made the sanitized test suite 3.5 times slower (a paper simulation took 7.2 s, not 2.0 s).
# The paths are absolute: relative ones name files of this folder, whatever DIRECTORY says.
set(core ${PROJECT_SOURCE_DIR}/core/src)
set(runtime ${PROJECT_SOURCE_DIR}/runtime/src)
set(recording ${PROJECT_SOURCE_DIR}/recording/src)
set_source_files_properties(${core}/urdf_loader.cpp ${core}/bounded_read.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/core
  PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
set_source_files_properties(${runtime}/config_reader.cpp ${runtime}/run_config.cpp DIRECTORY ${PROJECT_SOURCE_DIR}/runtime
  PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
set_source_files_properties(${recording}/mcap_format.cpp ${recording}/mcap_reader.cpp ${recording}/cdr_decoder.cpp
  DIRECTORY ${PROJECT_SOURCE_DIR}/recording PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
foreach(target urdf config mcap cdr)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE subtask_warnings)
endforeach()
target_link_libraries(fuzz_urdf PRIVATE subtask::urdf)
target_link_libraries(fuzz_config PRIVATE subtask::runtime)
target_compile_definitions(fuzz_config PRIVATE SUBTASK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_mcap PRIVATE subtask::recording)
target_link_libraries(fuzz_cdr PRIVATE subtask::recording subtask::idl)
