# subtask::recording — MCAP writing and reading, and decoding recorded CDR with its IDL schema.
# No DDS here: any tool can read a recording.
add_library(subtask_recording
  src/mcap_format.cpp
  src/mcap_writer.cpp
  src/mcap_reader.cpp
  src/cdr_decoder.cpp
  src/csv_export.cpp)
add_library(subtask::recording ALIAS subtask_recording)
target_include_directories(subtask_recording PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(subtask_recording PRIVATE subtask_warnings)
