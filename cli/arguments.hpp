// A subcommand's arguments, read in one pass: flags, options with a value, positionals.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "subtask/runtime/run_config.hpp"

namespace subtask::cli {

// An argument the command does not take, or one missing its value; the command exits with 2.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class Arguments {
 public:
  explicit Arguments(const Args& args) : args_(args) {}

  // Steps to the next argument; false at the end.
  bool next() { return ++i_ < args_.size(); }
  const std::string& current() const { return args_[i_]; }

  bool flag(const char* name) const { return current() == name; }
  // `name VALUE`: stores VALUE and consumes it.
  bool option(const char* name, std::string& value) {
    if (current() != name) return false;
    if (i_ + 1 >= args_.size()) throw UsageError(std::string(name) + " needs a value");
    value = args_[++i_];
    return true;
  }
  bool option(const char* name, std::vector<std::string>& values) {
    std::string v;
    if (!option(name, v)) return false;
    values.push_back(v);
    return true;
  }
  // `--session NAME`: joins that DDS session, as the override dds.session=NAME.
  bool session(std::vector<std::string>& overrides) {
    std::string name;
    if (!option("--session", name)) return false;
    overrides.push_back("dds.session=" + name);
    return true;
  }
  // A positional argument (not starting with --) into `value`, if it is still empty.
  bool positional(std::string& value) {
    if (!value.empty() || current().rfind("--", 0) == 0) return false;
    value = current();
    return true;
  }
  [[noreturn]] void unexpected() const { throw UsageError("unexpected argument '" + current() + "'"); }

 private:
  const Args& args_;
  std::size_t i_ = static_cast<std::size_t>(-1);
};

// `a,b,c` as {a, b, c}.
inline std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  return items;
}

// The run config of `path` with `overrides`, or the defaults (for the DDS settings) without one.
inline runtime::RunConfig load_config_or_defaults(const std::string& path, const std::vector<std::string>& overrides) {
  if (!path.empty()) return runtime::load_run_config(path, overrides);
  nlohmann::json root = nlohmann::json::object();
  for (const std::string& o : overrides) runtime::apply_override(root, o);
  return runtime::parse_run_config(root, "(defaults)", ".");
}

}  // namespace subtask::cli
