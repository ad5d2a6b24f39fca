// Lessons and units: the run events against exact
// and converged crossing times, the presets' lesson texts, the SI
// conversion's round trip and the material presets against their known
// elastic moduli.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "indentlab/analytic.hpp"
#include "indentlab/error.hpp"
#include "indentlab/events.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/units.hpp"
#include "support/hertz_impact_scene.hpp"
#include "support/stepped_run.hpp"

using namespace indentlab;

TEST(Events, CrossingsOfAUniformlyAcceleratedEdge) {
  // X = t^2 / 2: speed t. A centred least-squares slope of a quadratic is
  // its derivative at the centre, so the crossings are at t = cR, c2, c1.
  const double kappa = 0.3, dt = 0.001;
  std::vector<double> t, X;
  for (int k = 1; k <= 1200; ++k) {
    t.push_back(k * dt);
    X.push_back(0.5 * t.back() * t.back());
  }
  const auto ev = edge_speed_events(t, X, kappa);
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[0].kind, EventKind::EdgeCrossesRayleigh);
  EXPECT_NEAR(ev[0].t, analytic::rayleigh_speed(kappa), 1e-9);
  EXPECT_NEAR(ev[1].t, std::sqrt(kappa), 1e-9);
  EXPECT_NEAR(ev[2].t, 1.0, 1e-9);
  // A prefix of the run (what a live view has) gives the same events once
  // the smoothing window is complete.
  const std::vector<double> tp(t.begin(), t.begin() + 700), Xp(X.begin(), X.begin() + 700);
  const auto live = edge_speed_events(tp, Xp, kappa);
  ASSERT_EQ(live.size(), 2u);
  EXPECT_EQ(live[0].t, ev[0].t);
  EXPECT_EQ(live[1].t, ev[1].t);
}

TEST(Events, Fig6EdgePassesRayleighThenShearNotDilatational) {
  // The events of Fig. 6 at the preset's grid d/100: the edge passes cR,
  // then c2, and stays below c1 up to t = 1. When it passes cR is checked
  // in validation/test_fig6_crossing.cpp (both closures converging at six
  // grids to one limit, and that limit against a boundary-integral reference).
  Scene s = scene_from_preset("fig6");
  s.grid.dx = 0.01;
  s.scheme.threads = 1;
  s.output.snapshot_interval = 0;
  Simulation sim(s);
  std::vector<double> t, X;
  while (!sim.finished()) {
    sim.step();
    t.push_back(sim.time());
    X.push_back(sim.edge_subgrid());
  }
  const auto ev = run_events(s, t, X);
  ASSERT_GE(ev.size(), 2u);
  EXPECT_EQ(ev[0].kind, EventKind::EdgeCrossesRayleigh);
  EXPECT_EQ(ev[1].kind, EventKind::EdgeCrossesShear);
  EXPECT_LT(ev[0].t, ev[1].t);
  for (const auto& e : ev)
    EXPECT_NE(e.kind, EventKind::EdgeCrossesDilatational);
}

TEST(Events, WavesReachTheDampingLayer) {
  Scene s = scene_from_preset("fig2");
  s.grid.dx = 0.02;
  EXPECT_TRUE(boundary_events(s).empty()); // the presets keep it out of reach
  s.time.t_end = 3.0;
  const auto ev = boundary_events(s);
  ASSERT_EQ(ev.size(), 2u);
  const double reach = 2.0 - 30 * 0.02;
  EXPECT_DOUBLE_EQ(ev[0].t, reach);
  EXPECT_DOUBLE_EQ(ev[1].t, reach / std::sqrt(0.3));
  s.boundary.far = FarBoundary::Fixed;
  EXPECT_TRUE(boundary_events(s).empty());
}

namespace {

/// A run stepped here (not through the runner): its edge and punch history
/// as the GUI receives them, and the load history the events must follow.
using indentlab::testing::step_through;
using indentlab::testing::SteppedRun;

const Event* find(const std::vector<Event>& ev, EventKind kind) {
  for (const Event& e : ev)
    if (e.kind == kind) return &e;
  return nullptr;
}

} // namespace

TEST(Events, ContactEventsFollowTheRecordedLoad) {
  // The cylinder impact (d/50): contact from the first step, the edge slowing
  // from supersonic through c2 and cR, separation at the first step whose
  // load is zero (the summary's contact_time), the maximum approach where
  // the punch's recorded p peaks, the maximum force at the recorded maximum.
  Scene s = scene_from_preset("impact_cylinder");
  s.grid.dx = 0.02;
  s.scheme.threads = 1;
  s.output.snapshot_interval = 0;
  const SteppedRun r = step_through(s);
  const auto ev = run_events(s, r.t, r.X, &r.punch);
  const auto& P = r.punch.P;
  std::size_t first = 0;
  while (first < P.size() && !(P[first] > 0))
    ++first;
  ASSERT_LT(first, P.size());
  std::size_t sep = first;
  while (sep < P.size() && P[sep] > 0)
    ++sep;
  ASSERT_LT(sep, P.size()) << "the punch separates before t_end";
  const Event* start = find(ev, EventKind::ContactStart);
  const Event* apart = find(ev, EventKind::Separation);
  const Event* fmax = find(ev, EventKind::MaximumForce);
  const Event* pmax = find(ev, EventKind::MaximumApproach);
  ASSERT_TRUE(start && apart && fmax && pmax);
  EXPECT_EQ(fmax->label.rfind("max force P = ", 0), 0u) << fmax->label;
  EXPECT_EQ(start->t, r.punch.t_P[first]);
  EXPECT_EQ(apart->t, r.punch.t_P[sep]);
  const auto kmax =
      static_cast<std::size_t>(std::max_element(P.begin() + first, P.begin() + sep) - P.begin());
  EXPECT_EQ(fmax->t, r.punch.t_P[kmax]);
  const auto& p = r.punch.p;
  const auto kp = static_cast<std::size_t>(std::max_element(p.begin(), p.end()) - p.begin());
  EXPECT_NEAR(pmax->t, r.punch.t[kp], 0.5 * s.dt()); // the parabola's vertex, within half a step
  // The runner reports the same separation as its contact_time.
  const RunSummary sum = run_scene(s, {});
  ASSERT_TRUE(sum.contact_time.has_value());
  EXPECT_NEAR(apart->t, *sum.contact_time, 1e-12);
  ASSERT_NE(find(sum.events, EventKind::Separation), nullptr);
  EXPECT_NEAR(find(sum.events, EventKind::Separation)->t, apart->t, 1e-12);
  // The edge slows through c1 near t* = V0 / (4 b) = 0.1, where the
  // geometric edge sqrt(p / b) (p = V0 t) would reach c1 (docs/impact.md:
  // the punch has slowed by 10 % by then), and through c2 and cR before the
  // edge turns sub-Rayleigh at about t = 0.2.
  const Event* c1 = find(ev, EventKind::EdgeSlowsBelowDilatational);
  const Event* c2 = find(ev, EventKind::EdgeSlowsBelowShear);
  const Event* cR = find(ev, EventKind::EdgeSlowsBelowRayleigh);
  ASSERT_TRUE(c1 && c2 && cR);
  EXPECT_NEAR(c1->t, s.motion.V0 / (4 * s.punch.b), 0.015);
  EXPECT_LT(c1->t, c2->t);
  EXPECT_LT(c2->t, cR->t);
  EXPECT_EQ(find(ev, EventKind::EdgeCrossesRayleigh), nullptr); // no upward crossing in an impact
  // A prefix of the history (a live view) gives the events up to its time.
  const std::size_t half = sep - 5;
  ContactHistory prefix{{r.t.begin(), r.t.begin() + static_cast<long>(half)},
                        {p.begin(), p.begin() + static_cast<long>(half)},
                        {r.punch.t_P.begin(), r.punch.t_P.begin() + static_cast<long>(half)},
                        {P.begin(), P.begin() + static_cast<long>(half)}};
  const auto live = contact_events(s, prefix);
  EXPECT_EQ(find(live, EventKind::Separation), nullptr);
  EXPECT_EQ(find(live, EventKind::MaximumForce), nullptr); // known when the contact ends
  ASSERT_NE(find(live, EventKind::MaximumApproach), nullptr);
  EXPECT_EQ(find(live, EventKind::MaximumApproach)->t, pmax->t);
}

TEST(Events, HertzImpactEventsAgainstHertz) {
  // A paraboloid striking the half-space (r-z, smooth, Hertz's a_max = 8
  // cells; tests/support/hertz_impact_scene.hpp). Hertz's quasi-static theory: the
  // approach and the force peak at t_c / 2 and the contact ends at t_c; the
  // dynamic run departs from it to first order in eps = a_max / (c1 t_c)
  // (the energy the waves take: docs/axisymmetric.md). At eps = 0.02 the
  // contact time is +0.88 % off Hertz (measured, docs/axisymmetric.md).
  // Measured (8 cells): separation +2.00 %, +0.875 % (docs: +2.0 %, +0.88 %);
  // maximum approach -4.20 %, -2.32 % of t_c / 2; maximum force -15.0 %,
  // -7.5 % (the force peaks first: the radiation damping pushes back while
  // the punch still moves in). The grid's share is 0.2-0.26 % of each figure
  // (docs/axisymmetric.md, 8 against 16 cells).
  const double eps_values[] = {0.04, 0.02}, separation_dev[] = {0.020, 0.0088};
  double approach_dev[2] = {0, 0}, force_dev[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    const double eps = eps_values[i];
    auto c = indentlab::testing::hertz_case(eps, 8);
    const SteppedRun r = step_through(c.scene);
    const auto ev = run_events(c.scene, r.t, r.X, &r.punch);
    const Event* apart = find(ev, EventKind::Separation);
    const Event* pmax = find(ev, EventKind::MaximumApproach);
    const Event* fmax = find(ev, EventKind::MaximumForce);
    ASSERT_TRUE(apart && pmax && fmax) << eps;
    // The r-z load is the total force F (the plane one's label says P).
    EXPECT_EQ(fmax->label.rfind("max force F = ", 0), 0u) << fmax->label;
    const double tc = c.hertz.t_c;
    std::printf(
        "eps %.3f: separation %.5f (t_c %.5f, %+.3f %%), max approach %.5f (t_c/2 %+.3f %%), max force "
        "%.5f (%+.3f %%)\n",
        eps, apart->t, tc, 100 * (apart->t / tc - 1), pmax->t, 100 * (pmax->t / (0.5 * tc) - 1), fmax->t,
        100 * (fmax->t / (0.5 * tc) - 1));
    EXPECT_NEAR(apart->t / tc - 1, separation_dev[i], 0.003) << eps;
    approach_dev[i] = pmax->t / (0.5 * tc) - 1;
    force_dev[i] = fmax->t / (0.5 * tc) - 1;
    EXPECT_LT(approach_dev[i], 0) << eps;
    EXPECT_LE(fmax->t, pmax->t) << eps;
  }
  // Towards Hertz's t_c / 2 at first order in eps: halving eps halves the
  // departure (measured ratios 0.55 and 0.50).
  EXPECT_NEAR(approach_dev[1] / approach_dev[0], 0.5, 0.15);
  EXPECT_NEAR(force_dev[1] / force_dev[0], 0.5, 0.15);
}

TEST(Units, RoundTripOfEveryQuantity) {
  const Quantity all[] = {Quantity::Dimensionless, Quantity::Length,       Quantity::Time,
                          Quantity::Velocity,      Quantity::Acceleration, Quantity::Stress,
                          Quantity::LoadPerLength, Quantity::Force};
  for (const auto& m : materials())
    for (double d : {1e-3, 0.01, 2.5})
      for (Quantity q : all)
        for (double v : {-0.3, 1e-7, 0.18839, 42.0}) {
          const UnitScale u(m, d);
          EXPECT_NEAR(u.from_si(q, u.to_si(q, v)), v, 1e-15 * std::abs(v)) << m.name;
        }
}

TEST(Units, ScalesFromTheMaterial) {
  const UnitScale steel(material("steel"), 0.01);
  EXPECT_DOUBLE_EQ(steel.to_si(Quantity::Time, 1.0), 0.01 / 5900.0); // d / c1
  EXPECT_DOUBLE_EQ(steel.to_si(Quantity::Velocity, 0.0273861), 0.0273861 * 5900.0);
  EXPECT_DOUBLE_EQ(steel.to_si(Quantity::Stress, 1.0), 7800.0 * 5900.0 * 5900.0);
  EXPECT_DOUBLE_EQ(steel.to_si(Quantity::Length, 0.5), 0.005);
  // Load per length (lam + 2 mu) d in N/m (plane), total force (lam + 2 mu) d^2 in N (r-z).
  EXPECT_DOUBLE_EQ(steel.to_si(Quantity::LoadPerLength, 1.0), 7800.0 * 5900.0 * 5900.0 * 0.01);
  EXPECT_DOUBLE_EQ(steel.to_si(Quantity::Force, 1.0), 7800.0 * 5900.0 * 5900.0 * 0.01 * 0.01);
  EXPECT_EQ(format_si(2.7152e7, Quantity::Force), "27.2 MN");
  EXPECT_EQ(format_si(steel.to_si(Quantity::Time, 1.0), Quantity::Time), "1.69 \xC2\xB5s");
  EXPECT_EQ(format_si(2.7152e11, Quantity::Stress), "272 GPa");
  EXPECT_EQ(format_si(999.7, Quantity::Length), "1 km");
  EXPECT_EQ(format_si(0.0, Quantity::Length), "0 m");
  EXPECT_EQ(field_quantity(FieldKind::SigmaYY), Quantity::Stress);
  EXPECT_EQ(field_quantity(FieldKind::Speed), Quantity::Velocity);
}

TEST(Units, MaterialsHaveTheirKnownModuli) {
  // Young's modulus and Poisson's ratio from c1, c2, rho, against handbook
  // values of the same materials (an independent check of the table).
  struct Known {
    const char* name;
    double E_lo, E_hi, nu_lo, nu_hi;
  };
  const Known known[] = {{"steel", 190e9, 220e9, 0.27, 0.31},
                         {"aluminium", 65e9, 75e9, 0.32, 0.36},
                         {"glass", 55e9, 70e9, 0.18, 0.26},
                         {"pmma", 3e9, 6e9, 0.33, 0.40},
                         {"rubber", 1e6, 1e7, 0.49, 0.5}};
  for (const auto& k : known) {
    const MaterialData& m = material(k.name);
    const double mu = m.rho * m.c2 * m.c2, lam = m.rho * m.c1 * m.c1 - 2 * mu;
    const double E = mu * (3 * lam + 2 * mu) / (lam + mu);
    EXPECT_GT(E, k.E_lo) << k.name;
    EXPECT_LT(E, k.E_hi) << k.name;
    EXPECT_GT(m.poisson(), k.nu_lo) << k.name;
    EXPECT_LT(m.poisson(), k.nu_hi) << k.name;
    EXPECT_GT(m.kappa(), 0.0);
    EXPECT_LE(m.kappa(), 0.5) << k.name; // a valid material.kappa
    EXPECT_FALSE(m.source.empty());
  }
  EXPECT_THROW(material("unobtainium"), InputError);
}

TEST(Units, SceneKeyIsValidated) {
  Scene s = scene_from_preset("fig2");
  apply_set(s, "units.material=steel");
  apply_set(s, "units.d=0.005");
  auto w = validate(s);
  bool warned = false;
  for (const auto& m : w)
    warned = warned || m.find("units.material") != std::string::npos;
  EXPECT_TRUE(warned) << "kappa 0.3 differs from steel's";
  apply_set(s, "material.kappa=" + std::to_string(material("steel").kappa()));
  w = validate(s);
  for (const auto& m : w)
    EXPECT_EQ(m.find("units.material"), std::string::npos) << m;
  apply_set(s, "units.material=cheese");
  try {
    validate(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "units.material");
  }
  apply_set(s, "units.material=steel");
  apply_set(s, "units.d=0");
  EXPECT_THROW(validate(s), InputError);
}
TEST(Lessons, EveryPresetCarriesALesson) {
  for (const auto& name : preset_names()) {
    const Scene s = scene_from_preset(name);
    EXPECT_GT(s.lesson.size(), 80u) << name;
    // The number to compare with is in the text.
    EXPECT_NE(s.lesson.find("0."), std::string::npos) << name;
  }
}
