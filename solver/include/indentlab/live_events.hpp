#pragma once
/// @file live_events.hpp
/// The run events of events.hpp for a history that grows (a live run):
/// each update computes only what the new samples add, and gives exactly
/// (bit for bit) what the whole-history functions give for the history so
/// far. smoothed_edge_speed and edge_speed_events are these trackers fed
/// once. No Qt.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "indentlab/events.hpp"
#include "indentlab/scene.hpp"

namespace indentlab {

/// smoothed_edge_speed, kept up to date as samples are appended. A sample's
/// window is final once a later sample lies beyond it (t_j > t_k + w): its
/// slope is then computed once and kept. The rest (at most the few samples
/// whose window reaches the newest sample) are recomputed at every update.
class SmoothedEdgeSpeed {
public:
  explicit SmoothedEdgeSpeed(double half_window = kEdgeSpeedWindow) : w_(half_window) {}
  /// Brings speed() to the history (t, X), t increasing. A history that
  /// extends the last update's (the same samples, bit for bit, and more) costs
  /// only its new samples; one that does not starts over. False if it started over.
  bool update(const std::vector<double>& t, const std::vector<double>& X);
  /// Forget everything (a new run).
  void reset();
  /// Equal to smoothed_edge_speed(t, X, half_window) of the last update's history.
  const SmoothedSpeed& speed() const { return out_; }
  /// Samples of speed() that are final (the first ones); the others may
  /// change at the next update.
  std::size_t final_samples() const { return final_; }

private:
  bool extends(const std::vector<double>& t, const std::vector<double>& X, std::size_t n) const;

  double w_;
  // Where the computation of the next non-final sample starts: its index
  // and its window [lo, hi) so far (both only grow with k).
  std::size_t k_ = 0, lo_ = 0, hi_ = 0;
  std::size_t final_ = 0;
  std::vector<double> t_seen_, X_seen_; // the history of the last update
  SmoothedSpeed out_;
};

/// edge_speed_events, kept up to date as samples are appended: the
/// crossings found among the final smoothed samples are kept; only the new
/// pairs of samples are scanned.
class EdgeSpeedEvents {
public:
  explicit EdgeSpeedEvents(double kappa, double half_window = kEdgeSpeedWindow);
  /// As SmoothedEdgeSpeed::update (a history that does not extend the last one starts over).
  void update(const std::vector<double>& t, const std::vector<double>& X);
  void reset();
  /// Equal to edge_speed_events(t, X, kappa, half_window) of the last update's history.
  std::vector<Event> events() const;

private:
  /// A level: first upward (or downward) crossing of the speed c.
  struct Level {
    EventKind kind;
    double c;
    const char* label;
    bool upward;
  };
  static constexpr std::size_t kLevels = 6;
  /// The first crossing of each level among the pairs (k-1, k), k in [from, to).
  void scan(std::size_t from, std::size_t to, std::array<std::optional<double>, kLevels>& found) const;

  std::array<Level, kLevels> levels_;
  SmoothedEdgeSpeed smoothed_;
  std::size_t scanned_ = 1; // pairs (k-1, k) of final samples scanned: k < scanned_
  // The time of each level's first crossing: among the final samples, and
  // among all samples of the last update (the answer).
  std::array<std::optional<double>, kLevels> found_{}, now_{};
};

/// run_events for a live run: the same list, the edge's events kept up to
/// date by EdgeSpeedEvents, the others (analytic or a scan of the punch's
/// history) computed as run_events computes them.
class LiveRunEvents {
public:
  /// Starts over for `scene` (its kappa, boundary, motion and contact).
  void reset(const Scene& scene);
  /// Equal to run_events(scene, t, X, punch, stick_edge) of the scene of the
  /// last reset; (t, X) must extend the last call's (else the edge's events
  /// start over, as SmoothedEdgeSpeed::update).
  std::vector<Event> update(const std::vector<double>& t, const std::vector<double>& X,
                            const ContactHistory* punch = nullptr,
                            const std::vector<double>* stick_edge = nullptr);

private:
  Scene scene_;
  std::optional<EdgeSpeedEvents> edge_;
};

/// The edge's events with the others of run_events added, sorted by time
/// (stable: ties keep that order). run_events and LiveRunEvents both end here.
std::vector<Event> with_other_events(std::vector<Event> edge_events, const Scene& scene,
                                     const std::vector<double>& t, const std::vector<double>& X,
                                     const ContactHistory* punch, const std::vector<double>* stick_edge);

} // namespace indentlab
