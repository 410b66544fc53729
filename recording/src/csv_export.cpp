#include "subtask/recording/csv_export.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "subtask/recording/frame_transforms.hpp"

namespace subtask::recording {

ChannelTypes::ChannelTypes(const McapContents& file) {
  for (const auto& [id, channel] : file.channels) {
    channels_[id] = nullptr;
    const auto schema = file.schemas.find(channel.schema_id);
    if (schema == file.schemas.end() || schema->second.encoding != "omgidl" || channel.message_encoding != "cdr") continue;
    if (schema->second.name == kFrameTransformsSchema) continue;  // nested types: export_csv has its own reader
    if (!idl_.count(schema->first)) idl_[schema->first] = parse_idl(schema->second.data);
    const auto& structs = idl_[schema->first];
    if (const auto it = structs.find(schema->second.name); it != structs.end()) channels_[id] = &it->second;
  }
}

bool is_frame_transforms(const McapContents& file, std::uint16_t channel_id) {
  const auto schema = file.schemas.find(file.channels.at(channel_id).schema_id);
  return schema != file.schemas.end() && schema->second.name == kFrameTransformsSchema;
}

const IdlStruct* ChannelTypes::of(std::uint16_t channel_id) const {
  const auto it = channels_.find(channel_id);
  return it == channels_.end() ? nullptr : it->second;
}

namespace {

std::string csv_path(const std::string& dir, std::string topic) {
  std::replace(topic.begin(), topic.end(), '/', '_');
  return dir + "/" + topic + ".csv";
}

// One row per transform: the message's times, its index in the message, then the transform.
void export_frame_transforms(const McapContents& file, std::uint16_t channel_id, const std::string& path) {
  std::ofstream csv(path);
  csv.precision(17);
  csv << "log_time_ns,publish_time_ns,index,timestamp_ns,parent_frame_id,child_frame_id,"
         "translation_x,translation_y,translation_z,rotation_x,rotation_y,rotation_z,rotation_w\n";
  for (const McapMessage& m : file.messages) {
    if (m.channel_id != channel_id) continue;
    const std::vector<FrameTransform> transforms = decode_frame_transforms(m.data);
    for (std::size_t i = 0; i < transforms.size(); ++i) {
      const FrameTransform& t = transforms[i];
      csv << m.log_time << ',' << m.publish_time << ',' << i << ',' << t.time_ns << ",\"" << t.parent << "\",\""
          << t.child << '"';
      for (double v : t.translation) csv << ',' << v;
      for (double v : t.rotation) csv << ',' << v;
      csv << '\n';
    }
  }
  if (!csv) throw std::runtime_error(path + ": cannot write");
}

}  // namespace

void export_csv(const McapContents& file, const std::string& dir) {
  const ChannelTypes types(file);
  std::map<std::uint16_t, std::vector<std::pair<const McapMessage*, std::vector<IdlValue>>>> rows;
  for (const McapMessage& m : file.messages) {
    const IdlStruct* type = types.of(m.channel_id);
    if (type) {
      rows[m.channel_id].emplace_back(&m, decode_cdr(*type, m.data));
    } else if (!is_frame_transforms(file, m.channel_id)) {
      throw DecodeError("channel " + file.channels.at(m.channel_id).topic + " has no decodable schema");
    }
  }
  std::filesystem::create_directories(dir);
  for (const auto& [id, channel] : file.channels) {
    if (is_frame_transforms(file, id)) export_frame_transforms(file, id, csv_path(dir, channel.topic));
  }
  for (const auto& [id, channel] : file.channels) {
    const IdlStruct* type = types.of(id);
    if (!type) continue;
    std::vector<std::size_t> widths(type->fields.size(), 0);  // a sequence empty in every row has no column
    for (const auto& row : rows[id]) {
      for (std::size_t f = 0; f < type->fields.size(); ++f) {
        if (const auto* seq = std::get_if<std::vector<double>>(&row.second[f])) widths[f] = std::max(widths[f], seq->size());
        if (const auto* seq = std::get_if<std::vector<std::string>>(&row.second[f])) {
          widths[f] = std::max(widths[f], seq->size());
        }
      }
    }
    const std::string path = csv_path(dir, channel.topic);
    std::ofstream csv(path);
    csv.precision(17);
    csv << "log_time_ns,publish_time_ns";
    for (std::size_t f = 0; f < type->fields.size(); ++f) {
      if (type->fields[f].is_sequence()) {
        for (std::size_t i = 0; i < widths[f]; ++i) csv << ',' << type->fields[f].name << '_' << i;
      } else {
        csv << ',' << type->fields[f].name;
      }
    }
    csv << '\n';
    for (const auto& [m, values] : rows[id]) {
      csv << m->log_time << ',' << m->publish_time;
      for (std::size_t f = 0; f < values.size(); ++f) {
        std::visit([&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::vector<double>>) {
            for (std::size_t i = 0; i < widths[f]; ++i) {
              csv << ',';
              if (i < v.size()) csv << v[i];
            }
          } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
            for (std::size_t i = 0; i < widths[f]; ++i) csv << ",\"" << (i < v.size() ? v[i] : "") << '"';
          } else if constexpr (std::is_same_v<T, std::string>) {
            csv << ",\"" << v << '"';
          } else if constexpr (std::is_same_v<T, bool>) {
            csv << ',' << (v ? 1 : 0);
          } else {
            csv << ',' << v;
          }
        }, values[f]);
      }
      csv << '\n';
    }
    if (!csv) throw std::runtime_error(path + ": cannot write");
  }
}

}  // namespace subtask::recording
