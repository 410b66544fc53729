# subtask::dds — the one DDS layer every node shares: participants from XML profiles, typed
# listener-driven readers and writers, per-topic QoS, sample conversions, the node scaffolding.
subtask_add_library(dds
  src/stop.cpp
  src/participant.cpp
  src/topics.cpp
  src/raw_type.cpp
  src/step_filter.cpp
  src/convert.cpp
  src/node.cpp
  src/handshake.cpp
  src/step_collector.cpp
  src/recorder.cpp
  src/in_process_recorder.cpp
  src/recorded_arm.cpp)
target_link_libraries(subtask_dds PUBLIC subtask::idl subtask::runtime subtask::recording)
