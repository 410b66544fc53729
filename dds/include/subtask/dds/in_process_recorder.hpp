// Records an in-process run (runtime::run_in_process, `subtask sim --out`) to MCAP as the
// launcher records a DDS run: the same channels, schemas and samples (the nodes' own
// conversions, serialized by Fast DDS's type support), the robot description and the link
// frames, so `info`, `export` and `plot` read both alike. Log and publish times are each
// sample's simulated time t [ns since t = 0] (Recorder's log times too). Like Recorder, a write
// error (a full disk) ends the recording, not the run; the file keeps every chunk written
// before it.
#pragma once

#include <cstdint>
#include <string>

#include "subtask/msg/subtask.h"
#include "subtask/recording/mcap_writer.hpp"
#include "subtask/runtime/in_process_run.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::dds {

class InProcessRecorder : public runtime::RunObserver {
 public:
  // Creates `path` (std::runtime_error if it cannot).
  InProcessRecorder(const runtime::RunConfig& config, const std::string& path);

  void step(const runtime::StepRecord& step) override;
  void end(const runtime::JointState& final_state) override;  // records it and finishes the file

  // The first write error and what it cost ("" if none).
  std::string error() const;

 private:
  template <typename PubSub, typename Msg>
  void write(std::uint16_t channel, Msg& m);  // logged at its simulated time m.t()
  void write_frames(const runtime::JointState& state);  // the arm's link frames (link_frames())

  const runtime::RunConfig& config_;
  recording::McapWriter writer_;
  std::uint16_t state_, torque_, setpoint_, controller_status_, plant_status_, frames_;
  msg::PlantStatus plant_status_msg_;  // kept across steps: its safe state latches
  std::uint64_t clamped_steps_ = 0;
};

}  // namespace subtask::dds
