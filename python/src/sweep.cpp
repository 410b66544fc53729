// The sweep's plan and one point's run, for subtask.sweep() (subtask/_sweep.py), which runs the
// points on threads here or as Dask tasks; both halves are the C++ of `subtask sweep`.
#include "bindings.hpp"
#include "subtask/runtime/in_process_run.hpp"
#include "subtask/runtime/sweep.hpp"

namespace subtask::python {

void bind_sweep(py::module_& m) {
  py::class_<runtime::Sweep>(m, "_Sweep", "A sweep's grid and folder (subtask/runtime/sweep.hpp).")
      .def(py::init<std::string, std::vector<std::string>, std::string>(), py::arg("config"), py::arg("sets"),
           py::arg("out"))
      .def("__len__", &runtime::Sweep::size)
      .def("name", [](const runtime::Sweep& s, std::size_t i) { return s.grid().points.at(i).name; })
      .def("overrides", &runtime::Sweep::overrides)
      .def("folder", &runtime::Sweep::folder)
      .def("claim", &runtime::Sweep::claim)
      .def("finished", &runtime::Sweep::finished)
      .def("run", &runtime::Sweep::run, py::call_guard<py::gil_scoped_release>())
      .def("tabulate", &runtime::Sweep::tabulate, py::call_guard<py::gil_scoped_release>());
  m.def(
      "_run_sweep_point",
      [](const std::string& config, const std::vector<std::string>& overrides, const std::string& dir) {
        const runtime::RunConfig c = runtime::load_run_config(config, overrides);
        py::gil_scoped_release unlocked;
        runtime::run_in_process(c, dir);
      },
      py::arg("config"), py::arg("overrides"), py::arg("dir"),
      "Runs the config with `subtask sim --set`-style overrides into dir (summary.json, timeseries.csv).");
}

}  // namespace subtask::python
