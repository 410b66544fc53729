#include "subtask/runtime/config_reader.hpp"

#include <cmath>
#include <sstream>

namespace subtask::runtime {
namespace {

std::string describe(const nlohmann::json& value) {
  std::string text = value.dump();
  return text.size() > 40 ? text.substr(0, 37) + "..." : text;
}

std::string range(double lo, double hi) {
  std::ostringstream out;
  out << "[" << lo << ", " << hi << "]";
  return out.str();
}

std::string outside(const std::string& value, double lo, double hi) {
  return value + " is outside the allowed range " + range(lo, hi);
}

}  // namespace

void KeyInfo::check(double value) const {
  if (value >= lo && value <= hi) return;
  std::ostringstream text;
  text << value;
  throw ConfigError(path + ": " + outside(text.str(), lo, hi));
}

ObjectReader::ObjectReader(const nlohmann::json& object, std::string source, std::string path,
                           KeyLog* log)
    : object_(object), source_(std::move(source)), path_(std::move(path)), log_(log) {
  if (!object_.is_object()) {
    throw ConfigError(source_ + ": " + (path_.empty() ? "the config" : path_) +
                      " must be a JSON object, got " + describe(object_));
  }
}

std::string ObjectReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void ObjectReader::fail(const std::string& key, const std::string& problem) const {
  throw ConfigError(source_ + ": " + key_path(key) + ": " + problem);
}

const nlohmann::json* ObjectReader::find(const std::string& key) {
  read_.insert(key);
  const auto it = object_.find(key);
  return it == object_.end() ? nullptr : &*it;
}

double ObjectReader::checked_number(const nlohmann::json& value, const std::string& where,
                                    double lo, double hi) const {
  if (!value.is_number()) fail(where, "must be a number in " + range(lo, hi) + ", got " + describe(value));
  const double v = value.get<double>();
  if (!(v >= lo && v <= hi)) fail(where, outside(describe(value), lo, hi));
  return v;
}

void ObjectReader::note(const std::string& key, const char* kind, double lo, double hi,
                        nlohmann::json fallback, std::vector<std::string> allowed, int size) {
  if (log_) log_->push_back(KeyInfo{key_path(key), kind, lo, hi, std::move(fallback), std::move(allowed), size});
}

double ObjectReader::number(const std::string& key, double fallback, double lo, double hi) {
  note(key, "number", lo, hi, fallback);
  const nlohmann::json* v = find(key);
  return v ? checked_number(*v, key, lo, hi) : fallback;
}

long ObjectReader::integer(const std::string& key, long fallback, long lo, long hi) {
  note(key, "integer", double(lo), double(hi), fallback);
  const nlohmann::json* v = find(key);
  if (!v) return fallback;
  if (!v->is_number_integer()) {
    fail(key, "must be an integer in " + range(double(lo), double(hi)) + ", got " + describe(*v));
  }
  return static_cast<long>(checked_number(*v, key, double(lo), double(hi)));
}

bool ObjectReader::boolean(const std::string& key, bool fallback) {
  note(key, "bool", 0, 0, fallback);
  const nlohmann::json* v = find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "must be true or false, got " + describe(*v));
  return v->get<bool>();
}

std::string ObjectReader::read_string(const std::string& key, const std::string& fallback) {
  const nlohmann::json* v = find(key);
  if (!v) return fallback;
  if (!v->is_string()) fail(key, "must be a string, got " + describe(*v));
  return v->get<std::string>();
}

std::string ObjectReader::string(const std::string& key, const std::string& fallback) {
  note(key, "string", 0, 0, fallback);
  return read_string(key, fallback);
}

std::string ObjectReader::choice(const std::string& key, const std::string& fallback,
                                 const std::vector<std::string>& allowed) {
  note(key, "choice", 0, 0, fallback, allowed);
  const std::string value = read_string(key, fallback);
  std::string names;
  for (const std::string& a : allowed) {
    if (value == a) return value;
    names += (names.empty() ? "" : ", ") + a;
  }
  fail(key, "'" + value + "' is not one of " + names);
}

VectorN ObjectReader::per_joint(const std::string& key, int n, double fallback, double lo,
                                double hi) {
  note(key, "per_joint", lo, hi, std::isnan(fallback) ? nlohmann::json() : nlohmann::json(fallback), {}, n);
  const nlohmann::json* v = find(key);
  if (!v) return std::isnan(fallback) ? VectorN() : VectorN::Constant(n, fallback);
  if (v->is_number()) return VectorN::Constant(n, checked_number(*v, key, lo, hi));
  return array(*v, key, n, lo, hi);
}

VectorN ObjectReader::numbers(const std::string& key, int n, const VectorN& fallback, double lo,
                              double hi) {
  note(key, "numbers", lo, hi, std::vector<double>(fallback.data(), fallback.data() + fallback.size()), {}, n);
  const nlohmann::json* v = find(key);
  return v ? array(*v, key, n, lo, hi) : fallback;
}

VectorN ObjectReader::array(const nlohmann::json& v, const std::string& key, int n, double lo,
                            double hi) const {
  if (!v.is_array() || static_cast<int>(v.size()) != n) {
    fail(key, "must be an array of " + std::to_string(n) + " numbers in " + range(lo, hi) +
                  ", got " + describe(v));
  }
  VectorN out(n);
  for (int i = 0; i < n; ++i) {
    out[i] = checked_number(v[static_cast<std::size_t>(i)], key + "[" + std::to_string(i) + "]", lo, hi);
  }
  return out;
}

ObjectReader ObjectReader::object(const std::string& key) {
  static const nlohmann::json empty = nlohmann::json::object();
  note(key, "object", 0, 0, nlohmann::json::object());
  const nlohmann::json* v = find(key);
  return ObjectReader(v ? *v : empty, source_, key_path(key), log_);
}

void ObjectReader::finish() const {
  for (const auto& [key, value] : object_.items()) {
    if (!read_.count(key)) {
      std::string known;
      for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
      fail(key, "unknown key (known here: " + known + ")");
    }
  }
}

namespace {

// Throws nlohmann's exception for text that is not JSON (parse_error, or out_of_range for a number
// past a double's range), ConfigError for nesting deeper than
// `max_depth`: refused while parsing (which is iterative), before anything recursive (the
// serializer, the readers) walks the tree.
nlohmann::json parse_nested_at_most(const std::string& text, int max_depth, const std::string& source) {
  using Event = nlohmann::json::parse_event_t;
  return nlohmann::json::parse(text, [&](int depth, Event event, nlohmann::json&) {
    if ((event == Event::object_start || event == Event::array_start) && depth >= max_depth) {
      throw ConfigError(source + ": nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }
    return true;
  });
}

}  // namespace

nlohmann::json parse_json(const std::string& text, const std::string& source) {
  try {
    return parse_nested_at_most(text, kMaxJsonDepth, source);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(source + ": not valid JSON (" + e.what() + ")");
  }
}

void apply_override(nlohmann::json& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set '" + assignment + "': expected key.path=value");
  }
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  std::vector<std::string> keys;
  std::stringstream key_path(path);
  for (std::string key; std::getline(key_path, key, '.');) keys.push_back(key);
  if (keys.size() >= static_cast<std::size_t>(kMaxJsonDepth)) {
    throw ConfigError("--set " + path.substr(0, 40) + "...: the key is nested deeper than " +
                      std::to_string(kMaxJsonDepth) + " levels");
  }
  nlohmann::json value;
  try {  // the key path's objects and the value together stay within the limit
    value = parse_nested_at_most(text, kMaxJsonDepth - static_cast<int>(keys.size()), "--set " + path);
  } catch (const nlohmann::json::exception&) {
    value = text;
  }
  if (!root.is_object()) {
    throw ConfigError("--set " + path + ": the config is " + describe(root) + ", not a JSON object");
  }
  nlohmann::json* node = &root;
  for (const std::string& key : keys) {
    if (node->is_null()) *node = nlohmann::json::object();  // a section the file leaves out
    if (!node->is_object()) throw ConfigError("--set " + path + ": '" + key + "' is inside a non-object");
    node = &(*node)[key];
  }
  *node = std::move(value);
}

}  // namespace subtask::runtime
