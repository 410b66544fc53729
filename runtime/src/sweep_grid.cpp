#include "subtask/runtime/sweep_grid.hpp"

#include <algorithm>
#include <stdexcept>

namespace subtask::runtime {
namespace {

// Splits at the commas outside brackets.
std::vector<std::string> split_values(const std::string& text) {
  std::vector<std::string> out{""};
  int depth = 0;
  for (char c : text) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth == 0) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

SweepGrid make_sweep_grid(const std::vector<std::string>& sets) {
  SweepGrid grid;
  std::vector<std::string> keys;
  for (const std::string& set : sets) {
    const std::size_t eq = set.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set " + set + ": expected KEY=VALUE[,VALUE...]");
    const std::string key = set.substr(0, eq);
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) throw std::invalid_argument("--set " + key + " is given twice");
    keys.push_back(key);
    const std::vector<std::string> values = split_values(set.substr(eq + 1));
    for (const std::string& v : values) {
      if (v.empty()) throw std::invalid_argument("--set " + set + ": an empty value");
    }
    if (values.size() == 1) {
      grid.fixed.push_back(set);
    } else {
      grid.axes.push_back({key, values});
    }
  }
  grid.points.push_back({});
  for (const SweepAxis& axis : grid.axes) {
    std::vector<SweepPoint> next;
    for (const SweepPoint& p : grid.points) {
      for (const std::string& v : axis.values) {
        SweepPoint q = p;
        q.overrides.push_back(axis.key + "=" + v);
        next.push_back(std::move(q));
      }
    }
    grid.points = std::move(next);
  }
  for (SweepPoint& p : grid.points) {
    for (const std::string& o : p.overrides) p.name += (p.name.empty() ? "" : ",") + o;
    if (p.name.empty()) p.name = "run";  // no axis: one point
    std::replace(p.name.begin(), p.name.end(), '/', '_');
  }
  return grid;
}

}  // namespace subtask::runtime
