// IDL samples as Python dicts, through the IDL text (no generated code): what a Participant's
// readers return and its writers take.
#include "samples.hpp"

#include <algorithm>
#include <map>

#include "subtask_idl_text.hpp"

namespace subtask::python {
namespace {

using recording::IdlField;
using recording::IdlValue;

// The value of `field` from Python (from_kwargs() says what fits).
IdlValue from_python(const IdlField& f, const py::handle& v, const std::string& topic) {
  const auto wrong = [&](const char* expected) {
    return py::value_error(topic + "." + f.name + " takes " + expected + ", got " +
                           py::str(py::type::of(v).attr("__name__")).cast<std::string>());
  };
  switch (f.kind) {
    case IdlField::Kind::int32:
    case IdlField::Kind::int64:
      if (!py::isinstance<py::int_>(v) || py::isinstance<py::bool_>(v)) throw wrong("an int");
      return v.cast<std::int64_t>();
    case IdlField::Kind::uint32:
    case IdlField::Kind::uint64:
      if (!py::isinstance<py::int_>(v) || py::isinstance<py::bool_>(v) || v.cast<py::int_>() < py::int_(0)) {
        throw wrong("an int >= 0");
      }
      return v.cast<std::uint64_t>();
    case IdlField::Kind::float32:
    case IdlField::Kind::float64:
      if (py::isinstance<py::str>(v)) throw wrong("a real number");
      try {
        return v.cast<double>();  // float, int or a numpy scalar
      } catch (const py::cast_error&) {
        throw wrong("a real number");
      }
    case IdlField::Kind::boolean:
      if (!py::isinstance<py::bool_>(v) && !py::isinstance(v, py::module_::import("numpy").attr("bool_"))) {
        throw wrong("a bool");
      }
      return v.cast<bool>();
    case IdlField::Kind::string:
      if (!py::isinstance<py::str>(v)) throw wrong("a str");
      return v.cast<std::string>();
    case IdlField::Kind::double_sequence: {
      const Array a = Array::ensure(v);
      if (!a || a.ndim() != 1) throw wrong("a 1-D sequence of reals");
      return std::vector<double>(a.data(), a.data() + a.size());
    }
    case IdlField::Kind::string_sequence:
      if (py::isinstance<py::str>(v)) throw wrong("a list of str");
      return v.cast<std::vector<std::string>>();
  }
  return {};
}

IdlValue empty_value(const IdlField& f) {
  switch (f.kind) {
    case IdlField::Kind::int32:
    case IdlField::Kind::int64: return std::int64_t{0};
    case IdlField::Kind::uint32:
    case IdlField::Kind::uint64: return std::uint64_t{0};
    case IdlField::Kind::float32:
    case IdlField::Kind::float64: return 0.0;
    case IdlField::Kind::boolean: return false;
    case IdlField::Kind::string: return std::string();
    case IdlField::Kind::double_sequence: return std::vector<double>();
    case IdlField::Kind::string_sequence: return std::vector<std::string>();
  }
  return {};
}

}  // namespace

const recording::IdlStruct& idl_type(const std::string& name) {
  static const std::map<std::string, recording::IdlStruct> types = recording::parse_idl(msg::kIdlText);
  return types.at(name);
}

py::dict to_dict(const recording::IdlStruct& type, const std::vector<IdlValue>& values) {
  py::dict out;
  for (std::size_t f = 0; f < values.size(); ++f) {
    const py::str key(type.fields[f].name);
    std::visit([&](const auto& v) {
      using T = std::decay_t<decltype(v)>;
      if constexpr (std::is_same_v<T, std::vector<double>>) {
        py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
        std::copy(v.begin(), v.end(), a.mutable_data());
        out[key] = std::move(a);
      } else {
        out[key] = v;
      }
    }, values[f]);
  }
  return out;
}


std::vector<IdlValue> from_kwargs(const recording::IdlStruct& type, const py::kwargs& fields,
                                  const std::string& topic) {
  std::vector<IdlValue> values;
  std::size_t used = 0;
  for (const IdlField& f : type.fields) {
    const py::str key(f.name);
    if (fields.contains(key)) {
      values.push_back(from_python(f, fields[key], topic));
      ++used;
    } else {
      values.push_back(empty_value(f));
    }
  }
  if (used != fields.size()) {  // some keyword names no field
    std::string known;
    for (const IdlField& f : type.fields) known += (known.empty() ? "" : ", ") + f.name;
    for (const auto& [key, value] : fields) {
      const std::string name = py::str(key);
      if (std::none_of(type.fields.begin(), type.fields.end(), [&](const IdlField& f) { return f.name == name; })) {
        throw py::value_error(topic + " has no field '" + name + "' (fields: " + known + ")");
      }
    }
  }
  return values;
}

}  // namespace subtask::python
