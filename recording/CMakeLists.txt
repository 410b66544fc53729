# subtask::recording — MCAP writing and reading, and decoding recorded CDR with its IDL schema.
# No DDS here: any tool can read a recording.
subtask_add_library(recording
  src/mcap_format.cpp
  src/mcap_writer.cpp
  src/mcap_reader.cpp
  src/cdr_decoder.cpp
  src/cdr_encoder.cpp
  src/csv_export.cpp
  src/recovery.cpp
  src/robot_description.cpp
  src/frame_transforms.cpp)
find_package(ZLIB REQUIRED)  # CRC-32
target_link_libraries(subtask_recording PRIVATE ZLIB::ZLIB)
