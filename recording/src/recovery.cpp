#include "subtask/recording/recovery.hpp"

#include <cstdio>
#include <filesystem>
#include <map>

#include "subtask/recording/csv_export.hpp"
#include "subtask/recording/frame_transforms.hpp"
#include "subtask/recording/mcap_reader.hpp"

namespace subtask::recording {
namespace {

// Decodes `m` as export_csv does; DecodeError if it does not.
void decode(const McapContents& file, const ChannelTypes& types, const McapMessage& m) {
  if (const IdlStruct* type = types.of(m.channel_id)) {
    decode_cdr(*type, m.data);
  } else if (is_frame_transforms(file, m.channel_id)) {
    decode_frame_transforms(m.data);
  } else {
    throw DecodeError("channel " + file.channels.at(m.channel_id).topic + " has no decodable schema");
  }
}

// Drops from `file` each schema the decoder cannot read, and then each message that does not
// decode under its channel's schema, with a note per schema and per channel.
void keep_decodable(McapContents& file, std::vector<std::string>& notes) {
  for (auto it = file.schemas.begin(); it != file.schemas.end();) {
    try {
      if (it->second.encoding == "omgidl" && it->second.name != kFrameTransformsSchema) parse_idl(it->second.data);
      ++it;
    } catch (const DecodeError& e) {
      notes.push_back("schema '" + it->second.name + "' cannot be read (" + e.what() + "): its messages are dropped");
      it = file.schemas.erase(it);
    }
  }
  const ChannelTypes types(file);
  std::map<std::uint16_t, std::size_t> dropped;  // by channel
  std::vector<McapMessage> kept;
  kept.reserve(file.messages.size());
  for (McapMessage& m : file.messages) {
    try {
      decode(file, types, m);
      kept.push_back(std::move(m));
    } catch (const DecodeError&) {
      ++dropped[m.channel_id];
    }
  }
  for (const auto& [id, count] : dropped) {
    notes.push_back(std::to_string(count) + " messages on " + file.channels.at(id).topic + " do not decode: dropped");
  }
  file.messages = std::move(kept);
}

void write(const McapContents& in, const std::string& path) {
  McapWriter out(path);
  std::map<std::uint16_t, std::uint16_t> schema_ids, channel_ids;
  for (const auto& [id, s] : in.schemas) schema_ids[id] = out.add_schema(s.name, s.encoding, s.data);
  for (const auto& [id, c] : in.channels) {
    channel_ids[id] = out.add_channel(schema_ids.count(c.schema_id) ? schema_ids[c.schema_id] : 0, c.topic,
                                      c.message_encoding, c.metadata);
  }
  for (const McapAttachment& a : in.attachments) out.add_attachment(a);
  for (const McapMetadata& m : in.metadata) out.add_metadata(m);
  for (const McapMessage& m : in.messages) {
    out.write(channel_ids.at(m.channel_id), m.log_time, m.publish_time, m.data.data(), m.data.size());
  }
  out.close();
}

}  // namespace

Recovery recover_mcap(const std::string& in_path, const std::string& out_path) {
  McapContents in = read_mcap(in_path, ReadMode::recover);
  Recovery r;
  r.was_complete = in.complete;
  r.chunks = in.chunks;
  r.notes = in.damaged;
  if (!in.truncation.empty()) r.notes.push_back(in.truncation);
  keep_decodable(in, r.notes);
  r.messages = in.messages.size();
  if (in.messages.empty()) throw McapError(in_path + ": no message can be recovered");
  // Written beside the destination and moved there only once it reads back: a failed recovery
  // leaves no file that a reader would refuse, and an earlier file in its place stays.
  const std::string part = out_path + ".part";
  try {
    write(in, part);
    const McapContents back = read_mcap(part);
    const ChannelTypes types(back);
    for (const McapMessage& m : back.messages) decode(back, types, m);
    if (back.messages.size() != in.messages.size()) throw McapError("it holds fewer messages than were written");
  } catch (const std::exception& e) {
    std::remove(part.c_str());
    throw McapError(out_path + ": the recovered file does not read back (" + e.what() + ")");
  }
  std::filesystem::rename(part, out_path);
  return r;
}

}  // namespace subtask::recording
