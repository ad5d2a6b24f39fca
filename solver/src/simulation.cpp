// The run as the library's users see it (indentlab/simulation.hpp): the
// engine of the scene's precision and geometry, chosen once here, behind
// Simulation's accessors. The engine's parts: step/engine.hpp.

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "indentlab/row_kernel.hpp"
#include "indentlab/simulation.hpp"
#include "step/engine.hpp"

namespace indentlab {

Simulation::Simulation(const Scene& scene) {
  validate(scene);
  row_kernel_in_use(); // refuses a bad INDENTLAB_ROW_KERNEL before any step
  // A sliding punch: the whole width (geometry/full_plane.hpp); plane strain only (validate).
  if (scene.sliding()) {
    if (scene.scheme.precision == Precision::Float)
      impl_ = std::make_unique<Engine<float, FullPlaneGeometry>>(scene);
    else
      impl_ = std::make_unique<Engine<double, FullPlaneGeometry>>(scene);
    return;
  }
  if (scene.scheme.precision == Precision::Float)
    impl_ = scene.geometry == Geometry::Axisymmetric
                ? std::unique_ptr<Impl>(std::make_unique<Engine<float, AxisymGeometry>>(scene))
                : std::make_unique<Engine<float, PlaneGeometry>>(scene);
  else
    impl_ = scene.geometry == Geometry::Axisymmetric
                ? std::unique_ptr<Impl>(std::make_unique<Engine<double, AxisymGeometry>>(scene))
                : std::make_unique<Engine<double, PlaneGeometry>>(scene);
}
Simulation::~Simulation() = default;

void Simulation::step() {
  if (!finished()) impl_->advance();
}
void Simulation::advance(int n, const std::function<void()>& on_step) {
  if (n > 0 && !finished()) impl_->advance_many(n, on_step);
}
void Simulation::set_time_block(int steps_per_pass) {
  impl_->time_block = std::max(0, steps_per_pass);
}
void Simulation::set_cores_shared(bool shared) {
  impl_->cores_shared = shared;
}
int Simulation::time_block() const {
  return impl_->block_length();
}
bool Simulation::finished() const {
  return impl_->step >= impl_->steps;
}
const Scene& Simulation::scene() const {
  return impl_->scene;
}
int Simulation::nx() const {
  return impl_->nx;
}
int Simulation::ny() const {
  return impl_->ny;
}
double Simulation::h() const {
  return impl_->h;
}
double Simulation::dt() const {
  return impl_->dt;
}
int Simulation::steps() const {
  return impl_->steps;
}
int Simulation::step_index() const {
  return impl_->step;
}
double Simulation::time() const {
  return impl_->step * impl_->dt;
}
double Simulation::node_x(int i) const {
  return impl_->x_of(i);
}
double Simulation::x_origin() const {
  return impl_->x_of(0);
}
double Simulation::edge_grid() const {
  const auto& m = *impl_;
  if (m.edge < 0) return -1.0;
  return m.sliding ? 0.5 * (m.edge - m.edge_left) * m.h : m.x_of(m.edge);
}
double Simulation::edge_subgrid() const {
  const auto& m = *impl_;
  if (!m.sliding) return m.edge_sub;
  return m.edge < 0 ? -1.0 : 0.5 * (m.edge_sub - m.edge_left_sub);
}
double Simulation::contact_left() const {
  return impl_->sliding ? impl_->edge_left_sub : -impl_->edge_sub;
}
double Simulation::contact_right() const {
  return impl_->edge_sub;
}
double Simulation::punch_position() const {
  return impl_->punch.position(time());
}
double Simulation::punch_speed() const {
  return impl_->punch.sliding_speed(time());
}
int Simulation::edge_index() const {
  return impl_->edge;
}
double Simulation::stick_edge() const {
  const int e = impl_->stick_edge_index();
  return e < 0 ? -1.0 : e * impl_->h;
}
double Simulation::stick_left() const {
  const int i = impl_->stick_zone_indices().first;
  return i < 0 ? std::numeric_limits<double>::quiet_NaN() : impl_->x_of(i);
}
double Simulation::stick_right() const {
  const int i = impl_->stick_zone_indices().second;
  return i < 0 ? std::numeric_limits<double>::quiet_NaN() : impl_->x_of(i);
}
double Simulation::load() const {
  return impl_->load;
}
double Simulation::penetration() const {
  return impl_->p_now;
}
double Simulation::punch_velocity() const {
  const auto& m = *impl_;
  if (m.impact) return m.dyn.velocity();
  return m.step > 0 ? (m.p_now - m.p_before) / m.dt : 0.0;
}
double Simulation::punch_impulse() const {
  return impl_->impact ? impl_->dyn.impulse() : 0.0;
}
Simulation::EnergyBudget Simulation::energy_budget() const {
  const auto& m = *impl_;
  EnergyBudget b;
  b.available = m.track_energy;
  if (!b.available) return b;
  b.elastic = m.mirror * m.energy();
  b.absorbed = m.mirror * m.absorbed;
  b.contact_loss = m.mirror * m.contact_loss;
  b.punch_work = m.mirror * m.punch_work;
  b.friction_loss = m.mirror * m.friction_loss;
  b.sliding_work = m.mirror * m.sliding_work;
  b.friction_dissipation = m.mirror * m.friction_dissipation;
  if (m.impact) {
    const double M = m.dyn.mass(), V = m.dyn.velocity(), V0 = m.scene.motion.V0;
    b.initial_kinetic = 0.5 * M * V0 * V0;
    b.punch_kinetic = 0.5 * M * V * V;
    // F sum (p^{n+1} - p^{n-1})/2 telescopes to F (p^N + p^{N-1} - p^0 - p^{-1})/2.
    b.force_work = m.dyn.force() * 0.5 * (m.dyn.p() + m.dyn.p_prev() + V0 * m.dt);
  }
  return b;
}
const SurfaceState& Simulation::surface() const {
  return impl_->surface;
}
double Simulation::stress_time() const {
  const bool lagged = impl_->scene.scheme.surface == SurfaceScheme::Sbp && impl_->step > 0;
  return time() - (lagged ? impl_->dt : 0.0);
}
std::vector<double> Simulation::punch_face() const {
  std::vector<double> f(impl_->nx);
  for (int i = 0; i < impl_->nx; ++i)
    f[i] = impl_->face(i);
  return f;
}
int Simulation::surface_solves_last_step() const {
  return impl_->solves;
}
void Simulation::compute_field(FieldKind kind, std::vector<float>& out) const {
  impl_->field(kind, out);
}
void Simulation::compute_field(FieldKind kind, std::vector<double>& out) const {
  const int nx = impl_->nx, ny = impl_->ny;
  out.assign(static_cast<size_t>(nx) * ny, 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      out[static_cast<size_t>(j) * nx + i] = impl_->node_value(kind, i, j);
}
double Simulation::node_value(FieldKind kind, int i, int j) const {
  const auto& m = *impl_;
  if (m.probe_level >= 0) {
    const std::size_t n = m.probes.size();
    for (std::size_t p = 0; p < n; ++p)
      if (m.probes[p].kind == kind && m.probes[p].i == i && m.probes[p].j == j)
        return m.probe_levels[static_cast<std::size_t>(m.probe_level) * n + p];
  }
  return m.node_value(kind, i, j);
}
void Simulation::set_probes(std::vector<Probe> probes) {
  impl_->probes = std::move(probes);
}
double Simulation::energy() const {
  return impl_->energy();
}
int Simulation::active_columns() const {
  return impl_->ia;
}
int Simulation::active_rows() const {
  return impl_->ja;
}
double Simulation::cell_updates() const {
  return impl_->updates;
}

} // namespace indentlab
