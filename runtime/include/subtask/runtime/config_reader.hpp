// Strict reading of one JSON object of a config: every field is read with its default and
// allowed range, and any key left unread is refused. Errors name the file, the key's path and
// what is allowed.
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "subtask/types.hpp"

namespace subtask::runtime {

// Bad user input in a config; the CLI exits with code 2.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One key a reader accepts, as it was read: its full path, kind ("number", "integer", "bool",
// "string", "choice", "per_joint", "numbers", "object"), range and default. Collected when a
// reader is given a log, so that the accepted keys can be listed and checked without a copy.
struct KeyInfo {
  std::string path;
  std::string kind;
  double lo = 0.0, hi = 0.0;  // for numeric kinds
  nlohmann::json fallback;     // the default
  std::vector<std::string> allowed;  // for "choice"
  int size = 0;                // for "per_joint" and "numbers": the array's length

  // Throws ConfigError naming the key and its range unless `value` is inside it (run-time
  // changes, such as gains sent to a running controller, obey the config's limits).
  void check(double value) const;
};
using KeyLog = std::vector<KeyInfo>;

class ObjectReader {
 public:
  // `path` is the object's key path ("" for the root); `source` names the file. Every key read
  // is appended to `log` if one is given (nested readers share it).
  ObjectReader(const nlohmann::json& object, std::string source, std::string path,
               KeyLog* log = nullptr);

  double number(const std::string& key, double fallback, double lo, double hi);
  long integer(const std::string& key, long fallback, long lo, long hi);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  // A number (the same for every joint) or an array of exactly `n` numbers in [lo, hi];
  // absent: `fallback` for every joint, or an empty vector if `fallback` is NaN.
  VectorN per_joint(const std::string& key, int n, double fallback, double lo, double hi);
  // An array of exactly `n` numbers in [lo, hi]; absent: `fallback`.
  VectorN numbers(const std::string& key, int n, const VectorN& fallback, double lo, double hi);
  // A nested object (absent: empty).
  ObjectReader object(const std::string& key);

  // Refuses the keys that nothing read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  std::string key_path(const std::string& key) const;
  const nlohmann::json* find(const std::string& key);
  double checked_number(const nlohmann::json& value, const std::string& where, double lo,
                        double hi) const;
  std::string read_string(const std::string& key, const std::string& fallback);
  VectorN array(const nlohmann::json& value, const std::string& key, int n, double lo, double hi) const;
  void note(const std::string& key, const char* kind, double lo, double hi, nlohmann::json fallback,
            std::vector<std::string> allowed = {}, int size = 0);

  const nlohmann::json& object_;
  std::string source_;
  std::string path_;
  std::set<std::string> read_;
  KeyLog* log_;
};

// How deep a config's objects and arrays may nest (a config needs 3): deeper text is refused.
constexpr int kMaxJsonDepth = 32;

// Parses `text` (JSON, nested at most kMaxJsonDepth) or throws ConfigError naming `source`.
nlohmann::json parse_json(const std::string& text, const std::string& source);

// Applies one "a.b.c=value" override (value as JSON, or as a string if it is not JSON); the key
// path and the value together nest at most kMaxJsonDepth.
void apply_override(nlohmann::json& root, const std::string& assignment);

}  // namespace subtask::runtime
