// Encodes samples of the IDL structs cdr_decoder.hpp reads, exactly as Fast DDS serializes them:
// little-endian plain CDR (XCDR1) after the 4-byte encapsulation header, each primitive aligned
// to its size relative to the body. encode_cdr(t, decode_cdr(t, bytes)) == bytes.
#pragma once

#include <stdexcept>

#include "subtask/recording/cdr_decoder.hpp"

namespace subtask::recording {

// A value that does not fit its field (wrong kind, out of range, longer than the field's bound);
// the message names the field.
class EncodeError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// One value per field of `type`, in order; int32/uint32 fields take int64/uint64 values in range,
// float32 fields take doubles.
std::vector<std::uint8_t> encode_cdr(const IdlStruct& type, const std::vector<IdlValue>& values);

}  // namespace subtask::recording
