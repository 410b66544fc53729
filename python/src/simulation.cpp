// subtask.simulate(): a whole run in this process (the engine of `subtask sim`), with its time
// series kept as numpy arrays.
#include <vector>

#include "bindings.hpp"
#include "subtask/runtime/in_process_run.hpp"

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

// n joints, m task rows (3, or 6 for the pose task).
struct Series {
  Series(int n, int m)
      : q(n), qd(n), tau(n), x(3), x_d(3), xd_d(m), xdd_d(m), e(m), ed(m), orientation_d(4), eN_dot(n) {}
  Column k, t, q, qd, tau, x, x_d, xd_d, xdd_d, e, ed, orientation_d, eN_dot, manipulability, sigma_min, damped,
      clamped;
};

py::object simulate(const std::string& config_path, const py::dict& set) {
  const runtime::RunConfig config = load_config(config_path, set);
  const bool pose = config.controller.params.task == Task::pose;
  Series s(config.model.dof, task_rows(config.controller.params.task).count);
  struct Keep : runtime::RunObserver {
    Keep(Series& series, bool pose_task) : s(series), pose(pose_task) {}
    void step(const runtime::StepRecord& r) override {
      s.k.add(static_cast<double>(r.state.k));
      s.t.add(r.state.t);
      s.q.add(r.state.q);
      s.qd.add(r.state.qd);
      s.tau.add(r.torque.tau);
      s.x.add((r.setpoint.value.x - r.status.e.head<3>()).eval());
      s.x_d.add(r.setpoint.value.x);
      s.xd_d.add(r.setpoint.value.xd);
      s.xdd_d.add(r.setpoint.value.xdd);
      s.e.add(r.status.e);
      s.ed.add(r.status.ed);
      if (pose) s.orientation_d.add(wxyz(r.setpoint.value.orientation));
      s.eN_dot.add(r.status.eN_dot);
      s.manipulability.add(r.status.manipulability);
      s.sigma_min.add(r.status.sigma_min);
      s.damped.add(r.status.damped ? 1.0 : 0.0);
      s.clamped.add(r.plant_status.clamped ? 1.0 : 0.0);
    }
    Series& s;
    bool pose;
  } keep(s, pose);
  nlohmann::json summary;
  {
    py::gil_scoped_release unlocked;
    summary = runtime::run_in_process(config, "", {}, &keep);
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
  if (pose) result.attr("orientation_d") = s.orientation_d.release(false);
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
end-effector position), x_d [m], (steps, 3); xd_d [m/s], xdd_d [m/s^2], e = x_d - x [m],
ed [m/s], (steps, m), in B, where m = 3 for the position task and 6 for the pose task (the
angular rows [rad/s, rad/s^2], e's the orientation error e_o [rad]), which also has
orientation_d, R_d as quaternions (w, x, y, z), (steps, 4); eN_dot [rad/s], (steps, n);
manipulability, sigma_min, damped and clamped (the plant limited a torque), (steps,).)");
}

}  // namespace subtask::python
