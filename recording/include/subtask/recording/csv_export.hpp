// A recording as CSV: one file per topic ("/" in topic names becomes "_"), one row per message,
// one column per field (sequences as name_0, name_1, ... up to the longest value), after the
// log and publish times [ns]. A foxglove::FrameTransforms channel gets one row per transform.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "subtask/recording/cdr_decoder.hpp"
#include "subtask/recording/mcap_reader.hpp"

namespace subtask::recording {

// The IDL struct of each channel of a recording, from the schemas it embeds.
class ChannelTypes {
 public:
  explicit ChannelTypes(const McapContents& file);
  // nullptr where the channel's schema is not the project's OMG IDL over CDR (frame_transforms.hpp
  // reads foxglove::FrameTransforms).
  const IdlStruct* of(std::uint16_t channel_id) const;

 private:
  std::map<std::uint16_t, std::map<std::string, IdlStruct>> idl_;  // by schema id
  std::map<std::uint16_t, const IdlStruct*> channels_;
};

// Whether channel `channel_id` carries foxglove::FrameTransforms (frame_transforms.hpp).
bool is_frame_transforms(const McapContents& file, std::uint16_t channel_id);

// Throws DecodeError for a message it cannot decode, std::runtime_error for I/O.
void export_csv(const McapContents& file, const std::string& dir);

}  // namespace subtask::recording
