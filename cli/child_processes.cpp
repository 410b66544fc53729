#include "child_processes.hpp"

#include <algorithm>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>
#include <thread>

extern char** environ;

namespace subtask::cli {

std::string ChildProcesses::Child::describe() const {
  if (signal != 0) return name + " was killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return name + " exited with code " + std::to_string(code);
}

ChildProcesses::~ChildProcesses() { stop_all(2.0); }

void ChildProcesses::start(const std::string& name, const std::string& program,
                           const std::vector<std::string>& args) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int err = posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ);
  if (err != 0) throw std::runtime_error("could not start " + program + ": " + std::strerror(err));
  children_.push_back(Child{name, pid});
}

std::optional<ChildProcesses::Child> ChildProcesses::reap() {
  std::optional<Child> failure;
  for (Child& c : children_) {
    if (c.exited) continue;
    int status = 0;
    if (waitpid(c.pid, &status, WNOHANG) != c.pid) continue;
    c.exited = true;
    if (WIFEXITED(status)) c.code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) c.signal = WTERMSIG(status);
    if (c.failed() && !failure) failure = c;
  }
  return failure;
}

bool ChildProcesses::all_exited() const {
  for (const Child& c : children_) {
    if (!c.exited) return false;
  }
  return true;
}

std::string ChildProcesses::running() const {
  std::vector<std::string> names;
  for (const Child& c : children_) {
    if (!c.exited) names.push_back(c.name);
  }
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  }
  return text;
}

bool ChildProcesses::wait_all(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    reap();
    if (all_exited()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool ChildProcesses::stop_all(double grace_s, const std::string& last, double last_grace_s) {
  bool killed = false;
  for (const bool stopping_last : {false, true}) {
    const auto chosen = [&](const Child& c) { return !c.exited && (c.name == last) == stopping_last; };
    const double grace = stopping_last ? last_grace_s : grace_s;
    reap();
    for (Child& c : children_) {
      if (!chosen(c)) continue;
      kill(c.pid, SIGTERM);
      c.stopped = true;
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace);
    while (std::any_of(children_.begin(), children_.end(), chosen) && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      reap();
    }
    for (const Child& c : children_) {
      if (chosen(c)) {
        kill(c.pid, SIGKILL);
        killed = true;
      }
    }
  }
  wait_all(5.0);
  return killed;
}

std::string executable_dir() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
}

}  // namespace subtask::cli
