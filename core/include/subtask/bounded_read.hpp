// Reading a whole input file with a size cap: a path to /dev/zero or a huge file is refused by
// name instead of growing without bound.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace subtask {

// The file's bytes; std::runtime_error naming `path` and `what` ("URDF", "config") if it
// cannot be opened or holds more than max_bytes.
std::string read_bounded_file(const std::string& path, std::size_t max_bytes, const std::string& what);

}  // namespace subtask
