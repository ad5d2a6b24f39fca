#pragma once
/// @file simulation_access.hpp
/// Test-only access to a Simulation: start from a given state, apply the
/// operator, switch the contact off, read the mass weights. For the tests of
/// the operator, the energy and the divergence check; programs do not use it.
///
/// Arrays are ny*nx, x fastest (index j*nx + i), in double, in the units of
/// simulation.hpp (displacements in d).

#include <functional>
#include <vector>

#include "indentlab/path_selector.hpp"
#include "indentlab/simulation.hpp"

namespace indentlab {

class SimulationTestAccess {
public:
  /// Set the two time levels of u and v to start from a given state instead
  /// of rest (the active region becomes the whole grid).
  static void set_state(Simulation& sim, const std::vector<double>& u_now, const std::vector<double>& v_now,
                        const std::vector<double>& u_prev, const std::vector<double>& v_prev);
  /// The acceleration operator L (without dt^2) applied to (u, v), free
  /// surface, no damping, into Lu, Lv (resized); the run's state is untouched.
  static void apply(const Simulation& sim, const std::vector<double>& u, const std::vector<double>& v,
                    std::vector<double>& Lu, std::vector<double>& Lv);
  /// A free surface everywhere (no punch), for energy checks.
  static void disable_contact(Simulation& sim);
  /// Mass weights of the SBP inner product (energy/mass_weights.hpp): plane
  /// 1/2 on row 0 and 1/2 on column 0 (1/4 at the corner), r-z rho_i / h
  /// times 1/2 on row 0.
  static std::vector<double> mass_weights(const Simulation& sim);
  /// Columns per tile of the blocked pass (step/blocked.hpp), 0 to choose
  /// (indentlab/pass_choice.hpp, pass_tiles): for the equality tests of the
  /// tiling and the benchmarks.
  static void set_tile_columns(Simulation& sim, int columns);
  /// Column tiles of the last blocked pass (0 before any).
  static int last_pass_tiles(const Simulation& sim);
  /// Columns the tiles' edges of the last blocked pass leaned a level
  /// (indentlab/pass_choice.hpp, cut_tiles: a cache line or 1; 0 before any).
  static int last_pass_lean(const Simulation& sim);
  /// Threads that swept the last blocked pass (1 when it ran serially; 0 before any).
  static int last_pass_threads(const Simulation& sim);
  /// Replaces the measured choice of path (indentlab/path_selector.hpp) by a
  /// new one with these settings (tests: small windows switch often).
  static void set_path_selector(Simulation& sim, const PathSelector::Settings& settings);
  /// Measuring windows the path selector has finished.
  static long long path_windows(const Simulation& sim);
  /// The clock the path selector's windows are timed by, in seconds (empty:
  /// steady_clock): tests that charge time to chosen moments.
  static void set_path_clock(Simulation& sim, std::function<double()> seconds);
  /// Cell updates a second of the path's last finished window (0: none yet).
  static double path_rate(const Simulation& sim, PathSelector::Path path);
};

} // namespace indentlab
