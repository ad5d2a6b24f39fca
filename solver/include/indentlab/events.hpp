#pragma once
/// @file events.hpp
/// Events of a run for the time axis of the lessons (docs/lessons.md): the
/// contact edge's speed crossing cR, c2 and c1 (upwards, and downwards as
/// when an impact's edge slows), the P and S waves reaching the damping
/// layer, and for impacts and load tables the contact's course: contact
/// start, maximum approach, maximum force, separation and a new contact.
/// No Qt; the GUI marks what this module reports.

#include <string>
#include <vector>

#include "indentlab/scene.hpp"

namespace indentlab {

enum class EventKind {
  EdgeCrossesRayleigh,
  EdgeCrossesShear,
  EdgeCrossesDilatational,
  PReachesLayer,
  SReachesLayer,
  EdgeSlowsBelowDilatational, ///< downward crossings (an impact's edge slowing)
  EdgeSlowsBelowShear,
  EdgeSlowsBelowRayleigh,
  ContactStart,    ///< first load > 0
  MaximumApproach, ///< the punch's penetration p at its maximum (velocity through zero)
  MaximumForce,    ///< the largest load of the first contact
  Separation,      ///< first zero load after contact (the summary's contact_time)
  ContactAgain,    ///< load > 0 again after a separation
  StickZoneForms,  ///< friction: the centre sticks for the first time
  FullSlip,        ///< friction: in contact, the centre slips (after a stick zone formed)
  StickAgain       ///< friction: the centre sticks again after full slip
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
/// two samples that bracket it; and the first downward crossing of each
/// (speed >= c before, < c after: "edge < c1" as an impact's edge slows from
/// supersonic). Each speed and direction is reported at most once.
std::vector<Event> edge_speed_events(const std::vector<double>& t, const std::vector<double>& X, double kappa,
                                     double half_window = kEdgeSpeedWindow);

/// When the P (c1) and S (c2) fronts from the punch axis reach the damping
/// layer (x = width - layer or y = depth - layer, whichever is nearer), if
/// the boundary is absorbing and that happens before time.t_end.
std::vector<Event> boundary_events(const Scene& scene);

/// The punch's history, one sample a step, as the runner records it.
struct ContactHistory {
  std::vector<double> t;   ///< time of each step (d/c1)
  std::vector<double> p;   ///< penetration at t (d)
  std::vector<double> t_P; ///< time each load refers to (d/c1; t - dt for the default closure)
  std::vector<double> P;   ///< load at t_P ((lam+2mu) d in the plane, (lam+2mu) d^2 in r-z)
};

/// The course of the contact, for impacts and load tables (motion.kind
/// impact or table; empty otherwise):
///  - ContactStart at the first sample with P > 0 (t_P);
///  - MaximumApproach where p peaks: the first sample k after contact start
///    with p_k < p_{k-1}; the time is the vertex of the parabola through
///    p_{k-2}, p_{k-1}, p_k (p is the punch's smooth, leapfrog position);
///  - Separation at the first sample with P <= 0 after contact (t_P: the
///    summary's contact_time), and ContactAgain at the first P > 0 after it;
///  - MaximumForce at the sample of the largest P between contact start and
///    separation, reported once the contact has ended (so that a live run
///    and the finished run report the same time).
/// Each is reported at most once; every event depends only on samples up to
/// about its own time (a prefix of the history gives a prefix of the events).
std::vector<Event> contact_events(const Scene& scene, const ContactHistory& punch);

/// The stick and slip of friction contact (docs/friction.md), from the
/// stick zone's edge C (Simulation::stick_edge, -1 where the centre does not
/// stick) and the contact edge X (-1 without contact), one sample per t:
///  - StickZoneForms at the first sample with C >= 0;
///  - FullSlip at the first later sample in contact (X >= 0) with C < 0;
///  - StickAgain at the first sample after that with C >= 0.
/// Each at most once; empty unless contact = friction.
std::vector<Event> friction_events(const Scene& scene, const std::vector<double>& t,
                                   const std::vector<double>& X, const std::vector<double>& C);

/// All of the above for a run's edge history (and punch history, if given:
/// contact events; and the stick edge, if given: friction events), sorted by time.
std::vector<Event> run_events(const Scene& scene, const std::vector<double>& t, const std::vector<double>& X,
                              const ContactHistory* punch = nullptr,
                              const std::vector<double>* stick_edge = nullptr);

const char* to_string(EventKind kind);

} // namespace indentlab
