/// @file live_events.cpp
/// The run events of a growing history (see live_events.hpp).

#include "indentlab/live_events.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "indentlab/analytic.hpp"

namespace indentlab {

void SmoothedEdgeSpeed::reset() {
  k_ = lo_ = hi_ = final_ = 0;
  t_seen_.clear();
  X_seen_.clear();
  out_.t.clear();
  out_.speed.clear();
}

bool SmoothedEdgeSpeed::extends(const std::vector<double>& t, const std::vector<double>& X,
                                std::size_t n) const {
  // Bit for bit (a NaN equals itself): O(n), against the O(n w / dt) of a recomputation.
  const std::size_t seen = t_seen_.size();
  auto same = [seen](const std::vector<double>& a, const std::vector<double>& b) {
    return seen == 0 || std::memcmp(a.data(), b.data(), seen * sizeof(double)) == 0;
  };
  return n >= seen && same(t, t_seen_) && same(X, X_seen_);
}

bool SmoothedEdgeSpeed::update(const std::vector<double>& t, const std::vector<double>& X) {
  const std::size_t n = std::min(t.size(), X.size());
  const bool extended = extends(t, X, n);
  if (!extended) reset();
  const auto seen = static_cast<std::ptrdiff_t>(t_seen_.size()), end = static_cast<std::ptrdiff_t>(n);
  t_seen_.insert(t_seen_.end(), t.begin() + seen, t.begin() + end);
  X_seen_.insert(X_seen_.end(), X.begin() + seen, X.begin() + end);
  out_.t.resize(final_);
  out_.speed.resize(final_);
  if (n < 2) return extended;
  const double t_last = t[n - 1];
  std::size_t lo = lo_, hi = hi_; // window [lo, hi)
  bool final = true;              // every sample so far in this update is final
  for (std::size_t k = k_; k < n; ++k) {
    if (t[k] + w_ > t_last * (1 + 1e-12)) break;
    while (lo < n && t[lo] < t[k] - w_)
      ++lo;
    while (hi < n && t[hi] <= t[k] + w_)
      ++hi;
    // A sample beyond the window: no later sample can join it.
    final = final && hi < n;
    // Centred least squares over [lo, hi): slope = sum (t - mt)(X - mX) / sum (t - mt)^2.
    double m = 0, mt = 0, mx = 0;
    for (std::size_t j = lo; j < hi; ++j) {
      m += 1;
      mt += t[j];
      mx += X[j];
    }
    if (m >= 2) {
      mt /= m;
      mx /= m;
      double stt = 0, stx = 0;
      for (std::size_t j = lo; j < hi; ++j) {
        stt += (t[j] - mt) * (t[j] - mt);
        stx += (t[j] - mt) * (X[j] - mx);
      }
      if (stt > 0) {
        out_.t.push_back(mt);
        out_.speed.push_back(stx / stt);
      }
    }
    if (final) {
      k_ = k + 1;
      lo_ = lo;
      hi_ = hi;
      final_ = out_.t.size();
    }
  }
  return extended;
}

EdgeSpeedEvents::EdgeSpeedEvents(double kappa, double half_window)
    : levels_{{{EventKind::EdgeCrossesRayleigh, analytic::rayleigh_speed(kappa), "edge > cR", true},
               {EventKind::EdgeCrossesShear, std::sqrt(kappa), "edge > c2", true},
               {EventKind::EdgeCrossesDilatational, 1.0, "edge > c1", true},
               {EventKind::EdgeSlowsBelowRayleigh, analytic::rayleigh_speed(kappa), "edge < cR", false},
               {EventKind::EdgeSlowsBelowShear, std::sqrt(kappa), "edge < c2", false},
               {EventKind::EdgeSlowsBelowDilatational, 1.0, "edge < c1", false}}},
      smoothed_(half_window) {}

void EdgeSpeedEvents::reset() {
  smoothed_.reset();
  scanned_ = 1;
  found_.fill(std::nullopt);
  now_.fill(std::nullopt);
}

void EdgeSpeedEvents::scan(std::size_t from, std::size_t to,
                           std::array<std::optional<double>, kLevels>& found) const {
  const std::vector<double>& s = smoothed_.speed().speed;
  const std::vector<double>& ts = smoothed_.speed().t;
  auto at = [&](std::size_t k, double c) { // linear between samples k-1 and k
    const double f = (c - s[k - 1]) / (s[k] - s[k - 1]);
    return ts[k - 1] + f * (ts[k] - ts[k - 1]);
  };
  for (std::size_t i = 0; i < kLevels; ++i) {
    if (found[i]) continue;
    const Level& L = levels_[i];
    for (std::size_t k = std::max<std::size_t>(from, 1); k < to; ++k) {
      const bool crosses = L.upward ? s[k - 1] < L.c && s[k] >= L.c : s[k - 1] >= L.c && s[k] < L.c;
      if (crosses) {
        found[i] = at(k, L.c);
        break;
      }
    }
  }
}

void EdgeSpeedEvents::update(const std::vector<double>& t, const std::vector<double>& X) {
  if (!smoothed_.update(t, X)) {
    scanned_ = 1;
    found_.fill(std::nullopt);
  }
  // Pairs of final samples: scanned once. Then the pairs that end in a
  // sample not yet final, for the levels not yet crossed.
  const std::size_t final_samples = smoothed_.final_samples();
  if (final_samples > scanned_) {
    scan(scanned_, final_samples, found_);
    scanned_ = final_samples;
  }
  now_ = found_;
  scan(scanned_, smoothed_.speed().speed.size(), now_);
}

std::vector<Event> EdgeSpeedEvents::events() const {
  std::vector<Event> events;
  for (std::size_t i = 0; i < kLevels; ++i)
    if (now_[i]) events.push_back({levels_[i].kind, *now_[i], levels_[i].label});
  return events;
}

void LiveRunEvents::reset(const Scene& scene) {
  scene_ = scene;
  edge_.emplace(scene.material.kappa);
}

std::vector<Event> LiveRunEvents::update(const std::vector<double>& t, const std::vector<double>& X,
                                         const ContactHistory* punch, const std::vector<double>* stick_edge) {
  if (!edge_) edge_.emplace(scene_.material.kappa);
  edge_->update(t, X);
  return with_other_events(edge_->events(), scene_, t, X, punch, stick_edge);
}

} // namespace indentlab
