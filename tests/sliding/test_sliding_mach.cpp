/// @file test_sliding_mach.cpp
/// Supersonic sliding (docs/sliding.md, "Mach fronts"): a cylinder pressed to
/// a fixed depth and sliding at U = 1.5 c1 trails a P front and an S front,
/// plane and steady in the punch's frame, at the Mach angles
///   sin(beta_P) = c1 / U,   sin(beta_S) = c2 / U
/// between each front and the surface (the punch's path). Measured, as a
/// seismologist would, from arrivals at receivers under one point of the
/// path at three depths: a front that makes the angle beta with the surface
/// reaches depth y a time y cot(beta) / U after it reaches the surface, so
/// tan(beta) = 1 / (U dt/dy). The P arrival is read from div u (no S wave
/// carries it), the S arrival from curl u (no P wave carries it): the time
/// each first reaches half its largest magnitude, interpolated between steps.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "indentlab/receivers.hpp"
#include "indentlab/simulation.hpp"

using namespace indentlab;

namespace {

constexpr double kU = 1.5, kKappa = 0.3;
constexpr double kDepths[] = {0.05, 0.15, 0.25};
constexpr double kReceiverX = 0.9;

Scene supersonic_scene(double dx) {
  Scene s;
  s.material.kappa = kKappa;
  s.punch.shape = PunchShape::Parabola;
  s.punch.b = 2.0;
  s.motion.kind = MotionKind::Table;
  s.motion.points = {{0.0, 0.0}, {0.3, 0.002}, {2.0, 0.002}};
  s.motion.U = kU;
  s.grid.dx = dx;
  s.grid.width = 2.2;
  s.grid.depth = 0.8;
  s.boundary.layer_cells = static_cast<int>(std::lround(0.2 / dx));
  s.time.t_end = 1.2;
  s.scheme.threads = 1;
  return s;
}

// First time |trace| reaches half its largest value, linear between samples.
double half_max_arrival(const std::vector<double>& t, const std::vector<double>& trace) {
  double peak = 0;
  for (double x : trace)
    peak = std::max(peak, std::abs(x));
  for (size_t k = 1; k < trace.size(); ++k)
    if (std::abs(trace[k]) >= 0.5 * peak) {
      const double a = std::abs(trace[k - 1]), b = std::abs(trace[k]);
      return t[k - 1] + (0.5 * peak - a) / (b - a) * (t[k] - t[k - 1]);
    }
  return NAN;
}

// Least-squares slope of y against x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    mx += x[k] / static_cast<double>(x.size());
    my += y[k] / static_cast<double>(y.size());
  }
  double sxy = 0, sxx = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
  }
  return sxy / sxx;
}

struct FrontAngles {
  double p = 0, s = 0; // degrees from the surface
};

FrontAngles measured_angles(double dx) {
  Simulation sim(supersonic_scene(dx));
  constexpr size_t n = std::size(kDepths);
  std::vector<double> t;
  std::vector<std::vector<double>> div(n), curl(n);
  while (!sim.finished()) {
    sim.step();
    t.push_back(sim.time());
    for (size_t k = 0; k < n; ++k) {
      div[k].push_back(sample_field(sim, FieldKind::Divergence, kReceiverX, kDepths[k]));
      curl[k].push_back(sample_field(sim, FieldKind::Curl, kReceiverX, kDepths[k]));
    }
  }
  std::vector<double> y(std::begin(kDepths), std::end(kDepths)), tp, ts;
  for (size_t k = 0; k < n; ++k) {
    tp.push_back(half_max_arrival(t, div[k]));
    ts.push_back(half_max_arrival(t, curl[k]));
  }
  const double deg = 180.0 / std::numbers::pi;
  return {std::atan(1.0 / (kU * slope(y, tp))) * deg, std::atan(1.0 / (kU * slope(y, ts))) * deg};
}

} // namespace

// At d/100 the measured angles are within 0.16 degrees (P) and 0.33 degrees
// (S) of the Mach angles 41.810 and 21.417 (d/50: 0.03, 0.05; d/200: 0.001,
// 0.12; the arrival picking, not the grid, sets the error: the contact is a
// few cells wide). Held to twice that.
TEST(SlidingMach, FrontsAtTheMachAngles) {
  const double deg = 180.0 / std::numbers::pi;
  const double beta_p = std::asin(1.0 / kU) * deg, beta_s = std::asin(std::sqrt(kKappa) / kU) * deg;
  const FrontAngles a = measured_angles(0.01);
  std::printf("P front %.3f (Mach %.3f), S front %.3f (Mach %.3f) degrees from the surface\n", a.p, beta_p,
              a.s, beta_s);
  EXPECT_NEAR(a.p, beta_p, 0.35);
  EXPECT_NEAR(a.s, beta_s, 0.7);
}
