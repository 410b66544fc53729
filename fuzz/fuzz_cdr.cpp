// libFuzzer: any bytes as a CDR sample of one of the project's IDL types (the first byte picks
// it). DecodeError is the only way out.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "subtask/recording/cdr_decoder.hpp"
#include "subtask_idl_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto types = subtask::recording::parse_idl(subtask::msg::kIdlText);
  if (size == 0) return 0;
  auto type = types.begin();
  std::advance(type, data[0] % types.size());
  try {
    subtask::recording::decode_cdr(type->second, std::vector<std::uint8_t>(data + 1, data + size));
  } catch (const subtask::recording::DecodeError&) {
  }
  return 0;
}
