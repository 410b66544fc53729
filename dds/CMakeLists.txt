# subtask::dds_config — the config's "dds" section and "mode" (subtask/dds/config.hpp), without
# Fast DDS, so that runtime's RunConfig holds them and the transport needs no runtime.
subtask_add_library(dds_config src/config.cpp)
target_link_libraries(subtask_dds_config PRIVATE subtask::core)

# subtask::dds — the transport: participants from XML profiles, typed listener-driven readers and
# writers, the topic and role table with each endpoint's QoS, the lockstep's step filter. It knows
# a run config only by its dds section (dds_transport_links_no_runtime).
subtask_add_library(dds
  src/stop.cpp
  src/participant.cpp
  src/topics.cpp
  src/raw_type.cpp
  src/step_filter.cpp)
target_link_libraries(subtask_dds PUBLIC subtask::idl subtask::dds_config)

# subtask::dds_node — the node scaffolding over it: a node's command line and exit codes, the
# start handshake, samples to and from the runtime's types.
subtask_add_library(dds_node
  src/convert.cpp
  src/node.cpp
  src/handshake.cpp)
target_link_libraries(subtask_dds_node PUBLIC subtask::dds subtask::runtime)

# subtask::dds_recording — the tools that record a run over DDS (the recorder, the launcher's
# step collector, the in-process recorder, the arm in a recording), for the CLI and Python; no
# node links them (the test nodes_link_no_recording_tools).
subtask_add_library(dds_recording
  src/step_collector.cpp
  src/recorder.cpp
  src/in_process_recorder.cpp
  src/recorded_arm.cpp)
target_link_libraries(subtask_dds_recording PUBLIC subtask::dds_node subtask::recording)
