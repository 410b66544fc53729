// subtask.simulate(): a whole run in this process (the engine of `subtask sim`), with its time
// series kept as numpy arrays.
#include <vector>

#include "bindings.hpp"
#include "subtask/runtime/in_process_run.hpp"
#include "subtask/simbody/simbody_plant.hpp"

namespace subtask::python {
namespace {

// One growing (steps x width) table; handed to numpy without a copy.
class Column {
 public:
  explicit Column(int width = 1) : width_(width) {}
  template <typename V>
  void add(const V& v) {
    for (int i = 0; i < width_; ++i) data_.push_back(static_cast<double>(v[i]));
  }
  void add(double v) { data_.push_back(v); }
  py::array_t<double> release(bool as_vector) {
    auto* owned = new std::vector<double>(std::move(data_));
    py::capsule free(owned, [](void* p) { delete static_cast<std::vector<double>*>(p); });
    const auto rows = static_cast<py::ssize_t>(owned->size() / static_cast<std::size_t>(width_));
    if (as_vector) return py::array_t<double>(rows, owned->data(), free);
    return py::array_t<double>({rows, static_cast<py::ssize_t>(width_)}, owned->data(), free);
  }

 private:
  int width_;
  std::vector<double> data_;
};

struct Series {
  explicit Series(int n) : q(n), qd(n), tau(n), x(3), x_d(3), xd_d(3), xdd_d(3), e(3), ed(3), eN_dot(n) {}
  Column k, t, q, qd, tau, x, x_d, xd_d, xdd_d, e, ed, eN_dot, manipulability, sigma_min, damped, clamped;
};

py::object simulate(const std::string& config_path, const py::dict& set) {
  const runtime::RunConfig config = load_config(config_path, set);
  Series s(config.model.dof);
  struct Keep : runtime::RunObserver {
    explicit Keep(Series& series) : s(series) {}
    void step(const runtime::StepRecord& r) override {
      s.k.add(static_cast<double>(r.state.k));
      s.t.add(r.state.t);
      s.q.add(r.state.q);
      s.qd.add(r.state.qd);
      s.tau.add(r.torque.tau);
      s.x.add((r.setpoint.value.x - r.status.e).eval());
      s.x_d.add(r.setpoint.value.x);
      s.xd_d.add(r.setpoint.value.xd);
      s.xdd_d.add(r.setpoint.value.xdd);
      s.e.add(r.status.e);
      s.ed.add(r.status.ed);
      s.eN_dot.add(r.status.eN_dot);
      s.manipulability.add(r.status.manipulability);
      s.sigma_min.add(r.status.sigma_min);
      s.damped.add(r.status.damped ? 1.0 : 0.0);
      s.clamped.add(r.plant_status.clamped ? 1.0 : 0.0);
    }
    Series& s;
  } keep(s);
  nlohmann::json summary;
  {
    py::gil_scoped_release unlocked;
    summary = runtime::run_in_process(config, simbody::make_plant, "", {}, &keep);
  }
  py::object result = py::module_::import("types").attr("SimpleNamespace")();
  result.attr("summary") = py::module_::import("json").attr("loads")(summary.dump());
  result.attr("k") = s.k.release(true).attr("astype")("int64");
  for (auto [name, column] : {std::pair<const char*, Column*>{"t", &s.t}, {"manipulability", &s.manipulability},
                              {"sigma_min", &s.sigma_min}}) {
    result.attr(name) = column->release(true);
  }
  for (auto [name, column] : {std::pair<const char*, Column*>{"damped", &s.damped}, {"clamped", &s.clamped}}) {
    result.attr(name) = column->release(true).attr("astype")("bool");
  }
  for (auto [name, column] : {std::pair<const char*, Column*>{"q", &s.q}, {"qd", &s.qd}, {"tau", &s.tau},
                              {"x", &s.x}, {"x_d", &s.x_d}, {"xd_d", &s.xd_d}, {"xdd_d", &s.xdd_d},
                              {"e", &s.e}, {"ed", &s.ed}, {"eN_dot", &s.eN_dot}}) {
    result.attr(name) = column->release(false);
  }
  return result;
}

}  // namespace

void bind_simulation(py::module_& m) {
  m.def("simulate", &simulate, py::arg("config"), py::arg("set") = py::dict(),
        R"(Runs a config in this process, as `subtask sim` does; returns the run.

config: path of a run config (JSON); set: {key.path: value} overrides, as `--set` (e.g.
{"duration": 2.0, "controller.subtask": "min_motion"}). Releases the GIL while it runs.
Raises ValueError for a bad config, RuntimeError for a run that failed (naming the step).

The result has .summary (the summary.json dict, state_sha256 included) and one row per step:
k, t [s]; q [rad], qd [rad/s] (the state the step acted on) and tau [N m], (steps, n); x (the
end-effector position), x_d [m], xd_d [m/s], xdd_d [m/s^2], e = x_d - x [m], ed [m/s],
(steps, 3), in B; eN_dot [rad/s], (steps, n); manipulability, sigma_min, damped and clamped
(the plant limited a torque), (steps,).)");
}

}  // namespace subtask::python
