// Receding contact and impact in the plane (docs/impact.md;
// equations in docs/method.md section 6.2): a surface left free and
// stress-free behind outgoing waves, the contact loss under refinement, the
// cylinder's supersonic stage, rebound and the impact presets. The
// load-unload conditions at every step, the momentum balance and the energy
// budget are typed tests over both geometries and precisions
// (test_receding_contact.cpp, test_impact_balance.cpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "indentlab/error.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"

#include "support/convergence_order.hpp"
#include "support/cylinder_impact_scene.hpp"

using namespace indentlab;
using indentlab::testing::impact_scene;

namespace {

// The unload_wedge preset, smaller: the wedge is pressed to p = 0.02 at
// t = 0.5 and withdrawn to p = 0 at t = 1.0, then held there.
Scene unload_scene(SurfaceScheme scheme, ContactKind contact, double dx = 0.02) {
  Scene s = scene_from_preset("unload_wedge");
  s.scheme.surface = scheme;
  s.contact = contact;
  s.grid.dx = dx;
  s.scheme.threads = 1;
  return s;
}

} // namespace

// Unloaded to p = 0: the surface is left free (no node in contact, no load)
// and, with no load, the static state is the undeformed one, so the
// disturbance must travel away: near the punch (x, y <= 0.3) the surface
// displacement and the stress decay from t = 1 (p back at 0) to t = 1.5,
// the same at two grids. Measured: |v| 7.6e-3 -> 3.7e-3 (p_max 0.02),
// max |sigma_yy| 7.4-7.8e-3 -> 2.0-2.2e-3 (9e-2 loaded); d/50 and d/100
// agree to 2 % on |v|.
TEST(Unload, FreeStressFreeSurfaceBehindOutgoingWaves) {
  std::vector<double> v_end;
  for (double dx : {0.02, 0.01}) {
    SCOPED_TRACE(dx);
    Scene s = unload_scene(SurfaceScheme::Sbp, ContactKind::Smooth, dx);
    Simulation sim(s);
    const int n_near = static_cast<int>(std::lround(0.3 / dx));
    auto near_max = [&](FieldKind k) {
      std::vector<float> f;
      sim.compute_field(k, f);
      double m = 0;
      for (int j = 1; j <= n_near; ++j)
        for (int i = 0; i <= n_near; ++i)
          m = std::max(m, std::abs(static_cast<double>(f[static_cast<size_t>(j) * sim.nx() + i])));
      return m;
    };
    auto v_near = [&] {
      double m = 0;
      for (int i = 0; i <= n_near; ++i)
        m = std::max(m, std::abs(sim.surface().v[i]));
      return m;
    };
    double s_loaded = 0, v1 = 0, s1 = 0;
    while (!sim.finished()) {
      sim.step();
      if (std::abs(sim.time() - 0.5) < 0.5 * sim.dt()) s_loaded = near_max(FieldKind::SigmaYY);
      if (std::abs(sim.time() - 1.0) < 0.5 * sim.dt()) {
        v1 = v_near();
        s1 = near_max(FieldKind::SigmaYY);
      }
      if (sim.time() > 1.0) {
        ASSERT_LT(sim.edge_index(), 0) << "t " << sim.time();
        ASSERT_EQ(sim.load(), 0.0);
      }
    }
    const double v2 = v_near(), s2 = near_max(FieldKind::SigmaYY);
    EXPECT_LT(v2, 0.6 * v1);
    EXPECT_LT(v2, 0.25 * 0.02);
    EXPECT_LT(s2, 0.4 * s1);
    EXPECT_LT(s2, 0.05 * s_loaded);
    EXPECT_LT(near_max(FieldKind::SigmaXY), 0.05 * s_loaded);
    v_end.push_back(v2);
  }
  EXPECT_NEAR(v_end[1], v_end[0], 0.05 * v_end[0]);
}

// The contact loss of the energy budget (docs/impact.md: what the nodal
// constraint takes at pickups) falls under refinement (first order: measured
// 1.17 % of M V0^2/2 at d/50, 0.59 % at d/100 for this case by t = 0.5). The
// budget itself, in both geometries and precisions: contact/test_impact_balance.cpp.
TEST(Impact, ContactLossFallsUnderRefinement) {
  std::vector<double> loss;
  for (double dx : {0.02, 0.01}) {
    Scene s = impact_scene(SurfaceScheme::Sbp, ContactKind::Smooth, dx, 0.5);
    s.boundary.far = FarBoundary::Fixed;
    Simulation sim(s);
    while (!sim.finished())
      sim.step();
    const auto b = sim.energy_budget();
    loss.push_back(b.contact_loss / b.initial_kinetic);
  }
  EXPECT_LT(loss[1], 0.6 * loss[0]);
  EXPECT_LT(loss[1], 0.01);
}

// Supersonic stage of the cylinder impact (docs/method.md section 6.2): while
// dX0/dt >= c1 no wave can leave the contact region, the contact edge is the
// geometric one X0 = sqrt(p/b), and the stage ends at t* = V0/(4 b c1^2)
// (p ~ V0 t: a heavy punch, M = 10, slows down by 0.2 % by then). At two
// grids: the grid edge is the last node inside X0, the sub-grid edge is X0
// to 0.15 h (measured 0.086 h at both), and the surface outside is at rest to 5e-5 p up to 0.7 t*.
// The stage's end is seen at the step nearest t* (t* is a grid time here; the
// punch slowing by 0.2 % moves the end earlier by about 3e-4, under half a step):
// measured at t* to 1e-9 at both grids.
TEST(Impact, SupersonicStageOfTheCylinder) {
  const double b = 0.25, V0 = 0.1, t_star = V0 / (4 * b);
  for (double dx : {0.01, 0.005}) {
    SCOPED_TRACE(dx);
    Scene s = impact_scene(SurfaceScheme::Sbp, ContactKind::Smooth, dx, 0.15, 10.0, V0);
    s.grid.width = s.grid.depth = 1.0;
    s.boundary.far = FarBoundary::Fixed;
    Simulation sim(s);
    double t_end_stage = -1, sub_err = 0, v_out = 0;
    while (!sim.finished()) {
      sim.step();
      const double p = sim.penetration(), X0 = std::sqrt(p / b);
      const double dX0 = sim.punch_velocity() / (2 * std::sqrt(b * p));
      if (dX0 >= 1.0) {
        EXPECT_LE(sim.edge_grid(), X0 + 1e-12);
        EXPECT_GT(sim.edge_grid(), X0 - dx);
        if (sim.step_index() > 3) sub_err = std::max(sub_err, std::abs(sim.edge_subgrid() - X0));
      } else if (t_end_stage < 0) {
        t_end_stage = sim.time();
      }
      if (sim.time() <= 0.7 * t_star)
        for (int i = sim.edge_index() + 2; i < sim.nx(); ++i)
          v_out = std::max(v_out, std::abs(sim.surface().v[i]) / p);
    }
    std::printf(
        "dx %g: stage ends at t = %.9f (t* = %.9f), max |X_sub - X0| = %.2e h, surface outside %.2e p\n", dx,
        t_end_stage, t_star, sub_err / dx, v_out);
    EXPECT_NEAR(t_end_stage, t_star, 0.5 * sim.dt());
    EXPECT_LT(sub_err, 0.15 * dx);
    EXPECT_LT(v_out, 5e-5);
  }
}

// Rebound: the punch stops, comes back and leaves the surface with a speed
// below V0 (restitution < 1: the rest has left as waves). The summary's
// radiated fraction, 1 - K_sep / (M V0^2/2 + F p_sep) from the punch's speed
// at separation, against the energy bookkeeping of the solid at that step:
// what is left in it (elastic), what the layer absorbed and the contact loss,
// over the energy put in (Simulation::energy_budget, the discrete identity).
// Without a force the two are the same sum to round-off (measured 2e-15 and
// 5e-15 at d/25 and d/50). With a small force (F p_sep is then 1.2 % of the
// energy put in, and 1 - e^2 no longer the fraction) the summary's work F p_sep
// and the leapfrog's sum of F (p^{n+1} - p^{n-1})/2 differ by O(dt): measured
// 5.2e-5 and 2.6e-5, first order.
TEST(Impact, RadiatedFractionIsTheEnergyLeftInTheSolid) {
  const std::vector<double> h{0.04, 0.02};
  for (double F : {0.0, 0.0005}) {
    SCOPED_TRACE(F);
    std::vector<double> difference;
    for (double dx : h) {
      const Scene s = impact_scene(SurfaceScheme::Sbp, ContactKind::Smooth, dx, 1.5, 0.05, 0.1, F);
      const RunSummary r = run_scene(s, RunOptions{});
      ASSERT_TRUE(r.contact_time.has_value());
      ASSERT_TRUE(r.restitution.has_value());
      EXPECT_GT(*r.restitution, 0.0);
      EXPECT_LT(*r.restitution, 1.0);
      EXPECT_LT(std::abs(*r.energy_balance_error), 1e-12);
      EXPECT_GT(r.max_load, 0.0);
      EXPECT_GT(r.max_penetration, 0.0);
      Simulation sim(s);
      bool touched = false;
      std::optional<double> left_in_solid;
      while (!sim.finished() && !left_in_solid) {
        sim.step();
        if (sim.load() > 0)
          touched = true;
        else if (touched) {
          const Simulation::EnergyBudget b = sim.energy_budget();
          left_in_solid = (b.elastic + b.absorbed + b.contact_loss) / (b.initial_kinetic + b.force_work);
        }
      }
      ASSERT_TRUE(left_in_solid.has_value());
      std::printf("F %g, dx %g: radiated %.15f, left in the solid %.15f, 1 - e^2 %.15f\n", F, dx,
                  *r.energy_radiated_fraction, *left_in_solid, 1 - *r.restitution * *r.restitution);
      difference.push_back(std::abs(*r.energy_radiated_fraction - *left_in_solid));
    }
    if (F == 0.0) {
      for (double d : difference)
        EXPECT_LT(d, 1e-13);
    } else {
      EXPECT_LT(difference[0], 2 * 5.2e-5);
      EXPECT_TRUE(indentlab::testing::converges_at_order(1.0, 0.1, h, difference));
    }
  }
}

// The impact presets: they run to separation inside a domain that no
// reflection crosses (validation warns otherwise), with the energy balance
// at round-off and restitution below 1.
TEST(Impact, PresetsSeparateWithoutWarnings) {
  for (const char* name : {"impact_cylinder", "impact_wedge"}) {
    SCOPED_TRACE(name);
    Scene s = scene_from_preset(name);
    s.output.snapshot_interval = 0;
    EXPECT_TRUE(validate(s).empty());
    const RunSummary r = run_scene(s, RunOptions{});
    ASSERT_TRUE(r.contact_time.has_value());
    EXPECT_LT(*r.contact_time, s.time.t_end);
    EXPECT_GT(*r.restitution, 0.0);
    EXPECT_LT(*r.restitution, 1.0);
    EXPECT_LT(std::abs(*r.energy_balance_error), 1e-12);
    EXPECT_EQ(*r.energy_absorbed, 0.0); // fixed far boundaries, not reached
  }
}
