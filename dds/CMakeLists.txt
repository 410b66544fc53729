# subtask::dds — the DDS layer every node shares: participants from XML profiles, typed
# listener-driven readers and writers, per-topic QoS, sample conversions, the start handshake and
# the node scaffolding.
subtask_add_library(dds
  src/stop.cpp
  src/participant.cpp
  src/topics.cpp
  src/raw_type.cpp
  src/step_filter.cpp
  src/convert.cpp
  src/node.cpp
  src/handshake.cpp)
target_link_libraries(subtask_dds PUBLIC subtask::idl subtask::runtime)

# subtask::dds_recording — the tools that record a run over DDS (the recorder, the launcher's
# step collector, the in-process recorder, the arm in a recording), for the CLI and Python; no
# node links them (the test nodes_link_no_recording_tools).
subtask_add_library(dds_recording
  src/step_collector.cpp
  src/recorder.cpp
  src/in_process_recorder.cpp
  src/recorded_arm.cpp)
target_link_libraries(subtask_dds_recording PUBLIC subtask::dds subtask::recording)
