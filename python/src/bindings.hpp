// What the binding files share: numpy <-> Eigen conversions that check shape and finiteness
// and raise ValueError naming the argument.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "subtask/runtime/run_config.hpp"
#include "subtask/task.hpp"
#include "subtask/types.hpp"

namespace subtask::python {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A finite vector of `size` values (any 1-D array-like); ValueError naming `what` otherwise.
template <typename Vector>
Vector vector_arg(const Array& a, py::ssize_t size, const char* what) {
  if (a.ndim() != 1 || a.shape(0) != size) {
    std::string got = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) got += (d ? ", " : "") + std::to_string(a.shape(d));
    throw py::value_error(std::string(what) + " must have shape (" + std::to_string(size) + ",), got " + got +
                          (a.ndim() == 1 ? ",)" : ")"));
  }
  Vector v = Eigen::Map<const Eigen::VectorXd>(a.data(), size);  // c_style: contiguous
  if (!v.allFinite()) throw py::value_error(std::string(what) + " is not finite");
  return v;
}

// A new numpy array (rows x cols, or (rows,) if cols == 0) holding `m`, row-major.
template <typename Matrix>
py::array_t<double> to_numpy(const Matrix& m, bool as_vector = false) {
  const auto rows = static_cast<py::ssize_t>(m.rows()), cols = static_cast<py::ssize_t>(m.cols());
  py::array_t<double> out = as_vector ? py::array_t<double>(rows * cols) : py::array_t<double>({rows, cols});
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out.mutable_data(), rows, cols) = m;
  return out;
}

// The run config at `path` with `set`'s {key.path: value} overrides applied (values as JSON,
// as `--set` takes them); ConfigError (ValueError) names what is wrong.
runtime::RunConfig load_config(const std::string& path, const py::dict& set);

// The desired motion from arrays: x_d [m] (3), xd_d, xdd_d (the rows of `task`: 3, or 6 with
// omega and alpha) and, for the pose task only, orientation (w, x, y, z); ValueError naming the
// argument otherwise.
TaskSetpoint setpoint_arg(const Array& x_d, const Array& xd_d, const Array& xdd_d, const std::optional<Array>& orientation,
                          Task task);

// The GIL on a thread Python did not start (a node kit's loop, the middleware's): the thread's
// Python state is made on its first call and kept, where py::gil_scoped_acquire alone makes
// and frees it on every call, a cost a node kit pays every step.
class KitGil {
 public:
  KitGil() {
    thread_local const bool kept = (gil_.inc_ref(), true);
    static_cast<void>(kept);
  }

 private:
  py::gil_scoped_acquire gil_;
};

// A node's command line from Python (sys.argv) as main() gets it; ["python"] if empty.
class Argv {
 public:
  explicit Argv(const std::vector<std::string>& args) : strings_(args.empty() ? std::vector<std::string>{"python"} : args) {
    for (std::string& a : strings_) pointers_.push_back(a.data());
    pointers_.push_back(nullptr);
  }
  int argc() const { return static_cast<int>(strings_.size()); }
  char** argv() { return pointers_.data(); }

 private:
  std::vector<std::string> strings_;
  std::vector<char*> pointers_;  // into strings_, then nullptr
};

// (subtask.Model, subtask.Controller) of `config`, exactly as its controller_node makes them.
py::tuple model_and_controller(const runtime::RunConfig& config);

// What `config` runs, as Participant.run gives it: config, dt [s], duration [s], steps, mode,
// task, subtask, q0 [rad], session, peer_timeout [s], resend_period [s], recorders.
py::dict run_info(const runtime::RunConfig& config);

// Raises subtask.UnknownTopic (a ValueError and a KeyError: bad input, and a name a mapping does
// not hold) with `message`.
[[noreturn]] void raise_unknown_topic(const std::string& message);

void bind_model(py::module_& m);
void bind_controller(py::module_& m);
void bind_simulation(py::module_& m);
void bind_sweep(py::module_& m);
void bind_recording(py::module_& m);
void bind_participant(py::module_& m);
void bind_driver(py::module_& m);
void bind_trajectory_node(py::module_& m);
void bind_controller_node(py::module_& m);

}  // namespace subtask::python
