/// @file events.cpp
/// Run events for the lessons (see events.hpp).

#include "indentlab/events.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "indentlab/analytic.hpp"
#include "indentlab/geometry_words.hpp"
#include "indentlab/live_events.hpp"

namespace indentlab {

// Both are the live trackers (live_events.hpp) fed the whole history once:
// one computation for the live run and the finished one.
SmoothedSpeed smoothed_edge_speed(const std::vector<double>& t, const std::vector<double>& X, double w) {
  SmoothedEdgeSpeed smoothed(w);
  smoothed.update(t, X);
  return smoothed.speed();
}

std::vector<Event> edge_speed_events(const std::vector<double>& t, const std::vector<double>& X, double kappa,
                                     double w) {
  EdgeSpeedEvents events(kappa, w);
  events.update(t, X);
  return events.events();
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

std::vector<Event> with_other_events(std::vector<Event> events, const Scene& scene,
                                     const std::vector<double>& t, const std::vector<double>& X,
                                     const ContactHistory* punch, const std::vector<double>* stick_edge) {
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

std::vector<Event> run_events(const Scene& scene, const std::vector<double>& t, const std::vector<double>& X,
                              const ContactHistory* punch, const std::vector<double>* stick_edge) {
  return with_other_events(edge_speed_events(t, X, scene.material.kappa), scene, t, X, punch, stick_edge);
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
