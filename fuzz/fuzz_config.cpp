// libFuzzer: any bytes as a run config (relative paths resolve in the project's configs/).
// ConfigError is the only way out: the reader wraps the URDF's ModelError in it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "subtask/runtime/run_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const nlohmann::json root =
        subtask::runtime::parse_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    subtask::runtime::parse_run_config(root, "fuzz.json", SUBTASK_SOURCE_DIR "/configs");
  } catch (const subtask::runtime::ConfigError&) {
  }
  return 0;
}
