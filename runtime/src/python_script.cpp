#include "subtask/runtime/python_script.hpp"

#include <cstdio>
#include <spawn.h>
#include <sys/wait.h>

#include "subtask/runtime/data_files.hpp"

extern char** environ;

namespace subtask::runtime {

bool run_python_script(const std::string& command, const std::string& script, const std::vector<std::string>& args) {
  const std::string path = data_file("python/" + script);
  std::vector<std::string> argv_s{kPython, path};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, kPython, nullptr, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr, "%s: cannot run %s\n", command.c_str(), kPython);
    return false;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "%s: %s failed\n", command.c_str(), path.c_str());
    return false;
  }
  return true;
}

}  // namespace subtask::runtime
