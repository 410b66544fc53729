#include "subtask/bounded_read.hpp"

#include <fstream>

namespace subtask {

std::string read_bounded_file(const std::string& path, std::size_t max_bytes, const std::string& what) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot open the " + what + " file");
  std::string text(max_bytes + 1, '\0');  // one byte more tells a file that is too long
  file.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (file.bad()) throw std::runtime_error(path + ": cannot read the " + what + " file");
  if (static_cast<std::size_t>(file.gcount()) > max_bytes) {
    throw std::runtime_error(path + ": more than " + std::to_string(max_bytes >> 20) + " MiB: not a " + what +
                             " file");
  }
  text.resize(static_cast<std::size_t>(file.gcount()));
  return text;
}

}  // namespace subtask
