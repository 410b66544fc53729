#include "subtask/runtime/data_files.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <vector>

namespace subtask::runtime {
namespace {

namespace fs = std::filesystem;

constexpr int kLevelsUp = 4;

// The objects to search from: the one holding this code (a shared library, the Python module or
// the executable itself), then the running executable.
std::vector<fs::path> origins() {
  std::vector<fs::path> out;
  std::error_code ec;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&data_file), &info) != 0 && info.dli_fname && *info.dli_fname) {
    const fs::path object = fs::weakly_canonical(info.dli_fname, ec);
    if (!ec) out.push_back(object);
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe);
  return out;
}

}  // namespace

std::string data_file(const std::string& relative) {
  const std::vector<fs::path> from = origins();
  for (const fs::path& object : from) {
    fs::path dir = object.parent_path();
    for (int level = 0; level < kLevelsUp && !dir.empty(); ++level, dir = dir.parent_path()) {
      const fs::path candidate = dir / "share" / "subtask" / relative;
      std::error_code ec;
      if (fs::exists(candidate, ec)) return candidate.lexically_normal().string();
    }
  }
  const fs::path beside = from.empty() ? fs::path("share") : from.back().parent_path().parent_path() / "share";
  return (beside / "subtask" / relative).lexically_normal().string();
}

}  // namespace subtask::runtime
