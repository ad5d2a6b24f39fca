#pragma once
/// @file simulation.hpp
/// The time stepper of docs/method.md section 3 (and the second-order closure of
/// section 4), on the half domain x >= 0 with the symmetry of section 3.3.
///
/// Grid: nodes x_i = i h (i = 0..nx-1), y_j = j h (j = 0..ny-1), j = 0 is the
/// surface, y points into the solid. Displacements u (along x) and v (along
/// y) in d. Surface arrays are indexed by i; field arrays are ny*nx, x
/// fastest (index j*nx + i).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "indentlab/field_kind.hpp"
#include "indentlab/scene.hpp"

namespace indentlab {

class SimulationTestAccess;

/// Surface state after a step (x >= 0, nx points).
struct SurfaceState {
  std::vector<double> sigma_yy; ///< contact stress sigma_yy(x_i, 0), in lam + 2 mu (0 where free)
  std::vector<double> v;        ///< v(x_i, 0) (d)
  std::vector<double> u;        ///< u(x_i, 0) (d)
  /// Friction contact (docs/friction.md): the shear traction sigma_xy(x_i, 0)
  /// the punch exerts, in lam + 2 mu (0 where free or in slip-free contact),
  /// at the time of sigma_yy; and 1 where the node sticks to the punch, 0
  /// where it slips or is free. Zero for the other contact laws.
  std::vector<double> sigma_xy;
  std::vector<char> stick;
};

/// One elastodynamic run. Not thread-safe: one thread steps it. Throws
/// InputError from the constructor if the scene does not validate, and
/// RunError from step() if the solution diverges (naming step and cell).
class Simulation {
public:
  explicit Simulation(const Scene& scene);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advance one time step (dt). Does nothing once steps() are done.
  void step();
  /// Advance up to n steps (fewer at the end of the run), calling on_step()
  /// (if given) after each with that step's time, surface(), edge, load and
  /// energy_budget() terms in place. The fields (compute_field, energy,
  /// set_state, and the budget's elastic energy) are those of the last step
  /// only when advance() returns. With the SBP closure the steps
  /// are computed time_block() at a time in one pass over the grid (temporal
  /// blocking, docs/engineering/performance.md), with the same results as step().
  void advance(int n, const std::function<void()>& on_step = {});
  /// Steps per pass of advance(): 0 chooses (default; choose_steps_per_pass
  /// in indentlab/pass_choice.hpp), 1 turns blocking off, T > 1 fixes it.
  void set_time_block(int steps_per_pass);
  /// The caller keeps the same cores busy while the solver runs (the GUI:
  /// its thread and a software renderer draw between the steps), so a
  /// threaded pass is blocked at any size (PassInputs::cores_shared). Off
  /// by default.
  void set_cores_shared(bool shared);
  /// Steps advance() computes per pass now (1: step by step), the one
  /// choice of path (indentlab/pass_choice.hpp): always 1 for the paper's
  /// closure (its surface solve is global along the surface) and impact;
  /// it may change as the active region grows.
  int time_block() const;
  bool finished() const;

  const Scene& scene() const;
  int nx() const;
  int ny() const;
  double h() const;
  double dt() const;
  int steps() const;      ///< steps of the whole run
  int step_index() const; ///< steps done
  double time() const;    ///< step_index() * dt

  /// x of node i (d): i h on the half domain, x_origin() + i h when sliding.
  double node_x(int i) const;
  /// x of node 0: 0, or -grid.width rounded to the grid when the punch slides.
  double x_origin() const;

  /// Contact edge on the grid: x of the last node in contact (d); -1 if none.
  /// Sliding: half the distance between the contact's end nodes.
  double edge_grid() const;
  /// Sub-grid contact edge from the gap fit gap^(2/3) ~ (x - X) (docs/method.md 4.5).
  /// Sliding: the contact's half-width (contact_right() - contact_left()) / 2; -1 if none.
  double edge_subgrid() const;
  int edge_index() const; ///< index of the last node in contact, -1 if none (sliding: the rightmost)
  /// The contact region [contact_left(), contact_right()] in x (d), from the
  /// sub-grid edges: not sliding, [-edge_subgrid(), edge_subgrid()]; sliding
  /// (docs/sliding.md), each end from the gaps beyond it, both at the punch's
  /// axis without contact.
  double contact_left() const;
  double contact_right() const;
  /// Friction contact: x of the last node of the stick zone around x = 0
  /// (the run of sticking nodes from the centre), in d; -1 if the centre
  /// does not stick (or another contact law).
  /// Not for a sliding punch, whose stick zone is not about x = 0 (-1 there
  /// while node 0 is out of contact): see stick_left(), stick_right().
  double stick_edge() const;
  /// Friction contact, any geometry and motion (docs/friction.md): x (d) of
  /// the first and the last node of the stick zone, the longest run of
  /// neighbouring nodes in contact that stick (the leftmost of equal runs);
  /// NaN when no node sticks. A sliding punch's stick zone is not centred on
  /// its axis, so both ends are given; the run file's /sliding/stick_left,
  /// stick_right of a sliding friction run hold them per stored step.
  double stick_left() const;
  double stick_right() const;
  /// The punch's axis x_p(t) = U t (d); 0 when it does not slide.
  double punch_position() const;
  /// The punch's horizontal speed U(t) (c1; constant U or the table's); 0 when it does not slide.
  double punch_speed() const;
  /// Load on the punch P = -2 Int_0^X sigma_yy dx, in (lam+2mu) d; axisymmetric:
  /// F = -2 pi Int_0^a sigma_zz r dr, in (lam+2mu) d^2.
  double load() const;
  double penetration() const; ///< p(t) (d), prescribed or (impact) the punch's state
  /// Punch velocity over the last step, (p^n - p^{n-1})/dt (c1); for an impact
  /// V0 before the first step.
  double punch_velocity() const;
  /// Impact: sum of P^n dt the punch has received (the loads of stress_time()
  /// before time()), in (lam+2mu) d^2/c1 (d^3/c1 axisymmetric); 0 otherwise.
  double punch_impulse() const;

  /// Discrete energy budget of the SBP closure, full domain (both halves),
  /// in (lam+2mu) d^2, or the whole solid in (lam+2mu) d^3 axisymmetric (docs/impact.md). The identity, exact
  /// to round-off:
  ///   elastic + absorbed + contact_loss + friction_loss = punch_work,
  /// and for an impact (the punch's own leapfrog energy)
  ///   elastic + absorbed + contact_loss + friction_loss + punch_kinetic = initial_kinetic + force_work.
  /// contact_loss >= 0 (smooth contact) is what the rigid nodal constraint takes
  /// when a node is picked up with a gap two levels before; it vanishes under
  /// refinement (measured in docs/impact.md).
  struct EnergyBudget {
    bool available = false;  ///< false for the paper's closure (no discrete energy identity)
    double elastic = 0;      ///< 2 energy(): leapfrog energy at the half step
    double absorbed = 0;     ///< taken by the damping layer
    double contact_loss = 0; ///< taken by the nodal contact constraint at pickups
    double punch_work = 0;   ///< sum P^n (p^{n+1} - p^{n-1}) / 2
    /// Friction contact: the work the shear takes from the solid,
    /// -sum R_t^n (u^{n+1} - u^{n-1}) / 2 over the contact nodes (R_t the
    /// tangential nodal force; the punch does not slide), the term of the identity.
    double friction_loss = 0;
    /// Friction contact: the Coulomb dissipation of the rule itself,
    /// sum mu R_n^n |u^{n+1} - u^n| over the slipping nodes (R_n the normal
    /// nodal force), >= 0 by construction; friction_loss tends to it under
    /// refinement (docs/friction.md).
    double friction_dissipation = 0;
    /// Sliding (docs/sliding.md): the part of punch_work done by the punch's
    /// horizontal motion (the sliding resistance's work); for a sliding
    /// impact it joins the input side: ... = initial_kinetic + force_work + sliding_work.
    double sliding_work = 0;
    double punch_kinetic = 0;   ///< impact: M V^2 / 2 at the half step
    double initial_kinetic = 0; ///< impact: M V0^2 / 2
    double force_work = 0;      ///< impact: work of motion.force
  };
  /// The budget at the current step (computes energy(): one operator application).
  /// Tracked for impacts and friction contact with the SBP closure (available = false otherwise).
  EnergyBudget energy_budget() const;
  const SurfaceState& surface() const;
  /// Time the contact stress of surface().sigma_yy refers to. The SBP closure
  /// obtains it as the nodal reaction of the leapfrog update from t - dt to t,
  /// i.e. the force at level t - dt; the paper's closure at t.
  double stress_time() const;
  /// Punch face f(x_i, t) at the current time on the nx surface nodes.
  std::vector<double> punch_face() const;
  /// Surface solves this step (paper scheme: edge iterations; sbp: 1).
  int surface_solves_last_step() const;

  /// Compute one derived field at the current time into out (ny*nx, x fastest).
  void compute_field(FieldKind kind, std::vector<float>& out) const;
  /// The same in double precision (the values before the cast to float).
  void compute_field(FieldKind kind, std::vector<double>& out) const;
  /// One derived field at node (i, j) (x = i h, y = j h), in double: the
  /// value compute_field() stores there; 0 outside the grid or the active region.
  double node_value(FieldKind kind, int i, int j) const;
  /// A node whose derived value is read at every step (a receiver's node).
  struct Probe {
    FieldKind kind = FieldKind::U;
    int i = 0, j = 0;
  };
  /// Nodes that node_value() gives exactly inside advance()'s on_step(),
  /// blocked or not: a blocked pass samples them at each level as soon as
  /// the rows they read are final (step/blocked.hpp). Other nodes read
  /// there give the last level's field (see advance()).
  void set_probes(std::vector<Probe> probes);
  /// Discrete energy at the half step (SBP closure: conserved exactly without
  /// forcing and with fixed far boundaries): 1/2 |(u^n - u^{n-1})/dt|_M^2 + 1/2 a(u^n, u^{n-1}).
  double energy() const;
  /// Active region in cells (columns, rows) updated this step.
  int active_columns() const;
  int active_rows() const;
  /// Cell updates done so far (both components of a node count as one).
  double cell_updates() const;

  struct Impl;

private:
  friend class SimulationTestAccess; // indentlab/testing/simulation_access.hpp
  std::unique_ptr<Impl> impl_;
};

} // namespace indentlab
