// subtask.Recording: an MCAP recording of the project, one dict of numpy arrays per topic (the
// columns of `subtask export --csv`).
#include <map>
#include <optional>
#include <vector>

#include "bindings.hpp"
#include "subtask/recording/csv_export.hpp"

namespace subtask::python {
namespace {

using recording::IdlField;
using recording::IdlValue;

// A topic's name without the run's prefix and session: the part after the last '/'.
std::string short_name(const std::string& topic) { return topic.substr(topic.find_last_of('/') + 1); }

// The decoded messages of one channel, by field, before they become arrays.
struct Table {
  const recording::IdlStruct* type = nullptr;
  std::vector<std::uint64_t> log_time, publish_time;
  std::vector<std::vector<IdlValue>> rows;
};

template <typename T>
py::array_t<T> column(const std::vector<T>& v) {
  py::array_t<T> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

// One field over every row: int64, uint64, float64 or bool arrays; a sequence of doubles as
// (rows, longest) with NaN past a shorter row's end; strings as lists.
py::object field_column(const Table& t, std::size_t f) {
  const auto rows = static_cast<py::ssize_t>(t.rows.size());
  switch (t.type->fields[f].kind) {
    case IdlField::Kind::int32:
    case IdlField::Kind::int64: {
      py::array_t<std::int64_t> out(rows);
      for (py::ssize_t r = 0; r < rows; ++r) out.mutable_at(r) = std::get<std::int64_t>(t.rows[r][f]);
      return std::move(out);
    }
    case IdlField::Kind::uint32:
    case IdlField::Kind::uint64: {
      py::array_t<std::uint64_t> out(rows);
      for (py::ssize_t r = 0; r < rows; ++r) out.mutable_at(r) = std::get<std::uint64_t>(t.rows[r][f]);
      return std::move(out);
    }
    case IdlField::Kind::float32:
    case IdlField::Kind::float64: {
      py::array_t<double> out(rows);
      for (py::ssize_t r = 0; r < rows; ++r) out.mutable_at(r) = std::get<double>(t.rows[r][f]);
      return std::move(out);
    }
    case IdlField::Kind::boolean: {
      py::array_t<bool> out(rows);
      for (py::ssize_t r = 0; r < rows; ++r) out.mutable_at(r) = std::get<bool>(t.rows[r][f]);
      return std::move(out);
    }
    case IdlField::Kind::double_sequence: {
      std::size_t width = 0;
      for (const auto& row : t.rows) width = std::max(width, std::get<std::vector<double>>(row[f]).size());
      py::array_t<double> out({rows, static_cast<py::ssize_t>(width)});
      double* data = out.mutable_data();
      for (py::ssize_t r = 0; r < rows; ++r) {
        const auto& v = std::get<std::vector<double>>(t.rows[r][f]);
        for (std::size_t i = 0; i < width; ++i) *data++ = i < v.size() ? v[i] : std::nan("");
      }
      return std::move(out);
    }
    case IdlField::Kind::string: {
      py::list out;
      for (const auto& row : t.rows) out.append(std::get<std::string>(row[f]));
      return std::move(out);
    }
    case IdlField::Kind::string_sequence: {
      py::list out;
      for (const auto& row : t.rows) out.append(std::get<std::vector<std::string>>(row[f]));
      return std::move(out);
    }
  }
  return py::none();
}

class Recording {
 public:
  Recording(const std::string& path, bool recover) : path_(path) {
    py::gil_scoped_release unlocked;
    const recording::McapContents file =
        recording::read_mcap(path, recover ? recording::ReadMode::recover : recording::ReadMode::strict);
    const recording::ChannelTypes& types = channel_types_.emplace(file);
    std::map<std::uint16_t, Table*> by_id;
    for (const auto& [id, channel] : file.channels) {
      const recording::IdlStruct* type = types.of(id);
      if (!type) continue;
      const std::string name = short_name(channel.topic);
      if (tables_.count(name)) throw recording::DecodeError(path + ": two channels are named '" + name + "'");
      Table& t = tables_[name];
      t.type = type;
      full_names_[name] = channel.topic;
      by_id[id] = &t;
    }
    for (const recording::McapMessage& m : file.messages) {
      const auto it = by_id.find(m.channel_id);
      if (it == by_id.end()) continue;  // not the project's CDR: left out
      Table& t = *it->second;
      t.log_time.push_back(m.log_time);
      t.publish_time.push_back(m.publish_time);
      t.rows.push_back(recording::decode_cdr(*t.type, m.data));
    }
    complete_ = file.complete;
  }

  py::dict topics() const {
    py::dict out;
    for (const auto& [name, t] : tables_) out[py::str(name)] = t.rows.size();
    return out;
  }

  py::dict topic(const std::string& name) {
    const auto it = tables_.find(short_name(name));
    if (it == tables_.end()) {
      std::string known;
      for (const auto& [n, t] : tables_) known += (known.empty() ? "" : ", ") + n;
      throw py::key_error("'" + name + "' is not a topic of " + path_ + " (it has: " + known + ")");
    }
    const auto found = cache_.find(it->first);
    if (found != cache_.end()) return found->second;
    const Table& t = it->second;
    py::dict out;
    out["log_time_ns"] = column(t.log_time);
    out["publish_time_ns"] = column(t.publish_time);
    for (std::size_t f = 0; f < t.type->fields.size(); ++f) out[py::str(t.type->fields[f].name)] = field_column(t, f);
    cache_[it->first] = out;
    return out;
  }

  const std::string& path() const { return path_; }
  bool complete() const { return complete_; }
  std::string topic_name(const std::string& name) const {
    const auto it = full_names_.find(short_name(name));
    return it == full_names_.end() ? "" : it->second;
  }

 private:
  std::string path_;
  std::map<std::string, Table> tables_;          // by topic name without prefix
  std::map<std::string, std::string> full_names_;  // the recorded (DDS) topic names
  std::optional<recording::ChannelTypes> channel_types_;  // owns the IdlStructs tables_ point to
  std::map<std::string, py::dict> cache_;
  bool complete_ = false;
};

}  // namespace

void bind_recording(py::module_& m) {
  py::register_exception<recording::McapError>(m, "RecordingError", PyExc_ValueError);
  py::register_exception<recording::DecodeError>(m, "DecodeError", PyExc_ValueError);
  py::class_<Recording>(m, "Recording", R"(An MCAP recording of the project (`subtask run --out`, `subtask record`).

Recording(path, recover=False)
    Reads the whole file (releasing the GIL). recover=True keeps every intact chunk of a file
    cut short or damaged, as `subtask recover` does; otherwise such a file raises ValueError.

rec.topics: {topic: message count}, topic names without the run's prefix and session.
rec["joint_state"]: a dict with one entry per IDL field of the topic's type, one row per
message in file order, plus log_time_ns and publish_time_ns: integers as int64 (unsigned as
uint64), reals as float64, booleans as bool, sequences of doubles as (rows, longest) float64
arrays (NaN past a shorter row's end), strings as lists. The same values and columns as
`subtask export --csv`. Units are the IDL's: SI, positions in the base frame B.)")
      .def(py::init<const std::string&, bool>(), py::arg("path"), py::arg("recover") = false)
      .def_property_readonly("topics", &Recording::topics, "{topic: message count}")
      .def_property_readonly("path", &Recording::path, "the file read")
      .def_property_readonly("complete", &Recording::complete, "summary and footer present and consistent")
      .def("topic_name", &Recording::topic_name, py::arg("topic"), "the recorded DDS topic name of `topic`")
      .def("__getitem__", &Recording::topic, py::arg("topic"))
      .def("__contains__", [](const Recording& r, const std::string& t) { return !r.topic_name(t).empty(); })
      .def("__repr__", [](const Recording& r) { return "<subtask.Recording '" + r.path() + "'>"; });
}

}  // namespace subtask::python
