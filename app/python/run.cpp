/// @file run.cpp
/// A whole run from Python (bindings.hpp): run_scene with the GIL released,
/// Ctrl-C and a progress callback seen between steps, into a run file or
/// kept in memory (RunOptions::results); and run files read back
/// (read_run_file) with their arrays as NumPy arrays.

#include <chrono>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "gil.hpp"
#include "indentlab/run_reader.hpp"
#include "indentlab/runner.hpp"

namespace indentlab::python {

namespace {

using Clock = std::chrono::steady_clock;

/// Calls progress(step, steps, t, edge, load) after the first step, then
/// after a step at least `interval` after the last call, and after the last step.
class ProgressCalls {
public:
  explicit ProgressCalls(const py::object& progress) : progress_(progress) {}
  bool due(const Simulation& sim) const {
    return !progress_.is_none() &&
           (!called_ || sim.finished() || Clock::now() - last_ >= std::chrono::milliseconds(200));
  }
  /// With the GIL held.
  void call(const Simulation& sim) {
    called_ = true;
    last_ = Clock::now();
    progress_(sim.step_index(), sim.steps(), sim.time(), sim.edge_subgrid(), sim.load());
  }

private:
  const py::object& progress_;
  bool called_ = false;
  Clock::time_point last_;
};

/// run_scene of the scene's JSON text into `output` ("" for none) and, when
/// given, `results`, as indentlab-batch runs it (no frames: the steps go
/// blocked in time). Returns the summary as JSON text.
std::string run_into(const std::string& scene_text, const std::string& output, RunFile* results,
                     const py::object& progress) {
  const Scene scene = scene_from_json_text(scene_text, "scene");
  PythonStop stop;
  ProgressCalls calls(progress);
  RunSummary summary;
  {
    SolverSection section(stop);
    RunOptions options;
    options.output = output;
    options.results = results;
    options.cancel = &stop.flag;
    options.fields_every = 0;
    options.after_step = [&](const Simulation& sim, const RunRecorder&) {
      const bool report = calls.due(sim);
      section.check_signals(report);
      if (report) section.with_python([&] { calls.call(sim); });
    };
    summary = run_scene(scene, options);
  }
  stop.rethrow_if_any();
  return summary_to_json(summary).dump();
}

std::string run(const std::string& scene_text, const std::string& output, const py::object& progress) {
  return run_into(scene_text, output, nullptr, progress);
}

/// The run with no file: (summary JSON text, the RunFile it would have written).
py::tuple run_in_memory(const std::string& scene_text, const py::object& progress) {
  RunFile results;
  std::string summary = run_into(scene_text, "", &results, progress);
  return py::make_tuple(std::move(summary), std::move(results));
}

/// The snapshots of a run kept in memory, per field an array (m, ny, nx)
/// of float32 over the RunFile's own values (no copy; `self` keeps them).
py::dict snapshot_values(const py::object& self) {
  const auto& r = self.cast<const RunFile&>();
  py::dict d;
  const auto m = static_cast<py::ssize_t>(r.snapshot_t.size());
  const auto ny = static_cast<py::ssize_t>(r.y.size()), nx = static_cast<py::ssize_t>(r.nx);
  for (std::size_t k = 0; k < r.snapshot_values.size() && k < r.snapshot_fields.size(); ++k) {
    if (r.snapshot_values[k].size() != static_cast<std::size_t>(m * ny * nx))
      throw std::logic_error("snapshot_values: field '" + r.snapshot_fields[k] + "' holds " +
                             std::to_string(r.snapshot_values[k].size()) + " values, not m x ny x nx");
    py::array_t<float> values({m, ny, nx}, r.snapshot_values[k].data(), self);
    values.attr("setflags")(py::arg("write") = false);
    d[py::str(r.snapshot_fields[k])] = values;
  }
  return d;
}

/// The scene's contact law is friction / its punch slides (its JSON holds
/// motion.U): the runs whose file has a /friction / /sliding group.
bool scene_has_friction(const RunFile& r) {
  const auto scene = nlohmann::json::parse(r.scene_json);
  return scene.value("contact", "") == "friction";
}
bool scene_slides(const RunFile& r) {
  const auto scene = nlohmann::json::parse(r.scene_json);
  return scene.contains("motion") && scene["motion"].contains("U");
}

/// The /friction group by the file's names (empty without friction).
py::dict friction_rows(const RunFile& r) {
  py::dict d;
  if (!scene_has_friction(r)) return d;
  const auto nx = static_cast<std::size_t>(r.nx);
  const std::size_t rows = r.stick_edge.size();
  d["stick_edge"] = to_array(r.stick_edge);
  d["sigma_xy"] = to_array(r.sigma_xy, rows, nx);
  d["state"] = to_array(r.state, rows, nx);
  return d;
}

/// The /sliding group by the file's names (empty for a punch pressed in
/// place); stick_left, stick_right in sliding friction runs only.
py::dict sliding_series(const RunFile& r) {
  py::dict d;
  if (!scene_slides(r)) return d;
  d["x_p"] = to_array(r.slide_x_p);
  d["X_left"] = to_array(r.slide_left);
  d["X_right"] = to_array(r.slide_right);
  if (scene_has_friction(r)) {
    d["stick_left"] = to_array(r.slide_stick_left);
    d["stick_right"] = to_array(r.slide_stick_right);
  }
  return d;
}

RunFile open_run_file(const std::string& path) {
  py::gil_scoped_release release;
  return read_run_file(path);
}

void bind_run_file(py::module_& m) {
  py::class_<RunFile>(m, "RunFile",
                      "A run file read back (read_run_file) or a run kept in memory (run_in_memory); "
                      "arrays are copies, but snapshot_values: read-only views of its memory.")
      .def_readonly("scene_json", &RunFile::scene_json)
      .def_readonly("summary_json", &RunFile::summary_json)
      .def_readonly("complete", &RunFile::complete)
      .def_readonly("steps_done", &RunFile::steps_done)
      .def_readonly("nx", &RunFile::nx)
      .def_property_readonly("x", [](const RunFile& r) { return to_array(r.x); })
      .def_property_readonly("y", [](const RunFile& r) { return to_array(r.y); })
      .def_property_readonly("series",
                             [](const RunFile& r) {
                               py::dict d;
                               const std::pair<const char*, const std::vector<double>*> series[] = {
                                   {"t", &r.t},    {"X", &r.X}, {"X_subgrid", &r.X_subgrid},
                                   {"P", &r.P},    {"p", &r.p}, {"p_dot", &r.p_dot},
                                   {"t_P", &r.t_P}};
                               for (const auto& [name, values] : series)
                                 if (!values->empty() || values == &r.t) d[name] = to_array(*values);
                               return d;
                             })
      .def_property_readonly("surface",
                             [](const RunFile& r) {
                               py::dict d;
                               const auto nx = static_cast<std::size_t>(r.nx);
                               d["sigma_yy"] = to_array(r.sigma_yy, r.t.size(), nx);
                               d["v"] = to_array(r.v, r.t.size(), nx);
                               d["u"] = to_array(r.u, r.t.size(), nx);
                               return d;
                             })
      .def_property_readonly("friction", &friction_rows,
                             "A friction run's /friction group: {stick_edge: (n,), sigma_xy, state: "
                             "(n, nx)} float64; empty for another contact law.")
      .def_property_readonly("sliding", &sliding_series,
                             "A sliding run's /sliding group: {x_p, X_left, X_right: (n,)} float64, with "
                             "friction also stick_left, stick_right; empty for a punch pressed in place.")
      .def_property_readonly("snapshot_t", [](const RunFile& r) { return to_array(r.snapshot_t); })
      .def_readonly("snapshot_fields", &RunFile::snapshot_fields)
      .def_property_readonly("snapshot_values", &snapshot_values,
                             "A run kept in memory: {field: (m, ny, nx) float32, read-only}; "
                             "empty for a file read back (read_snapshot).")
      .def_readonly("receiver_positions", &RunFile::receiver_positions)
      .def_property_readonly("receiver_arrivals",
                             [](const RunFile& r) {
                               py::dict d;
                               d["P"] = to_array(r.receiver_arrival_p);
                               d["S"] = to_array(r.receiver_arrival_s);
                               d["R"] = to_array(r.receiver_arrival_r);
                               return d;
                             })
      .def_property_readonly("receiver_t", [](const RunFile& r) { return to_array(r.receiver_t); })
      .def_property_readonly("receiver_values",
                             [](const RunFile& r) {
                               py::dict d;
                               const std::size_t count = r.receiver_positions.size();
                               for (std::size_t f = 0; f < r.receiver_fields.size(); ++f)
                                 d[py::str(r.receiver_fields[f])] =
                                     to_array(r.receiver_values[f], r.receiver_t.size(), count);
                               return d;
                             })
      .def_readonly("lost", &RunFile::lost)
      .def(
          "read_snapshot",
          [](const RunFile& r, const std::string& path, const std::string& field, int index) {
            std::vector<float> values;
            {
              py::gil_scoped_release release;
              values = r.read_snapshot(path, field, index);
            }
            const auto ny = static_cast<py::ssize_t>(r.y.size());
            return py::array_t<float>({ny, static_cast<py::ssize_t>(r.nx)}, values.data());
          },
          py::arg("path"), py::arg("field"), py::arg("index"),
          "Snapshot `index` of `field` from the file at `path`, (ny, nx) float32.");
}

} // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("scene_text"), py::arg("output"), py::arg("progress"),
        "Runs the scene (JSON text) into `output` ('' for no file), the GIL released; "
        "progress(step, steps, t, edge, load) or None. Returns the summary as JSON text.");
  bind_run_file(m);
  m.def("run_in_memory", &run_in_memory, py::arg("scene_text"), py::arg("progress"),
        "Runs the scene (JSON text) with no file, the GIL released; progress as for run. Returns "
        "(summary as JSON text, RunFile of what the run file would hold, snapshot_values included).");
  m.def("read_run_file", &open_run_file, py::arg("path"), "Reads a run file (complete or partial).");
}

} // namespace indentlab::python
