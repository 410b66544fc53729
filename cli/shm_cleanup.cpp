#include "shm_cleanup.hpp"

#include "commands.hpp"
#include "subtask/runtime/exit_codes.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <set>
#include <string>

namespace subtask::cli {
namespace {

namespace fs = std::filesystem;

// Every /dev/shm file some process maps (/proc/PID/maps) or holds open.
std::set<std::string> files_in_use() {
  std::set<std::string> used;
  for (const auto& proc : fs::directory_iterator("/proc")) {
    const std::string pid = proc.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream maps(proc.path() / "maps");
    for (std::string line; std::getline(maps, line);) {
      const auto at = line.find("/dev/shm/");
      if (at != std::string::npos) used.insert(line.substr(at + 9, line.find(' ', at) - at - 9));
    }
    std::error_code ec;
    for (const auto& fd : fs::directory_iterator(proc.path() / "fd", ec)) {
      const fs::path target = fs::read_symlink(fd.path(), ec);
      if (!ec && target.parent_path() == "/dev/shm") used.insert(target.filename().string());
    }
  }
  return used;
}

}  // namespace

int clean_shared_memory(int domain) {
  if (std::system("fastdds shm clean >/dev/null 2>&1") != 0) {
    std::fprintf(stderr, "subtask run: 'fastdds shm clean' failed\n");
  }
  // RTPS port numbers of a domain: 7400 + 250 domain + offset, offset < 250.
  const int first = 7400 + 250 * domain;
  const std::regex port_file(R"((sem\.)?fastrtps_port(\d+)(_mutex|_el)?)");
  const std::set<std::string> used = files_in_use();
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/dev/shm", ec)) {
    const std::string name = entry.path().filename().string();
    std::smatch m;
    if (!std::regex_match(name, m, port_file) || used.count(name)) continue;
    const int port = std::stoi(m[2]);
    if (port < first || port >= first + 250) continue;
    removed += fs::remove(entry.path(), ec) ? 1 : 0;
  }
  return removed;
}

Run clean_shm_command(CLI::App& app) {
  auto domain = std::make_shared<int>(0);
  app.footer("Removes the /dev/shm files Fast DDS participants killed with SIGKILL left behind (for\n"
                  "domain N, default 0); files still in use are kept.");
  app.add_option("--domain", *domain, "the DDS domain")->type_name("N")->check(CLI::Range(0, 232));
  return [domain] {
    std::printf("removed %d files\n", clean_shared_memory(*domain));
    return runtime::kExitOk;
  };
}

}  // namespace subtask::cli
