// Reading recordings: `subtask info FILE`, `subtask export FILE --csv DIR`,
// `subtask recover IN OUT`. A file that is not MCAP, damaged or cut short exits with code 2.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "subtask/recording/cdr_decoder.hpp"
#include "subtask/recording/csv_export.hpp"
#include "subtask/recording/mcap_reader.hpp"
#include "subtask/recording/recovery.hpp"
#include "subtask/recording/step_counter.hpp"
#include "subtask/runtime/exit_codes.hpp"

namespace subtask::cli {
namespace {

using namespace subtask::recording;

int usage_error(const char* command, const std::string& message) {
  std::fprintf(stderr, "subtask %s: %s\n", command, message.c_str());
  return runtime::kExitUsage;
}

int print_info(const std::string& path) {
  try {
    const McapContents file = read_mcap(path);
    const ChannelTypes types(file);
    struct Stats {
      std::uint64_t count = 0, first = 0, last = 0;  // log times [ns]
      StepCounter steps;
    };
    std::map<std::uint16_t, Stats> stats;
    for (const McapMessage& m : file.messages) {
      Stats& s = stats[m.channel_id];
      if (s.count == 0) s.first = m.log_time;
      s.last = m.log_time;
      ++s.count;
      const IdlStruct* type = types.of(m.channel_id);
      if (!type || type->fields.empty() || type->fields[0].name != "k") continue;
      s.steps.add(std::get<std::int64_t>(decode_cdr(*type, m.data)[0]));
    }
    nlohmann::json out{{"file", path}, {"messages", file.messages.size()}, {"chunks", file.chunks}};
    for (const auto& [id, channel] : file.channels) {
      const Stats& s = stats[id];
      nlohmann::json t{{"topic", channel.topic},
                       {"type", file.schemas.count(channel.schema_id) ? file.schemas.at(channel.schema_id).name : ""},
                       {"count", s.count},
                       {"time_span_s", s.count ? static_cast<double>(s.last - s.first) * 1e-9 : 0.0}};
      if (s.steps.any) {
        t["step_counter"] = {{"first", s.steps.first}, {"last", s.steps.last}, {"missing", s.steps.missing},
                             {"repeated", s.steps.repeated}};
      }
      out["topics"].push_back(t);
    }
    for (const McapAttachment& a : file.attachments) {
      out["attachments"].push_back({{"name", a.name}, {"media_type", a.media_type}, {"bytes", a.data.size()}});
    }
    for (const McapMetadata& m : file.metadata) {
      nlohmann::json keys = nlohmann::json::array();
      for (const auto& [key, value] : m.entries) keys.push_back(key);
      out["metadata"].push_back({{"name", m.name}, {"keys", keys}});
    }
    std::cout << out.dump(2) << "\n";
  } catch (const std::exception& e) {
    return usage_error("info", e.what());
  }
  return runtime::kExitOk;
}

int export_to(const std::string& path, const std::string& dir) {
  try {
    export_csv(read_mcap(path), dir);
  } catch (const std::exception& e) {
    return usage_error("export", e.what());
  }
  return runtime::kExitOk;
}

int recover(const std::string& in_path, const std::string& out_path) {
  try {
    const Recovery r = recover_mcap(in_path, out_path);
    for (const std::string& note : r.notes) std::fprintf(stderr, "subtask recover: %s\n", note.c_str());
    std::fprintf(stderr, "subtask recover: %zu messages from %zu complete chunks%s\n", r.messages, r.chunks,
                 r.was_complete ? " (the file was complete)" : "");
  } catch (const std::exception& e) {
    return usage_error("recover", e.what());
  }
  return runtime::kExitOk;
}

}  // namespace

Run info_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  app.footer("Prints topics, types, message counts, time span and gaps in the step counter as JSON,\n"
             "and the attachments and metadata records the file holds.");
  app.add_option("FILE", *path, "a recording (.mcap)")->required();
  return [path] { return print_info(*path); };
}

Run export_command(CLI::App& app) {
  auto paths = std::make_shared<std::pair<std::string, std::string>>();
  app.footer("Writes DIR/<topic>.csv: one row per message, one column per field (sequences as name_0,\n"
                  "name_1, ...).");
  app.add_option("FILE", paths->first, "a recording (.mcap)")->required();
  app.add_option("--csv", paths->second, "the folder to write")->required()->type_name("DIR");
  return [paths] { return export_to(paths->first, paths->second); };
}

Run recover_command(CLI::App& app) {
  auto paths = std::make_shared<std::pair<std::string, std::string>>();
  app.footer("Writes the complete chunks of a recording cut short (e.g. by a killed recorder) as a\n"
                  "complete file.");
  app.add_option("IN", paths->first, "the damaged recording")->required();
  app.add_option("OUT", paths->second, "the file to write")->required();
  return [paths] { return recover(paths->first, paths->second); };
}

}  // namespace subtask::cli
