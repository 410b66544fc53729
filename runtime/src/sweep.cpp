#include "subtask/runtime/sweep.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "subtask/runtime/in_process_run.hpp"
#include "subtask/runtime/python_script.hpp"

namespace subtask::runtime {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The columns taken from each point's summary.json (docs/recording.md lists its fields):
// a number, or the largest element of an array (max_abs_error_mm: x, y, z).
struct Metric {
  const char* column;
  const char* field;
  double of(const json& summary) const {
    const json& v = summary.at(field);
    if (!v.is_array()) return v.get<double>();
    double largest = v.at(0).get<double>();
    for (const json& e : v) largest = std::max(largest, e.get<double>());
    return largest;
  }
};
const std::vector<Metric> kMetrics{
    {"max_error_mm", "max_abs_error_mm"}, {"rms_error_mm", "rms_error_mm"},
    {"mean_qd_norm", "mean_qd_norm"},     {"max_joint_speed_ratio", "max_joint_speed_ratio"},
    {"mean_manipulability", "mean_manipulability"}, {"min_manipulability", "min_manipulability"},
    {"max_eN_norm", "max_eN_norm"},       {"final_eN_norm", "final_eN_norm"},
};

// A point's summary if its run finished (the summary is written last) and it holds every field
// the tables take; else nothing, and the point runs (again).
std::optional<json> finished_summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return std::nullopt;
  json s = json::parse(in, nullptr, false);
  try {
    for (const Metric& m : kMetrics) m.of(s);
    s.at("safety").at("ok").get<bool>();
    s.at("state_sha256").get<std::string>();
  } catch (const json::exception&) {  // discarded (not JSON), cut short, or not a summary
    return std::nullopt;
  }
  return s;
}

std::string number(double v, const char* format) {
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace

Sweep::Sweep(std::string config_path, std::vector<std::string> sets, std::string out_dir)
    : config_path_(std::move(config_path)), out_dir_(std::move(out_dir)), sets_(std::move(sets)),
      grid_(make_sweep_grid(sets_)) {
  if (grid_.axes.empty()) throw std::invalid_argument("nothing to sweep: give a --set KEY=V1,V2,...");
  for (std::size_t i = 0; i < size(); ++i) {
    try {
      configs_.push_back(load_run_config(config_path_, overrides(i)));
    } catch (const std::exception& e) {
      throw std::invalid_argument("point " + grid_.points[i].name + ": " + e.what());
    }
  }
}

std::vector<std::string> Sweep::overrides(std::size_t i) const {
  std::vector<std::string> all = grid_.fixed;
  const std::vector<std::string>& own = grid_.points.at(i).overrides;
  all.insert(all.end(), own.begin(), own.end());
  return all;
}

std::string Sweep::folder(std::size_t i) const { return (fs::path(out_dir_) / grid_.points.at(i).name).string(); }

void Sweep::claim() const {
  const json identity{{"config", fs::absolute(config_path_).lexically_normal().string()}, {"set", sets_}};
  fs::create_directories(out_dir_);
  const fs::path file = fs::path(out_dir_) / "sweep.json";
  // Written aside, then linked into place: link() fails if another task claimed first.
  const fs::path aside = file.string() + "." + std::to_string(getpid());
  std::ofstream(aside) << identity.dump(2) << "\n";
  const bool linked = link(aside.c_str(), file.c_str()) == 0;
  const int link_errno = errno;
  fs::remove(aside);
  if (linked) return;
  if (link_errno != EEXIST) throw std::runtime_error(file.string() + ": cannot write (" + std::strerror(link_errno) + ")");
  std::ifstream in(file);
  const json held = json::parse(in, nullptr, false);
  if (held != identity) {
    throw std::invalid_argument(file.string() + " holds another sweep (" +
                                (held.is_discarded() ? "not valid JSON" : held.dump()) + "), not " + identity.dump() +
                                ": give another --out");
  }
}

bool Sweep::finished(std::size_t i) const { return finished_summary(folder(i)).has_value(); }

void Sweep::run(std::size_t i) const {
  fs::create_directories(folder(i));
  run_in_process(configs_.at(i), folder(i));
}

void Sweep::tabulate() const {
  std::vector<json> summaries;
  for (std::size_t i = 0; i < size(); ++i) {
    std::optional<json> s = finished_summary(folder(i));
    if (!s) throw std::runtime_error("point " + grid_.points[i].name + " has not finished");
    summaries.push_back(std::move(*s));
  }
  const fs::path csv_path = fs::path(out_dir_) / "sweep.csv";
  std::ofstream csv(csv_path), md(fs::path(out_dir_) / "sweep.md");
  std::string header, rule;
  for (const SweepAxis& a : grid_.axes) {
    csv << a.key << ',';
    header += "| " + a.key + " ";
    rule += "|---";
  }
  for (const Metric& m : kMetrics) {
    csv << m.column << ',';
    header += std::string("| ") + m.column + " ";
    rule += "|---";
  }
  csv << "safe,state_sha256\n";
  md << "# Sweep of " << config_path_ << "\n\n";
  if (!grid_.fixed.empty()) {
    md << "Every point with";
    for (const std::string& f : grid_.fixed) md << " `" << f << "`";
    md << ".\n\n";
  }
  md << header << "| safe | state_sha256 |\n" << rule << "|---|---|\n";
  for (std::size_t i = 0; i < size(); ++i) {
    const json& s = summaries[i];
    for (const std::string& ov : grid_.points[i].overrides) {
      const std::string value = ov.substr(ov.find('=') + 1);
      csv << '"' << value << "\",";
      md << "| " << value << " ";
    }
    for (const Metric& m : kMetrics) {
      csv << number(m.of(s), "%.17g") << ',';
      md << "| " << number(m.of(s), "%.4g") << " ";
    }
    const bool safe = s["safety"]["ok"].get<bool>();
    const std::string hash = s["state_sha256"].get<std::string>();
    csv << (safe ? "yes" : "no") << ',' << hash << '\n';
    md << "| " << (safe ? "yes" : "**no**") << " | `" << hash.substr(0, 12) << "` |\n";
  }
  md << "\nEach point's folder (`" << grid_.points.front().name << "`, ...) holds its summary.json and "
     << "timeseries.csv.\n";
  for (const Metric& m : kMetrics) md << "\n![" << m.column << "](sweep_" << m.column << ".png)\n";
  csv.close();
  md.close();
  if (!csv || !md) throw std::runtime_error(out_dir_ + ": cannot write sweep.csv and sweep.md");
  if (!run_python_script("subtask sweep", "subtask_sweep_plot.py",
                         {csv_path.string(), out_dir_, std::to_string(grid_.axes.size())})) {
    throw std::runtime_error(out_dir_ + ": the figures failed (the message above says why)");
  }
}

}  // namespace subtask::runtime
