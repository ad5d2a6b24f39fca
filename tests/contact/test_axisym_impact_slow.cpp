/// @file test_axisym_impact_slow.cpp
/// Hertz's impact theory (docs/method.md section 6.3) against the dynamic
/// solution of a paraboloid with mass striking the half-space in (r, z), and
/// the deviation accounted for by the waves radiated (Hunter's estimate,
/// analytic_axisym.hpp), docs/axisymmetric.md.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "indentlab/runner.hpp"
#include "support/axisym_impact_case.hpp"
#include "support/convergence_order.hpp"

using namespace indentlab;
using namespace indentlab::testing;

// The quasi-static parameter eps = a_max / (c1 t_c). Hertz's theory is the
// limit eps -> 0; to first order in eps the solid takes no other correction
// than the energy the waves carry away (the half-space's point-force
// compliance has no real term of first order in frequency), and half of it
// has left by the maximum approach (F'^2 is symmetric about t_c/2), so
//   delta_max = delta_H (1 - lambda/2)^(2/5),  F_max = F_H (1 - lambda/2)^(3/5),
// lambda the radiated fraction, Hunter's lambda_H = C eps (C = 11.197).
// Measured (kappa 0.3, smooth, a_max = 8 cells; deviation = sim/Hertz - 1):
//   eps    delta     F        t_c      lambda   lambda/eps
//   0.02   -4.745 %  -6.382 %  +0.875 %  0.1957   9.78
//   0.01   -2.568 %  -3.543 %  +0.313 %  0.1045  10.45
//   0.005  -1.464 %  -1.886 %  +0.031 %  0.0541  10.82
// and at 16 cells, eps 0.02: -4.481 %, -6.147 %, +1.063 %, 0.1954 (the grid
// moves each figure by 0.19-0.26 % of its reference: the tolerances below).
TEST(AxisymImpactSlow, HertzQuasiStaticLimit) {
  // Grid: eps = 0.02 at 8 and 16 cells.
  const Measured c8 = run_to_separation(hertz_case(0.02, 8));
  const Measured c16 = run_to_separation(hertz_case(0.02, 16));
  const HertzCase h02 = hertz_case(0.02, 8);
  auto dev = [](const Measured& m, const HertzCase& c) {
    return Measured{m.delta / c.hertz.delta_max - 1, m.F / c.hertz.F_max - 1, m.tc / c.hertz.t_c - 1,
                    m.radiated};
  };
  const Measured d8 = dev(c8, h02), d16 = dev(c16, h02);
  std::printf(
      "eps 0.02: 8 cells delta %+.3f %% F %+.3f %% t_c %+.3f %% lambda %.4f; 16 cells %+.3f %% %+.3f %% "
      "%+.3f %% %.4f\n",
      100 * d8.delta, 100 * d8.F, 100 * d8.tc, d8.radiated, 100 * d16.delta, 100 * d16.F, 100 * d16.tc,
      d16.radiated);
  EXPECT_LT(std::abs(d8.delta - d16.delta), 0.004);
  EXPECT_LT(std::abs(d8.F - d16.F), 0.004);
  EXPECT_LT(std::abs(d8.tc - d16.tc), 0.004);
  EXPECT_LT(std::abs(d8.radiated / d16.radiated - 1), 0.005);

  // The quasi-static limit at 8 cells.
  double ratio[2] = {0, 0};
  int k = 0;
  for (double eps : {0.01, 0.005}) {
    const HertzCase c = hertz_case(eps, 8);
    const Measured d = dev(run_to_separation(c), c);
    const double lambda_h = analytic::hertz_impact_radiated_fraction(kKappa, c.R, c.m, c.V0);
    const double delta_model = std::pow(1 - 0.5 * lambda_h, 0.4) - 1,
                 F_model = std::pow(1 - 0.5 * lambda_h, 0.6) - 1;
    std::printf("eps %.3f: delta %+.3f %% (radiation model %+.3f %%), F %+.3f %% (%+.3f %%), t_c %+.3f %%, "
                "lambda %.4f (Hunter %.4f)\n",
                eps, 100 * d.delta, 100 * delta_model, 100 * d.F, 100 * F_model, 100 * d.tc, d.radiated,
                lambda_h);
    // Wave radiation accounts for the deviation to the grid's share and O(eps^2).
    EXPECT_NEAR(d.delta, delta_model, 0.005);
    EXPECT_NEAR(d.F, F_model, 0.005);
    EXPECT_LT(std::abs(d.tc), 0.006);
    if (eps == 0.005) { // within 2 % of Hertz
      EXPECT_LT(std::abs(d.delta), 0.02);
      EXPECT_LT(std::abs(d.F), 0.02);
      EXPECT_LT(std::abs(d.tc), 0.02);
    }
    ratio[k++] = d.radiated / eps;
  }
  // lambda / eps extrapolated (linearly in eps) to eps = 0: Hunter's constant.
  const HertzCase c = hertz_case(0.005, 8);
  const double C = analytic::hertz_impact_radiated_fraction(kKappa, c.R, c.m, c.V0) / 0.005;
  const double C0 = 2 * ratio[1] - ratio[0];
  std::printf("lambda/eps: %.3f (eps 0.01), %.3f (0.005), extrapolated %.3f; Hunter %.3f; exponent in V0 "
              "(fixed m, R) %.3f (Hunter 3/5)\n",
              ratio[0], ratio[1], C0, C,
              0.6 * (1 + indentlab::testing::observed_order({0.01, 0.005}, {ratio[0], ratio[1]})));
  EXPECT_NEAR(C0 / C, 1.0, 0.02);
}

// The presets (resources/scenes): impact_sphere, a ball of the solid's density
// (R = 1, m = 4 pi/3) at V0 = 0.01 c1, eps = a_max/(c1 t_c) = 0.0157 (7.99 cells
// across Hertz's a_max): Hertz's figures with the radiation deficit of the
// table in docs/axisymmetric.md; measured max approach -3.7 %, max force
// -5.3 %, contact time +0.7 %, radiated 0.158 against Hunter's 0.176 (the
// paraboloid at eps 0.02 gave 9.78 eps, here 10.0 eps). indent_cone: Sneddon's
// a and F at p = 0.1 with the load +9.6 % above (edge speed 0.063 cR; the
// docs' table, +7.6 % at 0.05 cR and +15.9 % at 0.1 cR).
TEST(AxisymImpactSlow, PresetsAgainstHertzAndSneddon) {
  {
    const Scene s = scene_from_preset("impact_sphere");
    EXPECT_TRUE(validate(s).empty());
    RunOptions opt;
    const RunSummary r = run_scene(s, opt);
    const auto H = analytic::hertz_impact(s.material.kappa, s.punch.radius, s.motion.mass, s.motion.V0);
    const double lambda_h = analytic::hertz_impact_radiated_fraction(s.material.kappa, s.punch.radius,
                                                                     s.motion.mass, s.motion.V0);
    ASSERT_TRUE(r.contact_time && r.restitution && r.energy_radiated_fraction && r.energy_balance_error);
    std::printf(
        "impact_sphere: delta %+.2f %%, F %+.2f %%, t_c %+.2f %%, e %.4f, radiated %.4f (Hunter %.4f)\n",
        100 * (r.max_penetration / H.delta_max - 1), 100 * (r.max_load / H.F_max - 1),
        100 * (*r.contact_time / H.t_c - 1), *r.restitution, *r.energy_radiated_fraction, lambda_h);
    // Below Hertz by the radiation deficit (1 - lambda/2)^(2/5), (1 - lambda/2)^(3/5)
    // (-3.6 %, -5.4 % with Hunter's lambda), to the grid's and the cap's share.
    EXPECT_NEAR(r.max_penetration / H.delta_max, std::pow(1 - 0.5 * lambda_h, 0.4), 0.01);
    EXPECT_NEAR(r.max_load / H.F_max, std::pow(1 - 0.5 * lambda_h, 0.6), 0.01);
    EXPECT_NEAR(*r.contact_time / H.t_c, 1.0, 0.02);
    EXPECT_NEAR(*r.energy_radiated_fraction / lambda_h, 1.0, 0.15);
    EXPECT_LT(std::abs(*r.energy_balance_error), 1e-11);
  }
  {
    const Scene s = scene_from_preset("indent_cone");
    EXPECT_TRUE(validate(s).empty());
    RunOptions opt;
    const RunSummary r = run_scene(s, opt);
    const auto ref = analytic::sneddon_cone(s.material.kappa, s.punch.tan_theta, s.motion.V * s.time.t_end);
    std::printf("indent_cone: edge %+.2f %%, load %+.2f %% off Sneddon\n", 100 * (r.edge / ref.a - 1),
                100 * (r.load / ref.F - 1));
    EXPECT_NEAR(r.edge / ref.a, 1.0, 0.03);
    EXPECT_GT(r.load / ref.F - 1, 0.076);
    EXPECT_LT(r.load / ref.F - 1, 0.159);
  }
}
