#pragma once
/// @file events.hpp
/// Events of a run for the time axis of the lessons (docs/lessons.md): the
/// contact edge's speed crossing cR, c2 and c1, and the P and S waves
/// reaching the damping layer. No Qt; the GUI marks what this module reports.

#include <string>
#include <vector>

#include "indentlab/scene.hpp"

namespace indentlab {

enum class EventKind {
  EdgeCrossesRayleigh,
  EdgeCrossesShear,
  EdgeCrossesDilatational,
  PReachesLayer,
  SReachesLayer
};

struct Event {
  EventKind kind;
  double t = 0;      ///< time (d/c1)
  std::string label; ///< short text for the time axis ("edge > cR")
};

/// Half-width of the time window of the edge-speed smoothing (d/c1).
constexpr double kEdgeSpeedWindow = 0.05;

/// Smoothed contact-edge speed: for each sample t_k, the least-squares slope
/// of X over the samples with |t - t_k| <= w (w = half_window; clipped at
/// t = 0), attributed to the mean time of those samples (where the slope of
/// a quadratic X equals its derivative exactly). Only samples whose window
/// is complete at its upper end (t_k + w <= t_last) count, so that a live
/// run and the finished run give the same values. t increasing.
struct SmoothedSpeed {
  std::vector<double> t;     ///< mean time of each window (d/c1)
  std::vector<double> speed; ///< slope of X there (c1)
};
SmoothedSpeed smoothed_edge_speed(const std::vector<double>& t, const std::vector<double>& X,
                                  double half_window = kEdgeSpeedWindow);

/// First upward crossings of cR, c2 = sqrt(kappa) and c1 = 1 by the
/// smoothed edge speed, each at the time linearly interpolated between the
/// two samples that bracket it. Each speed is reported at most once.
std::vector<Event> edge_speed_events(const std::vector<double>& t, const std::vector<double>& X, double kappa,
                                     double half_window = kEdgeSpeedWindow);

/// When the P (c1) and S (c2) fronts from the punch axis reach the damping
/// layer (x = width - layer or y = depth - layer, whichever is nearer), if
/// the boundary is absorbing and that happens before time.t_end.
std::vector<Event> boundary_events(const Scene& scene);

/// All of the above for a run's edge history, sorted by time.
std::vector<Event> run_events(const Scene& scene, const std::vector<double>& t, const std::vector<double>& X);

const char* to_string(EventKind kind);

} // namespace indentlab
