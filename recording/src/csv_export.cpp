#include "subtask/recording/csv_export.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace subtask::recording {

ChannelTypes::ChannelTypes(const McapContents& file) {
  for (const auto& [id, channel] : file.channels) {
    channels_[id] = nullptr;
    const auto schema = file.schemas.find(channel.schema_id);
    if (schema == file.schemas.end() || schema->second.encoding != "omgidl" || channel.message_encoding != "cdr") continue;
    if (!idl_.count(schema->first)) idl_[schema->first] = parse_idl(schema->second.data);
    const auto& structs = idl_[schema->first];
    if (const auto it = structs.find(schema->second.name); it != structs.end()) channels_[id] = &it->second;
  }
}

const IdlStruct* ChannelTypes::of(std::uint16_t channel_id) const {
  const auto it = channels_.find(channel_id);
  return it == channels_.end() ? nullptr : it->second;
}

void export_csv(const McapContents& file, const std::string& dir) {
  const ChannelTypes types(file);
  std::map<std::uint16_t, std::vector<std::pair<const McapMessage*, std::vector<IdlValue>>>> rows;
  for (const McapMessage& m : file.messages) {
    const IdlStruct* type = types.of(m.channel_id);
    if (!type) throw DecodeError("channel " + file.channels.at(m.channel_id).topic + " has no decodable schema");
    rows[m.channel_id].emplace_back(&m, decode_cdr(*type, m.data));
  }
  std::filesystem::create_directories(dir);
  for (const auto& [id, channel] : file.channels) {
    const IdlStruct* type = types.of(id);
    if (!type) continue;
    std::vector<std::size_t> widths(type->fields.size(), 1);
    for (const auto& row : rows[id]) {
      for (std::size_t f = 0; f < type->fields.size(); ++f) {
        if (const auto* seq = std::get_if<std::vector<double>>(&row.second[f])) widths[f] = std::max(widths[f], seq->size());
        if (const auto* seq = std::get_if<std::vector<std::string>>(&row.second[f])) {
          widths[f] = std::max(widths[f], seq->size());
        }
      }
    }
    std::string name = channel.topic;
    std::replace(name.begin(), name.end(), '/', '_');
    const std::string path = dir + "/" + name + ".csv";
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
