/// @file events.cpp
/// Run events for the lessons (see events.hpp).

#include "indentlab/events.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "indentlab/analytic.hpp"
#include "indentlab/geometry_words.hpp"

namespace indentlab {

SmoothedSpeed smoothed_edge_speed(const std::vector<double>& t, const std::vector<double>& X, double w) {
  const std::size_t n = std::min(t.size(), X.size());
  SmoothedSpeed out;
  if (n < 2) return out;
  const double t_last = t[n - 1];
  std::size_t lo = 0, hi = 0; // window [lo, hi)
  for (std::size_t k = 0; k < n; ++k) {
    if (t[k] + w > t_last * (1 + 1e-12)) break;
    while (lo < n && t[lo] < t[k] - w)
      ++lo;
    while (hi < n && t[hi] <= t[k] + w)
      ++hi;
    // Centred least squares over [lo, hi): slope = sum (t - mt)(X - mX) / sum (t - mt)^2.
    double m = 0, mt = 0, mx = 0;
    for (std::size_t j = lo; j < hi; ++j) {
      m += 1;
      mt += t[j];
      mx += X[j];
    }
    if (m < 2) continue;
    mt /= m;
    mx /= m;
    double stt = 0, stx = 0;
    for (std::size_t j = lo; j < hi; ++j) {
      stt += (t[j] - mt) * (t[j] - mt);
      stx += (t[j] - mt) * (X[j] - mx);
    }
    if (stt > 0) {
      out.t.push_back(mt);
      out.speed.push_back(stx / stt);
    }
  }
  return out;
}

std::vector<Event> edge_speed_events(const std::vector<double>& t, const std::vector<double>& X, double kappa,
                                     double w) {
  const SmoothedSpeed sm = smoothed_edge_speed(t, X, w);
  const std::vector<double>& s = sm.speed;
  struct Level {
    EventKind kind;
    double c;
    const char* label;
  };
  const Level levels[] = {{EventKind::EdgeCrossesRayleigh, analytic::rayleigh_speed(kappa), "edge > cR"},
                          {EventKind::EdgeCrossesShear, std::sqrt(kappa), "edge > c2"},
                          {EventKind::EdgeCrossesDilatational, 1.0, "edge > c1"}};
  const Level down[] = {{EventKind::EdgeSlowsBelowRayleigh, analytic::rayleigh_speed(kappa), "edge < cR"},
                        {EventKind::EdgeSlowsBelowShear, std::sqrt(kappa), "edge < c2"},
                        {EventKind::EdgeSlowsBelowDilatational, 1.0, "edge < c1"}};
  std::vector<Event> events;
  auto at = [&](std::size_t k, double c) { // linear between samples k-1 and k
    const double f = (c - s[k - 1]) / (s[k] - s[k - 1]);
    return sm.t[k - 1] + f * (sm.t[k] - sm.t[k - 1]);
  };
  for (const Level& L : levels) {
    for (std::size_t k = 1; k < s.size(); ++k) {
      if (s[k - 1] < L.c && s[k] >= L.c) {
        events.push_back({L.kind, at(k, L.c), L.label});
        break;
      }
    }
  }
  for (const Level& L : down) {
    for (std::size_t k = 1; k < s.size(); ++k) {
      if (s[k - 1] >= L.c && s[k] < L.c) {
        events.push_back({L.kind, at(k, L.c), L.label});
        break;
      }
    }
  }
  return events;
}

std::vector<Event> boundary_events(const Scene& s) {
  std::vector<Event> events;
  if (s.boundary.far != FarBoundary::Absorbing) return events;
  const double layer = s.boundary.layer_cells * s.grid.dx;
  const double reach = std::min(s.grid.width, s.grid.depth) - layer;
  const double tp = reach, ts = reach / std::sqrt(s.material.kappa);
  if (tp <= s.time.t_end) events.push_back({EventKind::PReachesLayer, tp, "P at layer"});
  if (ts <= s.time.t_end) events.push_back({EventKind::SReachesLayer, ts, "S at layer"});
  return events;
}

std::vector<Event> contact_events(const Scene& scene, const ContactHistory& h) {
  std::vector<Event> events;
  if (scene.motion.kind != MotionKind::Impact && scene.motion.kind != MotionKind::Table) return events;
  const std::size_t nP = std::min(h.t_P.size(), h.P.size());
  std::size_t start = nP;
  for (std::size_t k = 0; k < nP; ++k)
    if (h.P[k] > 0) {
      start = k;
      break;
    }
  if (start == nP) return events;
  events.push_back({EventKind::ContactStart, h.t_P[start], "contact"});

  // Maximum approach: p_{k-1} >= p_{k-2} and p_k < p_{k-1}. The vertex of the
  // parabola through the three samples (uniform steps dt):
  //   t* = t_{k-1} + dt (p_{k-2} - p_k) / (2 (p_{k-2} - 2 p_{k-1} + p_k)).
  const std::size_t np = std::min(h.t.size(), h.p.size());
  const double t_start = h.t_P[start];
  for (std::size_t k = 2; k < np; ++k) {
    if (h.t[k - 1] < t_start) continue;
    if (h.p[k] < h.p[k - 1] && h.p[k - 1] >= h.p[k - 2]) {
      const double curv = h.p[k - 2] - 2 * h.p[k - 1] + h.p[k];
      const double dt = h.t[k] - h.t[k - 1];
      double tm = h.t[k - 1];
      if (curv < 0) tm += std::clamp(dt * (h.p[k - 2] - h.p[k]) / (2 * curv), -dt, dt);
      char label[64];
      std::snprintf(label, sizeof label, "max approach p = %.4g", h.p[k - 1]);
      events.push_back({EventKind::MaximumApproach, tm, label});
      break;
    }
  }

  std::size_t sep = nP;
  for (std::size_t k = start + 1; k < nP; ++k)
    if (!(h.P[k] > 0)) {
      sep = k;
      break;
    }
  if (sep == nP) return events;
  std::size_t kmax = start;
  for (std::size_t k = start; k < sep; ++k)
    if (h.P[k] > h.P[kmax]) kmax = k;
  char label[64];
  // The load's name: P per unit length (plane), F the total force (r-z).
  std::snprintf(label, sizeof label, "max force %s = %.4g", geometry_words(scene.geometry).load, h.P[kmax]);
  events.push_back({EventKind::MaximumForce, h.t_P[kmax], label});
  events.push_back({EventKind::Separation, h.t_P[sep], "separation"});
  for (std::size_t k = sep + 1; k < nP; ++k)
    if (h.P[k] > 0) {
      events.push_back({EventKind::ContactAgain, h.t_P[k], "contact again"});
      break;
    }
  return events;
}

std::vector<Event> friction_events(const Scene& scene, const std::vector<double>& t,
                                   const std::vector<double>& X, const std::vector<double>& C) {
  std::vector<Event> events;
  if (scene.contact != ContactKind::Friction) return events;
  const std::size_t n = std::min({t.size(), X.size(), C.size()});
  std::size_t k = 0;
  auto next = [&](auto&& holds) {
    while (k < n && !holds(k))
      ++k;
    return k < n;
  };
  if (!next([&](std::size_t j) { return C[j] >= 0; })) return events;
  events.push_back({EventKind::StickZoneForms, t[k], "stick zone"});
  if (!next([&](std::size_t j) { return X[j] >= 0 && C[j] < 0; })) return events;
  events.push_back({EventKind::FullSlip, t[k], "full slip"});
  if (!next([&](std::size_t j) { return C[j] >= 0; })) return events;
  events.push_back({EventKind::StickAgain, t[k], "stick again"});
  return events;
}

std::vector<Event> run_events(const Scene& scene, const std::vector<double>& t, const std::vector<double>& X,
                              const ContactHistory* punch, const std::vector<double>* stick_edge) {
  std::vector<Event> events = edge_speed_events(t, X, scene.material.kappa);
  for (const Event& e : boundary_events(scene))
    events.push_back(e);
  if (punch)
    for (const Event& e : contact_events(scene, *punch))
      events.push_back(e);
  if (stick_edge)
    for (const Event& e : friction_events(scene, t, X, *stick_edge))
      events.push_back(e);
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.t < b.t; });
  return events;
}

const char* to_string(EventKind k) {
  switch (k) {
  case EventKind::EdgeCrossesRayleigh: return "edge_crosses_cR";
  case EventKind::EdgeCrossesShear: return "edge_crosses_c2";
  case EventKind::EdgeCrossesDilatational: return "edge_crosses_c1";
  case EventKind::PReachesLayer: return "P_reaches_layer";
  case EventKind::SReachesLayer: return "S_reaches_layer";
  case EventKind::EdgeSlowsBelowDilatational: return "edge_slows_below_c1";
  case EventKind::EdgeSlowsBelowShear: return "edge_slows_below_c2";
  case EventKind::EdgeSlowsBelowRayleigh: return "edge_slows_below_cR";
  case EventKind::ContactStart: return "contact_start";
  case EventKind::MaximumApproach: return "maximum_approach";
  case EventKind::MaximumForce: return "maximum_force";
  case EventKind::Separation: return "separation";
  case EventKind::ContactAgain: return "contact_again";
  case EventKind::StickZoneForms: return "stick_zone_forms";
  case EventKind::FullSlip: return "full_slip";
  case EventKind::StickAgain: return "stick_again";
  }
  return "?";
}

} // namespace indentlab
