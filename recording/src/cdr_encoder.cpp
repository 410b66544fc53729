#include "subtask/recording/cdr_encoder.hpp"

#include <limits>

#include "cdr_stream.hpp"

namespace subtask::recording {
namespace {

using Kind = IdlField::Kind;


template <typename T>
const T& as(const IdlField& f, const IdlValue& v, const char* expected) {
  const T* p = std::get_if<T>(&v);
  if (!p) throw EncodeError("field '" + f.name + "' takes " + expected);
  return *p;
}

void check_length(const IdlField& f, std::size_t size, std::uint32_t bound, const char* what) {
  if (bound != 0 && size > bound) {
    throw EncodeError("field '" + f.name + "': " + what + " of " + std::to_string(size) + " exceeds its bound " +
                      std::to_string(bound));
  }
}

template <typename Narrow, typename Wide>
Narrow narrow(const IdlField& f, Wide v) {
  if (v < static_cast<Wide>(std::numeric_limits<Narrow>::min()) || v > static_cast<Wide>(std::numeric_limits<Narrow>::max())) {
    throw EncodeError("field '" + f.name + "': " + std::to_string(v) + " is out of range");
  }
  return static_cast<Narrow>(v);
}

}  // namespace

std::vector<std::uint8_t> encode_cdr(const IdlStruct& type, const std::vector<IdlValue>& values) {
  if (values.size() != type.fields.size()) {
    throw EncodeError(type.name + " has " + std::to_string(type.fields.size()) + " fields, got " +
                      std::to_string(values.size()) + " values");
  }
  cdr::Writer out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const IdlField& f = type.fields[i];
    const IdlValue& v = values[i];
    switch (f.kind) {
      case Kind::int32: out.put(narrow<std::int32_t>(f, as<std::int64_t>(f, v, "an integer"))); break;
      case Kind::uint32: out.put(narrow<std::uint32_t>(f, as<std::uint64_t>(f, v, "an unsigned integer"))); break;
      case Kind::int64: out.put(as<std::int64_t>(f, v, "an integer")); break;
      case Kind::uint64: out.put(as<std::uint64_t>(f, v, "an unsigned integer")); break;
      case Kind::float32: out.put(static_cast<float>(as<double>(f, v, "a real number"))); break;
      case Kind::float64: out.put(as<double>(f, v, "a real number")); break;
      case Kind::boolean: out.put(static_cast<std::uint8_t>(as<bool>(f, v, "a boolean") ? 1 : 0)); break;
      case Kind::string: {
        const auto& s = as<std::string>(f, v, "a string");
        check_length(f, s.size(), f.bound, "a string");
        out.string(s);
        break;
      }
      case Kind::double_sequence: {
        const auto& seq = as<std::vector<double>>(f, v, "a sequence of real numbers");
        check_length(f, seq.size(), f.bound, "a sequence");
        out.put(static_cast<std::uint32_t>(seq.size()));
        for (double d : seq) out.put(d);
        break;
      }
      case Kind::string_sequence: {
        const auto& seq = as<std::vector<std::string>>(f, v, "a sequence of strings");
        check_length(f, seq.size(), f.bound, "a sequence");
        out.put(static_cast<std::uint32_t>(seq.size()));
        for (const std::string& s : seq) {
          check_length(f, s.size(), f.element_bound, "a string");
          out.string(s);
        }
        break;
      }
    }
  }
  return out.take();
}

}  // namespace subtask::recording
