// Strict reading of one JSON object of a config: every field is read with its default and
// allowed range, and any key left unread is refused. Errors name the file, the key's path and
// what is allowed.
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>

#include "subtask/types.hpp"

namespace subtask::runtime {

// Bad user input in a config; the CLI exits with code 2.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ObjectReader {
 public:
  // `path` is the object's key path ("" for the root); `source` names the file.
  ObjectReader(const nlohmann::json& object, std::string source, std::string path);

  double number(const std::string& key, double fallback, double lo, double hi);
  long integer(const std::string& key, long fallback, long lo, long hi);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::string& fallback,
                     std::initializer_list<const char*> allowed);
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

  const nlohmann::json& object_;
  std::string source_;
  std::string path_;
  std::set<std::string> read_;
};

// Parses `text` (JSON) or throws ConfigError naming `source`.
nlohmann::json parse_json(const std::string& text, const std::string& source);

// Applies one "a.b.c=value" override (value as JSON, or as a string if it is not JSON).
void apply_override(nlohmann::json& root, const std::string& assignment);

}  // namespace subtask::runtime
