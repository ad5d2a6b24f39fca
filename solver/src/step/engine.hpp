#pragma once
/// @file engine.hpp
/// The engine of one run: the state of one precision and geometry, and the
/// parts of a step (docs/method.md sections 3 and 4). Internal header.
///
/// Dimensionless form (section 2, c1 = 1, rho = 1, lam + 2 mu = 1):
///   u_tt = u_xx + kappa u_yy + (1 - kappa) v_xy
///   v_tt = kappa v_xx + v_yy + (1 - kappa) u_xy
/// Leapfrog: w^{n+1} = 2 w^n - w^{n-1} + dt^2 L w^n, written in place over
/// w^{n-1}. With a damping layer (coefficient g, units 1/time) the update is
/// w^{n+1} = (2 w^n - (1 - g dt/2) w^{n-1} + dt^2 L w^n) / (1 + g dt/2).
///
/// Storage: the four levels in grid/field_levels.hpp (its layout: one array
/// per component and level, padded 64-byte aligned rows with ghost columns).
///
/// The member functions are defined by idea, one file each, and instantiated
/// in step/engine_plane.cpp, step/engine_axisym.cpp and step/engine_full_plane.cpp:
///   step/engine_setup.hpp      construction (storage, geometry coefficients)
///   step/advance.hpp           one step, and the row sweep of a step
///   step/blocked.hpp           temporal blocking (several steps per pass)
///   step/state_access.hpp      set_state, apply, energy
///   step/divergence_check.hpp  the divergence check
///   damping/layer.hpp          the damping layer's coefficients (a builder)
///   geometry/rows.hpp          ghosts and the geometry's row kernels
///   closure/sbp_surface.hpp    the SBP surface row
///   closure/paper.hpp          the paper's closure and its edge iteration
///   contact/nodal.hpp          nodal contact (with impact)
///   contact/friction_node.hpp  Coulomb friction at a contact node
///   energy/budget.hpp          the energy budget
///   energy/block_budget.hpp    the energy budget of a blocked pass
///   contact/block_contact.hpp  the contact state of each level of a blocked pass
///   fields/node_value.hpp      derived fields (one node)
///   fields/field_sweep.hpp     derived fields (the whole grid, row by row)

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "damping/layer.hpp"
#include "energy/budget_cells.hpp"
#include "geometry/axisym.hpp"
#include "geometry/full_plane.hpp"
#include "geometry/plane.hpp"
#include "grid/field_levels.hpp"
#include "grid/zero_array.hpp"
#include "indentlab/pass_choice.hpp"
#include "step/engine_base.hpp"
#include "step/tile_progress.hpp"

namespace indentlab {

template <typename Real, typename Geometry> class Engine final : public Simulation::Impl {
public:
  explicit Engine(const Scene& s);

  void advance() override;
  void advance_step(); // one step, as advance() without its timing
  void advance_many(int n, const std::function<void()>& on_step) override;
  int block_length() const override;
  void set_state(const std::vector<double>& un, const std::vector<double>& vn, const std::vector<double>& up,
                 const std::vector<double>& vp) override;
  void apply(const std::vector<double>& un, const std::vector<double>& vn, std::vector<double>& Lu,
             std::vector<double>& Lv) const override;
  double energy() const override;
  double node_value(FieldKind kind, int i, int j) const override;
  void field(FieldKind kind, std::vector<float>& out) const override;
  // Interior nodes 1 <= i < i_end of row j of field() (fields/field_sweep.hpp).
  void interior_row(FieldKind kind, int j, int i_end, float* row) const;

private:
  template <typename T> using ZeroArray = grid::ZeroArray<T>;
  // One pass of temporal blocking (step/blocked.hpp): T levels, the active
  // region and penetration of each, the arrays each level reads and writes,
  // and the column tiles.
  struct BlockPlan {
    int T = 0, step0 = 0;
    std::vector<int> ia_k, ja_k;
    std::vector<double> p_k;
    // The punch's tangential place x_p of each level and its displacement
    // over the level's step, x_p^k - x_p^(k-1) (contact/block_contact.hpp).
    std::vector<double> x_k, shift_k;
    Real* A[2] = {nullptr, nullptr};
    Real* B[2] = {nullptr, nullptr};
    Real C2 = 0, cu_y = 0, cxy = 0;
    int bottom = 0, ia_max = 0, ja_max = 0, waves = 0;
    // The wave after which probe p of level k is sampled ([k - 1][p]), and
    // whether any is sampled after wave w.
    std::vector<int> probe_wave;
    std::vector<char> wave_samples;
    // The tiles (indentlab/pass_choice.hpp, cut_tiles): their left edges at
    // level 1 (edge[0] = 0, edge[tiles] = the active width of level 1), the
    // columns they lean a level, and the waves each has finished.
    int tiles = 1, lean = 1;
    // Each tile's right neighbour is swept by another thread.
    bool remote_neighbour = false;
    std::vector<int> edge;
    std::unique_ptr<TileProgress[]> progress;
    void columns_of(int m, int k, int* i0, int* i1) const;
  };

  grid::FieldLevels<Real> levels;                // u and v at levels n and n-1
  std::vector<double> level_u, level_v, level_s; // surface u, v, sigma_yy of each level of a block
  std::vector<char> level_c;                     // in_contact of each level of a block
  // Friction and the energy budget in a block (contact/block_contact.hpp):
  // each level's shear and stick state, nodal reactions, and the sliding
  // punch's profile ([level - 1][node]).
  std::vector<double> level_xy, level_react_u, level_react_v, level_profile;
  std::vector<char> level_stick;
  // The energy budget in a block (energy/block_budget.hpp): the level k - 2
  // that level k overwrites, at the cells the budget reads ([level - 1][cell]).
  std::vector<Real> level_old_u, level_old_v;
  std::vector<double> u_frozen;
  // Impact and energy budget: candidate contact nodes, half-domain nodal
  // reactions of this step, and the levels n-1 the sweep overwrites.
  std::vector<double> cand_s, cand_c, react_v, react_u;
  std::vector<double> old_surface_u, old_surface_v, old_layer;
  // The scene's damping layer (none() with fixed far boundaries), and none()
  // for the operator alone (apply, energy).
  damping::Layer<Real> damping, undamped;
  // The geometry's per-column data (geometry/plane.hpp, geometry/axisym.hpp).
  typename Geometry::template Columns<Real> columns;

  void fill_symmetry_ghosts();
  void geometry_row(const Real* pu, const Real* pv, Real* qu, Real* qv, const Real* keep, const Real* scale,
                    int i0, int i1, Real C2, Real cu_y, Real cxy) const;
  // A member template (G is always Geometry), as are the paper closure's
  // three below: an explicit instantiation of the class instantiates its
  // member functions, and clang 14 does so even where their constraints fail;
  // member templates are only instantiated where a step calls them.
  template <typename G = Geometry>
  requires(G::rows_per_sweep == 2) void geometry_row_pair(const Real* pu, const Real* pv, Real* qu, Real* qv,
                                                          int i0, int i1, Real C2, Real cu_y) const;
  void advance_rows(int j0, int j1);
  void finish_step(double p_next, bool check_field);
  void sweep_rows(const Real* pu, const Real* pv, Real* qu, Real* qv, int j0, int j1, int i_end,
                  const damping::Layer<Real>& d) const;
  void mirror_ghosts(Real* pu, Real* pv, int rows) const;
  void operator_sweep(ZeroArray<Real>& pu, ZeroArray<Real>& pv, ZeroArray<Real>& qu,
                      ZeroArray<Real>& qv) const;

  PassInputs pass_inputs() const;
  void advance_block(int T, const std::function<void()>& on_step);
  void block_plan_tiles(BlockPlan& b, int tiles);
  void block_finish_surface(const BlockPlan& b, int k, int m);
  void block_sweep_tile(const BlockPlan& b, int m, bool team);
  void block_fetch_seam(const BlockPlan& b, int m, int w) const;
  /// Hands the T levels over as advance() would, calling on_step after each;
  /// the seconds spent in on_step when the path is measured (else 0).
  double block_hand_over(const BlockPlan& b, const std::function<void()>& on_step);
  void block_plan_probes(BlockPlan& b) const;
  void block_sample_probes(const BlockPlan& b, int w);

  void surface_row_sbp(const Real* pu, const Real* pv, Real* qu, Real* qv, int i0, int i1,
                       const damping::Layer<Real>& d) const;

  // The punch at the level a contact is solved for: its profile h(x_i - x_p)
  // (nx values), its tangential place x_p and displacement over the step.
  struct PunchLevel {
    const double* profile = nullptr;
    double x_punch = 0, shift = 0;
  };
  double contact_nodal(double p_in);
  void contact_columns(double p, const PunchLevel& at, int i0, int i1, Real* u0, Real* v0, const Real* u_old);
  void friction_node(int i, Real& u0, double u_now, double normal_gap, double punch_shift);
  void check_impact_domain(double p_bound, double t_new) const;

  void save_old_levels();
  template <typename Fn> void for_layer_cells(Fn&& fn) const;
  // The budget's terms of one step from the levels n-1, n, n+1 that Levels
  // reads (energy/budget.hpp: step by step; energy/block_budget.hpp: a pass).
  template <typename Levels> void account_energy(double p_next, const Levels& at);
  template <typename Levels> void account_friction(int i, const Levels& at);
  struct StepLevels;
  struct BlockLevels;
  // The blocked pass's part of the budget (energy/block_budget.hpp).
  energy::BudgetCells budget_cells() const;
  void block_plan_budget(const BlockPlan& b);
  void block_keep_old(int k, int r, int c0, int i1, const Real* qu, const Real* qv);
  void block_account_energy(const BlockPlan& b, int k);
  // Each level's contact state in a pass (contact/block_contact.hpp).
  void block_plan_contact(BlockPlan& b);
  PunchLevel block_punch_level(const BlockPlan& b, int k) const;
  void block_keep_contact(int k, int i0, int i1);
  void block_restore_contact(const BlockPlan& b, int k);

  // The paper's closure: converged when a Gauss-Seidel sweep changes nothing
  // above a few units of round-off.
  static constexpr double kGaussSeidelTolerance = 8.0 * std::numeric_limits<Real>::epsilon();
  // Compiled for the plane only (Geometry::paper_closure).
  template <typename G = Geometry>
  requires G::paper_closure void solve_surface_paper(int i0, double p, bool adhesive);
  template <typename G = Geometry>
  requires G::paper_closure double paper_stress(int i) const;
  template <typename G = Geometry>
  requires G::paper_closure void contact_paper(double p);

  bool field_check_due(int s) const;
  void check_finite(bool check_field) const;
};

// Instantiated once each, in step/engine_plane.cpp and step/engine_axisym.cpp.
extern template class Engine<double, PlaneGeometry>;
extern template class Engine<float, PlaneGeometry>;
extern template class Engine<double, AxisymGeometry>;
extern template class Engine<float, AxisymGeometry>;
extern template class Engine<double, FullPlaneGeometry>;
extern template class Engine<float, FullPlaneGeometry>;

} // namespace indentlab
