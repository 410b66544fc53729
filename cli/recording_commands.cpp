// Reading recordings: `subtask info FILE`, `subtask export FILE --csv DIR`,
// `subtask recover IN OUT`. A file that is not MCAP, damaged or cut short exits with code 2.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "subtask/recording/cdr_decoder.hpp"
#include "subtask/recording/mcap_reader.hpp"

namespace subtask::cli {
namespace {

using namespace subtask::recording;

// The decoder of each channel (by the struct its schema names), or nullptr.
std::map<std::uint16_t, const IdlStruct*> channel_types(const McapContents& file,
                                                        std::map<std::uint16_t, std::map<std::string, IdlStruct>>& idl) {
  std::map<std::uint16_t, const IdlStruct*> types;
  for (const auto& [id, channel] : file.channels) {
    const auto schema = file.schemas.find(channel.schema_id);
    types[id] = nullptr;
    if (schema == file.schemas.end() || schema->second.encoding != "omgidl" || channel.message_encoding != "cdr") continue;
    if (!idl.count(schema->first)) idl[schema->first] = parse_idl(schema->second.data);
    const auto& structs = idl[schema->first];
    if (const auto it = structs.find(schema->second.name); it != structs.end()) types[id] = &it->second;
  }
  return types;
}

int usage_error(const char* command, const std::string& message) {
  std::fprintf(stderr, "subtask %s: %s\n", command, message.c_str());
  return 2;
}

}  // namespace

int info_command(const Args& args) {
  if (args.size() != 1 || args[0].rfind("--", 0) == 0) {
    std::fputs("usage: subtask info FILE.mcap\nPrints topics, types, message counts, time span and gaps in the step counter as JSON.\n",
               args.size() == 1 && args[0] == "--help" ? stdout : stderr);
    return args.size() == 1 && args[0] == "--help" ? 0 : 2;
  }
  try {
    const McapContents file = read_mcap(args[0]);
    std::map<std::uint16_t, std::map<std::string, IdlStruct>> idl;
    const auto types = channel_types(file, idl);
    struct Stats {
      std::uint64_t count = 0, first = 0, last = 0, missing = 0, repeated = 0;
      std::int64_t k_first = 0, k_last = -1;
      bool has_k = false;
    };
    std::map<std::uint16_t, Stats> stats;
    for (const McapMessage& m : file.messages) {
      Stats& s = stats[m.channel_id];
      if (s.count == 0) s.first = m.log_time;
      s.last = m.log_time;
      ++s.count;
      const IdlStruct* type = types.at(m.channel_id);
      if (!type || type->fields.empty() || type->fields[0].name != "k") continue;
      const auto k = std::get<std::int64_t>(decode_cdr(*type, m.data)[0]);
      if (!s.has_k) {
        s.k_first = k;
      } else if (k <= s.k_last) {
        ++s.repeated;
      } else if (k > s.k_last + 1) {
        s.missing += static_cast<std::uint64_t>(k - s.k_last - 1);
      }
      s.has_k = true;
      s.k_last = std::max(s.k_last, k);
    }
    nlohmann::json out{{"file", args[0]}, {"messages", file.messages.size()}, {"chunks", file.chunks}};
    for (const auto& [id, channel] : file.channels) {
      const Stats& s = stats[id];
      nlohmann::json t{{"topic", channel.topic},
                       {"type", file.schemas.count(channel.schema_id) ? file.schemas.at(channel.schema_id).name : ""},
                       {"count", s.count},
                       {"time_span_s", s.count ? static_cast<double>(s.last - s.first) * 1e-9 : 0.0}};
      if (s.has_k) t["step_counter"] = {{"first", s.k_first}, {"last", s.k_last}, {"missing", s.missing}, {"repeated", s.repeated}};
      out["topics"].push_back(t);
    }
    std::cout << out.dump(2) << "\n";
  } catch (const std::exception& e) {
    return usage_error("info", e.what());
  }
  return 0;
}

int export_command(const Args& args) {
  if (args.size() != 3 || args[1] != "--csv") {
    std::fputs("usage: subtask export FILE.mcap --csv DIR\nWrites DIR/<topic>.csv: one row per message, one column per field\n"
               "(sequences as name_0, name_1, ...).\n", stderr);
    return 2;
  }
  try {
    const McapContents file = read_mcap(args[0]);
    std::map<std::uint16_t, std::map<std::string, IdlStruct>> idl;
    const auto types = channel_types(file, idl);
    std::map<std::uint16_t, std::vector<std::pair<const McapMessage*, std::vector<IdlValue>>>> rows;
    for (const McapMessage& m : file.messages) {
      const IdlStruct* type = types.at(m.channel_id);
      if (!type) throw DecodeError("channel " + file.channels.at(m.channel_id).topic + " has no decodable schema");
      rows[m.channel_id].emplace_back(&m, decode_cdr(*type, m.data));
    }
    std::filesystem::create_directories(args[2]);
    for (const auto& [id, channel] : file.channels) {
      const IdlStruct& type = *types.at(id);
      // Sequence columns: as many as the longest value of the channel.
      std::vector<std::size_t> widths(type.fields.size(), 1);
      for (const auto& row : rows[id]) {
        for (std::size_t f = 0; f < type.fields.size(); ++f) {
          if (const auto* seq = std::get_if<std::vector<double>>(&row.second[f])) widths[f] = std::max(widths[f], seq->size());
        }
      }
      std::string name = channel.topic;
      std::replace(name.begin(), name.end(), '/', '_');
      std::ofstream csv(args[2] + "/" + name + ".csv");
      csv.precision(17);
      csv << "log_time_ns,publish_time_ns";
      for (std::size_t f = 0; f < type.fields.size(); ++f) {
        if (type.fields[f].kind == IdlField::Kind::double_sequence) {
          for (std::size_t i = 0; i < widths[f]; ++i) csv << ',' << type.fields[f].name << '_' << i;
        } else {
          csv << ',' << type.fields[f].name;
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
      if (!csv) throw std::runtime_error(args[2] + "/" + name + ".csv: cannot write");
    }
  } catch (const std::exception& e) {
    return usage_error("export", e.what());
  }
  return 0;
}

int recover_command(const Args& args) {
  if (args.size() != 2) {
    std::fputs("usage: subtask recover IN.mcap OUT.mcap\nWrites the complete chunks of a recording cut short (e.g. by a killed\n"
               "recorder) as a complete file.\n", stderr);
    return 2;
  }
  try {
    const McapContents in = read_mcap(args[0], ReadMode::recover);
    McapWriter out(args[1]);
    std::map<std::uint16_t, std::uint16_t> schema_ids, channel_ids;
    for (const auto& [id, s] : in.schemas) schema_ids[id] = out.add_schema(s.name, s.encoding, s.data);
    for (const auto& [id, c] : in.channels) {
      channel_ids[id] = out.add_channel(schema_ids.count(c.schema_id) ? schema_ids[c.schema_id] : 0, c.topic,
                                        c.message_encoding, c.metadata);
    }
    for (const McapMessage& m : in.messages) {
      out.write(channel_ids.at(m.channel_id), m.log_time, m.publish_time, m.data.data(), m.data.size());
    }
    out.close();
    std::fprintf(stderr, "subtask recover: %zu messages from %zu complete chunks%s%s\n", in.messages.size(), in.chunks,
                 in.truncation.empty() ? " (the file was complete)" : "; ", in.truncation.c_str());
  } catch (const std::exception& e) {
    return usage_error("recover", e.what());
  }
  return 0;
}

}  // namespace subtask::cli
