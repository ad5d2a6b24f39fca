/// @file receivers.cpp
/// Receiver sampling and predicted arrivals (see receivers.hpp, docs/receivers.md).

#include "indentlab/receivers.hpp"
#include "indentlab/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "indentlab/analytic.hpp"
#include "indentlab/punch.hpp"

namespace indentlab {

namespace {

/// min over s in [0, T] of s + d(s) / c, where d(s) is the distance from the
/// edge point (X0(s), 0) to the receiver (horizontal only for Rayleigh).
/// T = d(0) / c bounds the search: any later departure arrives after T.
/// Dense sampling (2049 points) and a golden-section polish of the best
/// bracket; the function is continuous, piecewise smooth.
double first_arrival(const Punch& punch, double x, double y, double c, bool horizontal) {
  auto dist = [&](double s) {
    const double dx = x - punch.geometric_edge(s);
    // Once the contact region covers x, the wave starts at the receiver's abscissa.
    const double hx = dx > 0 ? dx : 0.0;
    return horizontal ? hx : std::hypot(hx, y);
  };
  auto arrival = [&](double s) { return s + dist(s) / c; };
  const double T = arrival(0.0);
  if (!(T > 0)) return 0.0;
  constexpr int n = 2048;
  int best = 0;
  double best_t = T;
  for (int k = 1; k <= n; ++k) {
    const double tk = arrival(T * k / n);
    if (tk < best_t) {
      best_t = tk;
      best = k;
    }
  }
  double a = T * std::max(0, best - 1) / n, b = T * std::min(n, best + 1) / n;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c1 = b - g * (b - a), c2 = a + g * (b - a);
  double f1 = arrival(c1), f2 = arrival(c2);
  for (int it = 0; it < 80 && b - a > 1e-15 * (1 + T); ++it) {
    if (f1 < f2) {
      b = c2;
      c2 = c1;
      f2 = f1;
      c1 = b - g * (b - a);
      f1 = arrival(c1);
    } else {
      a = c1;
      c1 = c2;
      f1 = f2;
      c2 = a + g * (b - a);
      f2 = arrival(c2);
    }
  }
  return std::min({best_t, f1, f2});
}

} // namespace

Arrivals predicted_arrivals(const Scene& scene, double x, double y) {
  const Punch punch(scene);
  const double kappa = scene.material.kappa;
  Arrivals a;
  a.p = first_arrival(punch, x, y, 1.0, false);
  a.s = first_arrival(punch, x, y, std::sqrt(kappa), false);
  a.rayleigh = first_arrival(punch, x, y, analytic::rayleigh_speed(kappa), true);
  return a;
}

namespace {

// The cell that holds (x, y): its first node (i0, j0) and the fractions fx, fy.
struct Cell {
  int i0 = 0, j0 = 0;
  double fx = 0, fy = 0;
};
Cell cell_of(const Simulation& sim, double x, double y) {
  const double h = sim.h();
  auto locate = [h](double p, int n, int& i0, double& f) {
    const double q = std::clamp(p / h, 0.0, static_cast<double>(n - 1));
    i0 = std::min(static_cast<int>(std::floor(q)), std::max(0, n - 2));
    f = q - i0;
  };
  Cell c;
  locate(x - sim.x_origin(), sim.nx(), c.i0, c.fx);
  locate(y, sim.ny(), c.j0, c.fy);
  return c;
}

} // namespace

double sample_field(const Simulation& sim, FieldKind kind, double x, double y) {
  const auto [i0, j0, fx, fy] = cell_of(sim, x, y);
  auto node = [&](int i, int j) { return sim.node_value(kind, i, j); };
  // Weights that vanish are not evaluated (a receiver on a node reads that node).
  double sum = 0;
  if ((1 - fx) * (1 - fy) != 0) sum += (1 - fx) * (1 - fy) * node(i0, j0);
  if (fx * (1 - fy) != 0) sum += fx * (1 - fy) * node(i0 + 1, j0);
  if ((1 - fx) * fy != 0) sum += (1 - fx) * fy * node(i0, j0 + 1);
  if (fx * fy != 0) sum += fx * fy * node(i0 + 1, j0 + 1);
  return sum;
}

ReceiverTraces::ReceiverTraces(const Scene& scene) : positions_(scene.receivers) {
  fields_ = {FieldKind::U, FieldKind::V};
  for (const auto& name : scene.output.receiver_fields)
    fields_.push_back(field_from_string(name));
  values_.resize(fields_.size());
  for (const auto& [x, y] : positions_)
    arrivals_.push_back(predicted_arrivals(scene, x, y));
}

std::vector<Simulation::Probe> ReceiverTraces::probes(const Simulation& sim) const {
  std::vector<Simulation::Probe> out;
  for (FieldKind kind : fields_)
    for (const auto& [x, y] : positions_) {
      const auto [i0, j0, fx, fy] = cell_of(sim, x, y);
      // The nodes sample_field evaluates: those of nonzero weight.
      if ((1 - fx) * (1 - fy) != 0) out.push_back({kind, i0, j0});
      if (fx * (1 - fy) != 0) out.push_back({kind, i0 + 1, j0});
      if ((1 - fx) * fy != 0) out.push_back({kind, i0, j0 + 1});
      if (fx * fy != 0) out.push_back({kind, i0 + 1, j0 + 1});
    }
  return out;
}

void ReceiverTraces::record(const Simulation& sim) {
  if (positions_.empty()) return;
  t_.push_back(sim.time());
  for (std::size_t f = 0; f < fields_.size(); ++f)
    for (const auto& [x, y] : positions_)
      values_[f].push_back(sample_field(sim, fields_[f], x, y));
}

std::vector<double> ReceiverTraces::last(std::size_t f) const {
  const std::size_t n = count();
  if (t_.empty() || f >= values_.size()) return std::vector<double>(n, 0.0);
  return std::vector<double>(values_[f].end() - static_cast<long>(n), values_[f].end());
}

} // namespace indentlab
