/// @file test_analytic.cpp
/// Tests of the analytic references (docs/method.md sections 2 and 4): relation (19)
/// against tests/data/alpha_rt.csv, the Rayleigh speed, relation (P) for Fig. 7,
/// the Hertz limit, the rationalised R(-m^2), and input validation.

#include "indentlab/analytic.hpp"
#include "indentlab/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#ifndef INDENTLAB_REFERENCE_DIR
#error "INDENTLAB_REFERENCE_DIR must be defined (directory holding alpha_rt.csv)"
#endif

namespace an = indentlab::analytic;

namespace {

struct CsvRow {
  double kappa = 0.0;
  double tan_theta = 0.0;
  double V = 0.0;
  std::string regime;
  std::optional<double> alpha;
  double cR = 0.0;
  int line = 0;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream is(line);
  while (std::getline(is, field, ','))
    out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::vector<CsvRow> read_alpha_rt() {
  const std::string path = INDENTLAB_REFERENCE_DIR "/alpha_rt.csv";
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::vector<CsvRow> rows;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || lineno == 1) continue; // header
    const auto f = split(line);
    EXPECT_EQ(f.size(), 6u) << "line " << lineno << ": " << line;
    if (f.size() != 6u) continue;
    CsvRow r;
    r.kappa = std::stod(f[0]);
    r.tan_theta = std::stod(f[1]);
    r.V = std::stod(f[2]);
    r.regime = f[3];
    if (!f[4].empty()) r.alpha = std::stod(f[4]);
    r.cR = std::stod(f[5]);
    r.line = lineno;
    rows.push_back(r);
  }
  return rows;
}

/// Naive R(-m^2) of (19), units c1 = 1 (suffers cancellation at large m).
double naive_r(double kappa, double m) {
  const double b = 1.0 / kappa;
  const double m2 = m * m;
  return (b + 2.0 * m2) * (b + 2.0 * m2) - 4.0 * m2 * std::sqrt((1.0 + m2) * (b + m2));
}

} // namespace

// ---------------------------------------------------------- tests/data/alpha_rt.csv
// Made by scripts/relation19_table.py from the formulas (tests/data/README.md),
// which the test analytic.AlphaTableFromFormula reruns against the file.

TEST(Analytic, AlphaRtCsvEveryRow) {
  const auto rows = read_alpha_rt();
  ASSERT_FALSE(rows.empty());
  int n_sub = 0, n_mid = 0, n_sup = 0;
  for (const auto& r : rows) {
    SCOPED_TRACE("alpha_rt.csv line " + std::to_string(r.line) + ": kappa " + std::to_string(r.kappa) +
                 ", V " + std::to_string(r.V) + ", " + r.regime);
    EXPECT_NEAR(an::rayleigh_speed(r.kappa), r.cR, 2e-6);
    const auto alpha = an::wedge_alpha(r.kappa, r.tan_theta, r.V);
    if (r.regime == "subsonic") {
      ++n_sub;
      ASSERT_TRUE(r.alpha.has_value());
      ASSERT_TRUE(alpha.has_value());
      EXPECT_NEAR(*alpha, *r.alpha, 2e-6);
      EXPECT_LT(*alpha, an::rayleigh_speed(r.kappa));
      EXPECT_LT(r.V, an::wedge_speed_limit(r.kappa, r.tan_theta));
    } else if (r.regime == "intermediate") {
      ++n_mid;
      EXPECT_FALSE(r.alpha.has_value());
      EXPECT_FALSE(alpha.has_value());
      // Between V_R and c1 tan(theta): no closed form.
      EXPECT_GT(r.V, an::wedge_speed_limit(r.kappa, r.tan_theta));
      EXPECT_LT(an::wedge_alpha0(r.tan_theta, r.V), 1.0);
    } else if (r.regime == "supersonic") {
      ++n_sup;
      ASSERT_TRUE(r.alpha.has_value());
      EXPECT_FALSE(alpha.has_value());
      const double a0 = an::wedge_alpha0(r.tan_theta, r.V);
      EXPECT_NEAR(a0, *r.alpha, 2e-6);
      EXPECT_GE(a0, 1.0 - 1e-12);
    } else {
      ADD_FAILURE() << "unknown regime '" << r.regime << "'";
    }
  }
  EXPECT_GT(n_sub, 0);
  EXPECT_GT(n_mid, 0);
  EXPECT_GT(n_sup, 0);
}

// ------------------------------------------------------------------ Rayleigh speed

TEST(Analytic, RayleighSpeedClosedFormPoissonQuarter) {
  // kappa = 1/3 (nu = 1/4): cR^2/c2^2 = 2 - 2/sqrt(3) exactly.
  const double kappa = 1.0 / 3.0;
  const double expected = std::sqrt(kappa * (2.0 - 2.0 / std::sqrt(3.0)));
  EXPECT_NEAR(an::rayleigh_speed(kappa), expected, 1e-14);
}

TEST(Analytic, RayleighSpeedSolvesUnsquaredEquation) {
  for (double kappa : {0.01, 0.1, 0.25, 0.3, 1.0 / 3.0, 0.45, 0.5}) {
    const double s = an::rayleigh_speed(kappa);
    ASSERT_GT(s, 0.0);
    ASSERT_LT(s, std::sqrt(kappa));
    const double x = s * s / kappa; // s^2/c2^2, c1 = 1
    const double lhs = (2.0 - x) * (2.0 - x);
    const double rhs = 4.0 * std::sqrt(1.0 - s * s) * std::sqrt(1.0 - x);
    EXPECT_NEAR(lhs, rhs, 1e-13) << "kappa " << kappa;
  }
}

// ------------------------------------------------------------ R(-m^2) of (19)

TEST(Analytic, RationalisedRMatchesNaiveAtModerateM) {
  for (double kappa : {0.1, 0.3, 0.5}) {
    for (double m = 0.0; m <= 10.0; m += 0.125) {
      const double r = an::rayleigh_function(kappa, m);
      EXPECT_NEAR(r, naive_r(kappa, m), 1e-11 * std::abs(r)) << "kappa " << kappa << ", m " << m;
      EXPECT_DOUBLE_EQ(an::rayleigh_function(kappa, -m), r); // even in m
    }
    // The two branches (|m| <= 1 direct, |m| > 1 via m^2 Q(1/m)) join continuously.
    EXPECT_NEAR(an::rayleigh_function(kappa, 1.0), an::rayleigh_function(kappa, std::nextafter(1.0, 2.0)),
                1e-14 * an::rayleigh_function(kappa, 1.0));
  }
}

TEST(Analytic, RationalisedRPositiveAndAsymptoticAtLargeM) {
  for (double kappa : {0.05, 0.3, 0.5}) {
    const double b = 1.0 / kappa;
    for (double m = 10.0; m <= 1e150; m *= 37.0) {
      const double r = an::rayleigh_function(kappa, m);
      ASSERT_GT(r, 0.0) << "kappa " << kappa << ", m " << m;
      ASSERT_TRUE(std::isfinite(r));
      // R(-m^2) ~ 2 (b - a) m^2 with a relative correction O(1/m^2).
      if (m >= 1e3) {
        EXPECT_NEAR(r / (2.0 * (b - 1.0) * m * m), 1.0, 1e-5) << "m " << m;
      }
    }
  }
  // The naive form has lost most of its digits by m = 1e5 (the reason for the rationalised R).
  const double m = 1e5;
  const double r = an::rayleigh_function(0.3, m);
  EXPECT_GT(std::abs(naive_r(0.3, m) - r), 1e-9 * r);
}

// --------------------------------------------------------------- relation (19)

TEST(Analytic, Relation19LhsIsIncreasing) {
  const double kappa = 0.3;
  double prev = 0.0;
  for (double alpha = 0.005; alpha <= 1.5; alpha += 0.005) {
    const double v = an::relation19_lhs(kappa, alpha);
    ASSERT_TRUE(std::isfinite(v));
    EXPECT_GT(v, prev) << "alpha " << alpha;
    prev = v;
  }
  // Smooth through alpha = cR: nothing singular there.
  const double cr = an::rayleigh_speed(kappa);
  const double h = 1e-4;
  const double below = an::relation19_lhs(kappa, cr - h);
  const double at = an::relation19_lhs(kappa, cr);
  const double above = an::relation19_lhs(kappa, cr + h);
  EXPECT_NEAR(at - below, above - at, 1e-3 * (above - at));
}

// The reference values of Figs. 2 and 5: relation (19) evaluated by
// scripts/relation19_table.py, plain Python independent of the solver's
// evaluation (its own quadrature and root finder, quadrature error 1e-15):
// row(0.3, 0.1, 0.0273861) = 0.18839121, row(1/3, 0.1, 0.0346410) = 0.27228135.
// (The paper prints 0.207 for Fig. 2; its own numerical 0.19 is the better figure.)
TEST(Analytic, Fig2SubsonicWedge) {
  // kappa 0.3, tan 0.1, V/c2 = 0.05.
  const auto alpha = an::wedge_alpha(0.3, 0.1, 0.0273861);
  ASSERT_TRUE(alpha.has_value());
  EXPECT_NEAR(*alpha, 0.18839121, 2e-8);
}

TEST(Analytic, Fig5SmoothWedge) {
  const auto alpha = an::wedge_alpha(1.0 / 3.0, 0.1, 0.0346410);
  ASSERT_TRUE(alpha.has_value());
  EXPECT_NEAR(*alpha, 0.27228135, 2e-8);
}

TEST(Analytic, Fig4SupersonicAlpha0) {
  EXPECT_NEAR(an::wedge_alpha0(0.1, 0.12), 1.2, 1e-15);
  EXPECT_FALSE(an::wedge_alpha(0.3, 0.1, 0.12).has_value());
}

TEST(Analytic, WedgeRoundTripAndSpeedLimit) {
  const double kappa = 0.3, tan_theta = 0.1;
  const double scale = std::numbers::pi * kappa / (4.0 * (1.0 - kappa) * tan_theta);
  for (double alpha : {0.001, 0.05, 0.3, 0.5}) {
    const double V = an::relation19_lhs(kappa, alpha) / scale;
    const auto back = an::wedge_alpha(kappa, tan_theta, V);
    ASSERT_TRUE(back.has_value()) << "alpha " << alpha;
    EXPECT_NEAR(*back, alpha, 1e-11);
  }
  const double vr = an::wedge_speed_limit(kappa, tan_theta);
  const double cr = an::rayleigh_speed(kappa);
  EXPECT_GT(vr, 0.0346410); // Fig. 5-like speed is subsonic
  EXPECT_LT(vr, 0.05);      // the CSV's intermediate rows are above V_R
  EXPECT_LT(vr, tan_theta); // below c1 tan(theta)
  const auto just_below = an::wedge_alpha(kappa, tan_theta, vr * (1.0 - 1e-7));
  ASSERT_TRUE(just_below.has_value());
  EXPECT_NEAR(*just_below, cr, 1e-5);
  EXPECT_FALSE(an::wedge_alpha(kappa, tan_theta, vr * (1.0 + 1e-7)).has_value());
  // V_R scales linearly with tan(theta).
  EXPECT_NEAR(an::wedge_speed_limit(kappa, 2.0 * tan_theta), 2.0 * vr, 1e-15);
}

// ------------------------------------------------------------------- stress (18)

TEST(Analytic, WedgeStress) {
  const double kappa = 0.3, tan_theta = 0.1, alpha = 0.18839, t = 2.0;
  const double A = an::wedge_stress_amplitude(kappa, tan_theta);
  EXPECT_NEAR(A, 4.0 * 0.3 * 0.7 * 0.1 / std::numbers::pi, 1e-16);
  const double edge = alpha * t;
  EXPECT_EQ(an::wedge_stress(kappa, tan_theta, alpha, edge, t), 0.0);
  EXPECT_EQ(an::wedge_stress(kappa, tan_theta, alpha, -1.5 * edge, t), 0.0);
  EXPECT_EQ(an::wedge_stress(kappa, tan_theta, alpha, 0.3, 0.0), 0.0);
  EXPECT_NEAR(an::wedge_stress(kappa, tan_theta, alpha, edge / std::cosh(1.0), t), -A, 1e-15);
  EXPECT_DOUBLE_EQ(an::wedge_stress(kappa, tan_theta, alpha, -0.1, t),
                   an::wedge_stress(kappa, tan_theta, alpha, 0.1, t));
  EXPECT_EQ(an::wedge_stress(kappa, tan_theta, alpha, 0.0, t), -std::numeric_limits<double>::infinity());
  // Total load P = -2 Int_0^X sigma dx = pi A alpha t (docs/method.md section 4); with
  // x = X / cosh(w): Int_0^X arccosh(X/x) dx = X Int_0^inf w sinh(w)/cosh(w)^2 dw.
  double load = 0.0;
  const int n = 20000;
  const double wmax = 40.0, dw = wmax / n;
  for (int i = 0; i < n; ++i) {
    const double w = (i + 0.5) * dw;
    const double x = edge / std::cosh(w);
    const double dxdw = edge * std::sinh(w) / (std::cosh(w) * std::cosh(w));
    load += -2.0 * an::wedge_stress(kappa, tan_theta, alpha, x, t) * dxdw * dw;
  }
  EXPECT_NEAR(load / (std::numbers::pi * A * alpha * t), 1.0, 1e-6);
}

// ----------------------------------------------------------------- relation (P)

TEST(Analytic, Fig7Parabola) {
  const auto ref = an::parabola_reference(0.3, 0.4, 0.05);
  ASSERT_TRUE(ref.has_value());
  EXPECT_NEAR(ref->alpha, 0.2096452, 1e-6);
  EXPECT_NEAR(ref->B, 0.3722281, 1e-6);
  // It satisfies (P) itself.
  EXPECT_NEAR(an::parabola_J(0.3, 0, ref->alpha) / an::parabola_J(0.3, 2, ref->alpha), 0.05 / 0.8, 1e-12);
  // alpha0 = sqrt(a/(2b)) = 0.25 for Fig. 7; alpha < alpha0 < cR.
  EXPECT_LT(ref->alpha, 0.25);
}

TEST(Analytic, ParabolaNoRootAboveRayleigh) {
  EXPECT_FALSE(an::parabola_reference(0.3, 0.4, 1.0).has_value());
}

TEST(Analytic, HertzLimit) {
  // E* = E/(1 - nu^2) in units lam + 2 mu, with mu = kappa, lam = 1 - 2 kappa:
  // E = mu (3 lam + 2 mu)/(lam + mu) = kappa (3 - 4 kappa)/(1 - kappa),
  // nu = (1 - 2 kappa)/(2 (1 - kappa)), 1 - nu^2 = (3 - 4 kappa)/(4 (1 - kappa)^2),
  // hence E* = 4 kappa (1 - kappa).
  for (double kappa : {0.1, 0.25, 0.3, 1.0 / 3.0, 0.5}) {
    const double mu = kappa, lam = 1.0 - 2.0 * kappa;
    const double E = mu * (3.0 * lam + 2.0 * mu) / (lam + mu);
    const double nu = lam / (2.0 * (lam + mu));
    EXPECT_NEAR(nu, (1.0 - 2.0 * kappa) / (2.0 * (1.0 - kappa)), 1e-15);
    EXPECT_NEAR(E / (1.0 - nu * nu), 4.0 * kappa * (1.0 - kappa), 1e-14);
  }
  const double kappa = 0.3, b = 0.4;
  const double e_star_b = 4.0 * kappa * (1.0 - kappa) * b; // 0.336, the static value
  // B(alpha) = 2 alpha kappa^2 b / J2(alpha) -> E* b as alpha -> 0, monotonically.
  double prev_dev = std::numeric_limits<double>::infinity();
  for (double alpha : {1e-2, 1e-3, 1e-4, 1e-5}) {
    const double B = 2.0 * alpha * kappa * kappa * b / an::parabola_J(kappa, 2, alpha);
    const double dev = std::abs(B / e_star_b - 1.0);
    EXPECT_LT(dev, prev_dev) << "alpha " << alpha;
    prev_dev = dev;
  }
  EXPECT_LT(prev_dev, 1e-7);
  // Through parabola_reference: a small acceleration gives a slow edge and B ~ E* b.
  const auto ref = an::parabola_reference(kappa, b, 1e-8);
  ASSERT_TRUE(ref.has_value());
  EXPECT_LT(ref->alpha, 1e-4);
  EXPECT_NEAR(ref->B / e_star_b, 1.0, 1e-6);
}

// ------------------------------------------------------------------- bad input

TEST(Analytic, BadArgumentsThrowInputError) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double kappa : {0.0, -0.1, 0.5000001, 0.75, nan}) {
    EXPECT_THROW(an::rayleigh_speed(kappa), indentlab::InputError) << kappa;
    EXPECT_THROW(an::wedge_alpha(kappa, 0.1, 0.02), indentlab::InputError) << kappa;
    EXPECT_THROW(an::relation19_lhs(kappa, 0.1), indentlab::InputError) << kappa;
    EXPECT_THROW(an::parabola_reference(kappa, 0.4, 0.05), indentlab::InputError) << kappa;
    EXPECT_THROW(an::rayleigh_function(kappa, 1.0), indentlab::InputError) << kappa;
  }
  EXPECT_THROW(an::wedge_alpha(0.3, 0.0, 0.02), indentlab::InputError);
  EXPECT_THROW(an::wedge_alpha(0.3, -0.1, 0.02), indentlab::InputError);
  EXPECT_THROW(an::wedge_alpha(0.3, 0.1, 0.0), indentlab::InputError);
  EXPECT_THROW(an::wedge_alpha(0.3, 0.1, -0.02), indentlab::InputError);
  EXPECT_THROW(an::wedge_speed_limit(0.3, 0.0), indentlab::InputError);
  EXPECT_THROW(an::wedge_stress_amplitude(0.3, -1.0), indentlab::InputError);
  EXPECT_THROW(an::wedge_stress(0.3, 0.1, 0.0, 0.1, 1.0), indentlab::InputError);
  EXPECT_THROW(an::wedge_stress(0.3, 0.1, 0.2, 0.1, -1.0), indentlab::InputError);
  EXPECT_THROW(an::relation19_lhs(0.3, 0.0), indentlab::InputError);
  EXPECT_THROW(an::relation19_lhs(0.3, -0.2), indentlab::InputError);
  EXPECT_THROW(an::parabola_J(0.3, 3, 0.2), indentlab::InputError);
  EXPECT_THROW(an::parabola_J(0.3, -1, 0.2), indentlab::InputError);
  EXPECT_THROW(an::parabola_J(0.3, 2, 0.0), indentlab::InputError);
  EXPECT_THROW(an::parabola_reference(0.3, 0.0, 0.05), indentlab::InputError);
  EXPECT_THROW(an::parabola_reference(0.3, 0.4, -0.05), indentlab::InputError);
  EXPECT_THROW(an::wedge_alpha0(0.0, 0.1), indentlab::InputError);
  EXPECT_THROW(an::wedge_alpha0(0.1, -0.1), indentlab::InputError);
  EXPECT_THROW(an::rayleigh_function(0.3, std::numeric_limits<double>::infinity()), indentlab::InputError);

  // The message names the argument and the allowed range.
  try {
    an::rayleigh_speed(0.7);
    ADD_FAILURE() << "no exception";
  } catch (const indentlab::InputError& e) {
    EXPECT_EQ(e.key(), "kappa");
    const std::string what = e.what();
    EXPECT_NE(what.find("kappa"), std::string::npos) << what;
    EXPECT_NE(what.find("(0, 0.5]"), std::string::npos) << what;
    EXPECT_NE(what.find("0.7"), std::string::npos) << what;
  }
  try {
    an::wedge_alpha(0.3, -0.1, 0.02);
    ADD_FAILURE() << "no exception";
  } catch (const indentlab::InputError& e) {
    EXPECT_EQ(e.key(), "tan_theta");
    EXPECT_NE(std::string(e.what()).find("(0, inf)"), std::string::npos) << e.what();
  }
}
