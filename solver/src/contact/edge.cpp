// The sub-grid contact edge (docs/method.md section 4.5): the last node of
// the contact run from x = 0 and the fit of the gaps beyond it; and the
// edge of the stick zone under friction (docs/friction.md).

#include "contact/edge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "step/engine_base.hpp"

namespace indentlab {

namespace contact {

// q by bisection on the bend of g^(1/q) over the three points.
double fit_edge(double x1, double h, double g1, double g2, double g3) {
  if (!(g1 > 0.0) || !(g2 > g1)) return std::numeric_limits<double>::quiet_NaN();
  double q = 1.5;
  if (g3 > g2) {
    auto bend = [&](double qq) {
      return std::pow(g2, 1 / qq) - 0.5 * (std::pow(g1, 1 / qq) + std::pow(g3, 1 / qq));
    };
    double lo = 1.0, hi = 3.0;
    const double flo = bend(lo), fhi = bend(hi);
    if (flo * fhi < 0.0) {
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        ((bend(mid) < 0.0) == (flo < 0.0) ? lo : hi) = mid;
      }
      q = 0.5 * (lo + hi);
    } else {
      q = std::abs(flo) < std::abs(fhi) ? 1.0 : 3.0;
    }
  }
  const double s1 = std::pow(g1, 1 / q), s2 = std::pow(g2, 1 / q);
  return x1 - s1 * h / (s2 - s1);
}

} // namespace contact

void Simulation::Impl::update_edge() {
  int e = -1;
  while (e + 1 < nx && in_contact[e + 1])
    ++e;
  edge = e;
  if (e < 0) {
    edge_sub = -1;
    return;
  }
  if (e + 3 >= ia) {
    edge_sub = e * h;
    return;
  }
  auto gap = [&](int i) { return surface.v[i] - face(i); };
  const double X = contact::fit_edge((e + 1) * h, h, gap(e + 1), gap(e + 2), gap(e + 3));
  edge_sub = std::isfinite(X) ? std::clamp(X, e * h, (e + 1) * h) : e * h;
}

int Simulation::Impl::stick_edge_index() const {
  int e = -1;
  while (e + 1 < nx && in_contact[e + 1] && surface.stick[e + 1])
    ++e;
  return e;
}

std::pair<int, int> Simulation::Impl::stick_zone_indices() const {
  std::pair<int, int> best{-1, -1};
  for (int i = 0; i < nx;) {
    if (!(in_contact[i] && surface.stick[i])) {
      ++i;
      continue;
    }
    int j = i;
    while (j + 1 < nx && in_contact[j + 1] && surface.stick[j + 1])
      ++j;
    if (best.first < 0 || j - i > best.second - best.first) best = {i, j};
    i = j + 1;
  }
  return best;
}

} // namespace indentlab
