// Test-only access to a Simulation (indentlab/testing/simulation_access.hpp).

#include "indentlab/testing/simulation_access.hpp"

#include "step/engine_base.hpp"

namespace indentlab {

void SimulationTestAccess::set_state(Simulation& sim, const std::vector<double>& u_now,
                                     const std::vector<double>& v_now, const std::vector<double>& u_prev,
                                     const std::vector<double>& v_prev) {
  sim.impl_->set_state(u_now, v_now, u_prev, v_prev);
}

void SimulationTestAccess::apply(const Simulation& sim, const std::vector<double>& u,
                                 const std::vector<double>& v, std::vector<double>& Lu,
                                 std::vector<double>& Lv) {
  sim.impl_->apply(u, v, Lu, Lv);
}

void SimulationTestAccess::disable_contact(Simulation& sim) {
  sim.impl_->contact_enabled = false;
}

void SimulationTestAccess::set_tile_columns(Simulation& sim, int columns) {
  sim.impl_->tile_columns = columns;
}

int SimulationTestAccess::last_pass_tiles(const Simulation& sim) {
  return sim.impl_->last_pass_tiles;
}

void SimulationTestAccess::set_path_selector(Simulation& sim, const PathSelector::Settings& settings) {
  sim.impl_->path_selector = PathSelector(settings);
}

void SimulationTestAccess::set_path_clock(Simulation& sim, std::function<double()> seconds) {
  sim.impl_->path_clock = std::move(seconds);
}

double SimulationTestAccess::path_rate(const Simulation& sim, PathSelector::Path path) {
  return sim.impl_->path_selector.rate(path);
}

long long SimulationTestAccess::path_windows(const Simulation& sim) {
  return sim.impl_->path_selector.windows();
}

int SimulationTestAccess::last_pass_threads(const Simulation& sim) {
  return sim.impl_->last_pass_threads;
}

int SimulationTestAccess::last_pass_lean(const Simulation& sim) {
  return sim.impl_->last_pass_lean;
}

std::vector<double> SimulationTestAccess::mass_weights(const Simulation& sim) {
  const Simulation::Impl& m = *sim.impl_;
  std::vector<double> w(static_cast<size_t>(m.nx) * m.ny);
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i)
      w[static_cast<size_t>(j) * m.nx + i] = m.mass_weight(i, j);
  return w;
}

} // namespace indentlab
