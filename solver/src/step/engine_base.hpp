#pragma once
/// @file engine_base.hpp
/// The precision-independent state of a run, shared by every engine
/// (Simulation::Impl), and the steps' bookkeeping on it: the active region
/// (grid/active_region.cpp), the contact edge and the load (contact/edge.cpp,
/// contact/load.cpp).
/// Internal header.

#include <chrono>
#include <cmath>
#include <functional>
#include <utility>
#include <vector>

#include "contact/impact.hpp"
#include "energy/mass_weights.hpp"
#include "indentlab/path_selector.hpp"
#include "indentlab/punch.hpp"
#include "indentlab/simulation.hpp"

namespace indentlab {

/// Precision-independent part of the state, shared by both engines.
struct Simulation::Impl {
  Scene scene;
  Punch punch;
  int nx = 0, ny = 0, steps = 0, step = 0;
  double h = 0, dt = 0;
  double kappa = 0, lambda = 0;
  SurfaceState surface;
  std::vector<double> profile; // h(x_i - x_p) at the level the contact is solved for
  std::vector<char> in_contact;
  int edge = -1;
  double edge_sub = -1;
  // The sliding punch (docs/sliding.md): the whole width, node i at
  // x_i = (i + i_origin) h (i_origin = 0 on the half domain); the punch's
  // axis at x_punch = x_p(t) of the level the contact is solved for (0 when
  // it does not slide), and the contact's left edge (edge, edge_sub are then
  // its right edge, in x).
  bool sliding = false;
  int i_origin = 0;
  double x_punch = 0;
  int edge_left = -1;
  double edge_left_sub = 0;
  double load = 0;
  // Surface area each node's contact stress acts on (the load's quadrature
  // weights): (i == 0 ? 1 : 2) h in the plane (both sides of x = 0), 2 pi rho_i h in r-z.
  std::vector<double> surface_area;
  // Mass weight of column i over h^(dim - 1): 1/2 on the symmetry line and 1
  // (plane); rho_i / h = 1/8 on the axis and i (r-z). Row 0 has another 1/2.
  std::vector<double> column_weight;
  double cell_volume = 0; // h^2 (plane) or 2 pi h^3 (r-z): mass = cell_volume * weight
  // The weights above cover the half domain x >= 0 in the plane (the full
  // domain is twice it) and the whole solid in r-z.
  double mirror = 2;
  int solves = 0;
  int ia = 0, ja = 0; // active columns / rows
  double front = 0;   // radius reached by waves (x direction)
  double updates = 0;
  int threads = 1;
  bool contact_enabled = true;
  int time_block = 0;        // steps per pass of temporal blocking: 0 automatic, 1 off
  bool cores_shared = false; // the caller draws on the same cores (Simulation::set_cores_shared)
  int tile_columns = 0;      // columns per tile of a blocked pass: 0 automatic (tests and benchmarks set it)
  int last_pass_tiles = 0;   // column tiles of the last blocked pass
  int last_pass_threads = 0; // threads that swept the last blocked pass
  int last_pass_lean = 0;    // columns its tiles' edges leaned a level (indentlab/pass_choice.hpp, cut_tiles)
  // Step by step or blocked by measurement (indentlab/path_selector.hpp), and
  // whether the path is being measured now (set where the path is chosen).
  PathSelector path_selector;
  mutable bool path_timed = false;
  // The clock of the path's measurement, in seconds: steady_clock, or a
  // test's (SimulationTestAccess::set_path_clock).
  std::function<double()> path_clock;
  double path_seconds() const {
    return path_clock
               ? path_clock()
               : std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  // Nodes read at every step (Simulation::set_probes), their values at each
  // level of a blocked pass ([level - 1][probe]), and the level handed to
  // on_step() (-1 outside a pass's hand-over: node_value computes).
  std::vector<Simulation::Probe> probes;
  std::vector<double> probe_levels;
  int probe_level = -1;
  // Penetration at the current level, p^n (prescribed: p(t_n); impact: the
  // punch's state), and at the level before.
  double p_now = 0, p_before = 0;
  // Impact (docs/impact.md): the punch's dynamics, and the energy budget of
  // the SBP closure, half domain x >= 0 (the full domain is twice it):
  // what the damping layer absorbed, what the contact took at node pickups,
  // and the work of the punch's load on the solid, each summed over the steps.
  bool impact = false;
  detail::PunchDynamics dyn;
  bool track_energy = false;
  double absorbed = 0, contact_loss = 0, punch_work = 0;
  // Friction contact (docs/friction.md): the budget's friction terms.
  bool friction = false;
  double friction_loss = 0, friction_dissipation = 0;
  // Sliding: the part of punch_work that the punch's horizontal motion does
  // (the profile moving under the nodes, the tangential reactions).
  double sliding_work = 0;
  explicit Impl(const Scene& s) : scene(s), punch(s) {
    impact = s.motion.kind == MotionKind::Impact;
    friction = s.contact == ContactKind::Friction;
    sliding = s.sliding();
    i_origin = static_cast<int>(std::lround(s.x_origin() / s.grid.dx));
    // The budget costs a pass over the damping layer a step: impacts,
    // friction and sliding punches only.
    track_energy = (impact || friction || sliding) && s.scheme.surface == SurfaceScheme::Sbp;
    if (impact) {
      dyn = detail::PunchDynamics(s.motion.mass, s.motion.V0, s.motion.force, s.dt());
      p_before = dyn.p_prev(); // p^{-1} = -V0 dt
    }
  }
  virtual ~Impl() = default;
  virtual void advance() = 0;
  // n steps, on_step() after each (fields valid after the last only).
  virtual void advance_many(int n, const std::function<void()>& on_step) {
    for (int k = 0; k < n && step < steps; ++k) {
      advance();
      if (on_step) on_step();
    }
  }
  virtual int block_length() const { return 1; }
  virtual void field(FieldKind kind, std::vector<float>& out) const = 0;
  virtual double node_value(FieldKind kind, int i, int j) const = 0;
  virtual double energy() const = 0;
  virtual void set_state(const std::vector<double>&, const std::vector<double>&, const std::vector<double>&,
                         const std::vector<double>&) = 0;
  // L (u, v) on scratch levels, free surface, no damping: the state untouched.
  virtual void apply(const std::vector<double>& u, const std::vector<double>& v, std::vector<double>& Lu,
                     std::vector<double>& Lv) const = 0;

  double face(int i) const { return p_now - profile[i]; }
  double x_of(int i) const { return (i + i_origin) * h; }
  // Mass weight w_ij of node (i, j) (energy/mass_weights.hpp): its mass is cell_volume * w_ij.
  double mass_weight(int i, int j) const { return energy::mass_weight(column_weight[i], j); }

  // Last node of the contiguous contact run from x = 0, and the sub-grid edge.
  void update_edge();
  // Friction: last node of the contiguous stick run from x = 0, -1 if none.
  int stick_edge_index() const;
  // Friction, sliding: the first and last node of the longest run of
  // sticking nodes in contact (the leftmost of equal runs); {-1, -1} if none.
  std::pair<int, int> stick_zone_indices() const;
  // Sliding (contact/sliding_edges.cpp): both ends of the contact run about
  // the punch's axis and their sub-grid edges.
  void update_sliding_edges();
  // Sliding: the punch's axis x_p(t) and the profile h(x_i - x_p(t)) for the
  // level at t (contact/sliding_edges.cpp).
  void place_punch(double t);
  // Sliding, for the energy budget: f_i^{n+1} - f_i^{n-1} at node i (the
  // profile now at t_{n+1}), dp = p^{n+1} - p^{n-1}; and x_p^{n+1} - x_p^{n-1}.
  double sliding_face_change(int i, double dp) const;
  double sliding_shift() const;
  // The punch's tangential displacement over the step n -> n+1, x_p^{n+1} - x_p^n
  // (0 unless it slides; within the step, x_punch holding level n+1).
  double sliding_step() const { return x_punch - punch.position(step * dt); }
  // P = -2 Int_0^X sigma_yy dx (plane) or F = -2 pi Int_0^a sigma_zz r dr (r-z),
  // with the geometry's nodal weights. Nodes i >= ia have never been reached:
  // their stress is zero (ia only grows).
  void update_load();
  // p_next: the penetration at t + dt, or an upper bound of it (impact).
  void grow_active_region(double t, double p_next);
};

} // namespace indentlab
