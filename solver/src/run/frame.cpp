/// @file frame.cpp
/// A live run's state as a Frame (frame.hpp).

#include "indentlab/frame.hpp"
#include "indentlab/simulation.hpp"

namespace indentlab {

void fill_frame(const Simulation& sim, FieldKind field, Frame& f) {
  f.step = sim.step_index();
  f.t = sim.time();
  f.nx = sim.nx();
  f.ny = sim.ny();
  f.h = sim.h();
  f.x0 = sim.x_origin();
  f.punch_x = sim.punch_position();
  f.punch_speed = sim.punch_speed();
  f.kappa = sim.scene().material.kappa;
  f.geometry = sim.scene().geometry;
  f.field = field;
  sim.compute_field(field, f.values);
  f.sigma_yy = sim.surface().sigma_yy;
  f.v = sim.surface().v;
  f.u = sim.surface().u;
  f.face = sim.punch_face();
  f.edge = sim.edge_grid();
  f.edge_subgrid = sim.edge_subgrid();
  f.contact_left = sim.contact_left();
  f.contact_right = sim.contact_right();
  f.load = sim.load();
  f.penetration = sim.penetration();
  f.active_columns = sim.active_columns();
  f.active_rows = sim.active_rows();
  f.contact_state.clear();
  f.sigma_xy.clear();
  f.stick_edge = -1;
  if (sim.scene().contact != ContactKind::Friction) return;
  const SurfaceState& s = sim.surface();
  f.sigma_xy = s.sigma_xy;
  f.contact_state.resize(s.sigma_yy.size());
  for (size_t i = 0; i < s.sigma_yy.size(); ++i)
    f.contact_state[i] = node_contact(s.sigma_yy[i], s.stick[i] != 0);
  f.stick_edge = sim.stick_edge();
}

} // namespace indentlab
