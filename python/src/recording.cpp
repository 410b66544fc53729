// subtask.Recording: an MCAP recording of the project, one dict of numpy arrays per topic (the
// columns of `subtask export --csv`).
#include <algorithm>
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

// One field of every message of a channel, decoded as the messages are read (no rows kept).
class FieldColumn {
 public:
  explicit FieldColumn(const IdlField& field) : kind_(field.kind) {}

  void add(IdlValue&& v) {
    std::visit([&](auto&& x) {
      using T = std::decay_t<decltype(x)>;
      if constexpr (std::is_same_v<T, std::int64_t>) ints_.push_back(x);
      if constexpr (std::is_same_v<T, std::uint64_t>) uints_.push_back(x);
      if constexpr (std::is_same_v<T, double>) reals_.push_back(x);
      if constexpr (std::is_same_v<T, bool>) bools_.push_back(x);
      if constexpr (std::is_same_v<T, std::string>) strings_.push_back(std::move(x));
      if constexpr (std::is_same_v<T, std::vector<double>>) {
        lengths_.push_back(x.size());
        reals_.insert(reals_.end(), x.begin(), x.end());
      }
      if constexpr (std::is_same_v<T, std::vector<std::string>>) string_lists_.push_back(std::move(x));
    }, std::move(v));
  }

  // int64, uint64, float64 or bool arrays; a sequence of doubles as (rows, longest) with NaN
  // past a shorter row's end; strings as lists.
  py::object to_python() const {
    switch (kind_) {
      case IdlField::Kind::int32:
      case IdlField::Kind::int64: return array(ints_);
      case IdlField::Kind::uint32:
      case IdlField::Kind::uint64: return array(uints_);
      case IdlField::Kind::float32:
      case IdlField::Kind::float64: return array(reals_);
      case IdlField::Kind::boolean: {
        py::array_t<bool> out(static_cast<py::ssize_t>(bools_.size()));
        std::copy(bools_.begin(), bools_.end(), out.mutable_data());
        return std::move(out);
      }
      case IdlField::Kind::double_sequence: {
        const std::size_t width = lengths_.empty() ? 0 : *std::max_element(lengths_.begin(), lengths_.end());
        py::array_t<double> out({static_cast<py::ssize_t>(lengths_.size()), static_cast<py::ssize_t>(width)});
        double* data = out.mutable_data();
        const double* from = reals_.data();
        for (const std::size_t n : lengths_) {
          data = std::copy(from, from + n, data);
          data = std::fill_n(data, width - n, std::nan(""));
          from += n;
        }
        return std::move(out);
      }
      case IdlField::Kind::string: return py::cast(strings_);
      case IdlField::Kind::string_sequence: return py::cast(string_lists_);
    }
    return py::none();
  }

 private:
  template <typename T>
  static py::object array(const std::vector<T>& v) {
    py::array_t<T> out(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), out.mutable_data());
    return std::move(out);
  }

  IdlField::Kind kind_;
  std::vector<std::int64_t> ints_;
  std::vector<std::uint64_t> uints_;
  std::vector<double> reals_;  // a sequence field's values, row after row
  std::vector<std::uint8_t> bools_;
  std::vector<std::size_t> lengths_;  // a sequence field's length per row
  std::vector<std::string> strings_;
  std::vector<std::vector<std::string>> string_lists_;
};

// The messages of one channel.
struct Table {
  const recording::IdlStruct* type = nullptr;
  std::vector<std::uint64_t> log_time, publish_time;
  std::vector<FieldColumn> fields;
  std::size_t rows() const { return log_time.size(); }
};

template <typename T>
py::array_t<T> column(const std::vector<T>& v) {
  py::array_t<T> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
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
      for (const IdlField& f : type->fields) t.fields.emplace_back(f);
      full_names_[name] = channel.topic;
      by_id[id] = &t;
    }
    for (const recording::McapMessage& m : file.messages) {
      const auto it = by_id.find(m.channel_id);
      if (it == by_id.end()) continue;  // not the project's CDR: left out
      Table& t = *it->second;
      t.log_time.push_back(m.log_time);
      t.publish_time.push_back(m.publish_time);
      std::vector<IdlValue> values = recording::decode_cdr(*t.type, m.data);
      for (std::size_t f = 0; f < values.size(); ++f) t.fields[f].add(std::move(values[f]));
    }
    complete_ = file.complete;
  }

  py::dict topics() const {
    py::dict out;
    for (const auto& [name, t] : tables_) out[py::str(name)] = t.rows();
    return out;
  }

  py::dict topic(const std::string& name) {
    const auto it = tables_.find(short_name(name));
    if (it == tables_.end()) {
      std::string known;
      for (const auto& [n, t] : tables_) known += (known.empty() ? "" : ", ") + n;
      raise_unknown_topic("'" + name + "' is not a topic of " + path_ + " (it has: " + known + ")");
    }
    const auto found = cache_.find(it->first);
    if (found != cache_.end()) return found->second;
    const Table& t = it->second;
    py::dict out;
    out["log_time_ns"] = column(t.log_time);
    out["publish_time_ns"] = column(t.publish_time);
    for (std::size_t f = 0; f < t.fields.size(); ++f) out[py::str(t.type->fields[f].name)] = t.fields[f].to_python();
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
