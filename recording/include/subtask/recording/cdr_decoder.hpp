// Decodes CDR payloads with the OMG IDL schema embedded in a recording, for the IDL the project
// uses: structs in modules, of (unsigned) long, long long, float, double, boolean, (bounded)
// strings and (bounded) sequences of double or string. Little-endian plain CDR (XCDR1), as Fast DDS
// writes it.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace subtask::recording {

class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IdlField {
  enum class Kind { int32, uint32, int64, uint64, float32, float64, boolean, string, double_sequence, string_sequence };
  bool is_sequence() const { return kind == Kind::double_sequence || kind == Kind::string_sequence; }
  std::string name;
  Kind kind;
  std::uint32_t bound = 0;          // max length of a bounded string or sequence; 0: unbounded
  std::uint32_t element_bound = 0;  // max length of each string of a string sequence; 0: unbounded
};

struct IdlStruct {
  std::string name;  // fully qualified, "subtask::msg::JointState"
  std::vector<IdlField> fields;
};

using IdlValue =
    std::variant<std::int64_t, std::uint64_t, double, bool, std::string, std::vector<double>, std::vector<std::string>>;

// Every struct of the IDL text, by fully qualified name; throws DecodeError on what it cannot
// read.
std::map<std::string, IdlStruct> parse_idl(const std::string& text);

// One value per field of `type`.
std::vector<IdlValue> decode_cdr(const IdlStruct& type, const std::vector<std::uint8_t>& payload);

}  // namespace subtask::recording
