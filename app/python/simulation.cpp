/// @file simulation.cpp
/// A Simulation stepped by hand from Python (bindings.hpp): steps without the
/// GIL, Ctrl-C seen between passes; the state read as NumPy copies. One
/// thread steps it at a time; its state is not read while it steps.

#include <algorithm>
#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "gil.hpp"
#include "indentlab/simulation.hpp"

namespace indentlab::python {

namespace {

/// A Simulation and whether a thread is stepping it.
class SteppedSimulation {
public:
  explicit SteppedSimulation(const std::string& scene_text)
      : sim_(std::make_unique<Simulation>(scene_from_json_text(scene_text, "scene"))) {}

  /// The simulation, to read: refused while a thread steps it.
  const Simulation& sim() const {
    if (stepping_.load()) throw std::runtime_error("the Simulation is being stepped in another thread");
    return *sim_;
  }

  /// Up to n steps (fewer at the end), a pass of Simulation::advance at a
  /// time, pending signals looked at after each pass.
  void step(int n) {
    if (n < 0) throw py::value_error("step: n = " + std::to_string(n) + ": allowed range n >= 0");
    if (stepping_.exchange(true))
      throw std::runtime_error("the Simulation is being stepped in another thread");
    struct Stepping {
      std::atomic<bool>& flag;
      ~Stepping() { flag.store(false); }
    } stepping{stepping_};
    PythonStop stop;
    {
      SolverSection section(stop);
      const int pass = std::max(1, sim_->time_block());
      for (int done = 0; done < n && !sim_->finished() && !stop.flag.load();) {
        const int k = std::min(pass, n - done);
        sim_->advance(k);
        done += k;
        section.check_signals();
      }
    }
    stop.rethrow_if_any();
  }

private:
  std::unique_ptr<Simulation> sim_;
  std::atomic<bool> stepping_{false};
};

py::array_t<double> field(const SteppedSimulation& s, const std::string& name) {
  const Simulation& sim = s.sim();
  std::vector<double> values;
  sim.compute_field(field_from_string(name), values);
  return to_array(values, static_cast<std::size_t>(sim.ny()), static_cast<std::size_t>(sim.nx()));
}

py::dict surface(const SteppedSimulation& s) {
  const SurfaceState& surf = s.sim().surface();
  py::dict d;
  d["sigma_yy"] = to_array(surf.sigma_yy);
  d["v"] = to_array(surf.v);
  d["u"] = to_array(surf.u);
  return d;
}

/// A read-only property of the simulation.
template <typename F> void state(py::class_<SteppedSimulation>& c, const char* name, F f, const char* doc) {
  c.def_property_readonly(
      name, [f](const SteppedSimulation& s) { return f(s.sim()); }, doc);
}

} // namespace

void bind_simulation(py::module_& m) {
  py::class_<SteppedSimulation> c(m, "Simulation", "A Simulation of the scene (JSON text), stepped by hand.");
  c.def(py::init<const std::string&>(), py::arg("scene_text"));
  c.def("step", &SteppedSimulation::step, py::arg("n") = 1, "Advance up to n steps, the GIL released.");
  c.def("field", &field, py::arg("name"), "Field `name` at the current time, (ny, nx) float64 copy.");
  c.def_property_readonly("surface", &surface, "Surface arrays sigma_yy, v, u (nx each), copies.");
  state(
      c, "t", [](const Simulation& s) { return s.time(); }, "Time (d/c1).");
  state(
      c, "step_index", [](const Simulation& s) { return s.step_index(); }, "Steps done.");
  state(
      c, "steps", [](const Simulation& s) { return s.steps(); }, "Steps of the whole run.");
  state(
      c, "finished", [](const Simulation& s) { return s.finished(); }, "All steps done.");
  state(
      c, "dt", [](const Simulation& s) { return s.dt(); }, "Time step (d/c1).");
  state(
      c, "h", [](const Simulation& s) { return s.h(); }, "Grid spacing (d).");
  state(
      c, "nx", [](const Simulation& s) { return s.nx(); }, "Nodes along x.");
  state(
      c, "ny", [](const Simulation& s) { return s.ny(); }, "Nodes along y.");
  state(
      c, "edge", [](const Simulation& s) { return s.edge_subgrid(); }, "Sub-grid contact edge X (d).");
  state(
      c, "edge_grid", [](const Simulation& s) { return s.edge_grid(); }, "Last grid node in contact (d).");
  state(
      c, "load", [](const Simulation& s) { return s.load(); }, "Load P on the punch.");
  state(
      c, "penetration", [](const Simulation& s) { return s.penetration(); }, "Penetration p (d).");
  state(
      c, "punch_velocity", [](const Simulation& s) { return s.punch_velocity(); }, "Punch velocity (c1).");
  state(
      c, "punch_face", [](const Simulation& s) { return to_array(s.punch_face()); }, "Punch face f(x_i, t).");
}

} // namespace indentlab::python
