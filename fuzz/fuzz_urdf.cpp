// libFuzzer: any bytes as URDF text. ModelError is the only way out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "subtask/urdf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    subtask::parse_urdf(std::string(reinterpret_cast<const char*>(data), size), "fuzz.urdf");
  } catch (const subtask::ModelError&) {
  }
  return 0;
}
