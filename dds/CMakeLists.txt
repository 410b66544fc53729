# subtask::dds — the one DDS layer every node shares: participants from XML profiles, typed
# listener-driven readers and writers, per-topic QoS, sample conversions, the node scaffolding.
add_library(subtask_dds
  src/stop.cpp
  src/participant.cpp
  src/topics.cpp
  src/convert.cpp
  src/node.cpp
  src/step_collector.cpp
  src/recorder.cpp)
add_library(subtask::dds ALIAS subtask_dds)
target_include_directories(subtask_dds PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(subtask_dds PUBLIC subtask::idl subtask::runtime subtask::recording PRIVATE subtask_warnings)
