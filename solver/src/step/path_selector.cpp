/// @file path_selector.cpp
/// The measured choice of path (indentlab/path_selector.hpp).

#include "indentlab/path_selector.hpp"

#include <algorithm>

namespace indentlab {

// Windows on the faster path between two measurements of the slower: the
// slower path's window costs (ratio - 1) windows of the faster's time, kept
// to probe_cost of it.
int PathSelector::exploit_windows() const {
  const double fast = rate_[index(best_)], slow = rate_[index(other(best_))];
  const double ratio = slow > 0 ? fast / slow : 1.0;
  const double wanted = (ratio - 1.0) / settings_.probe_cost;
  return static_cast<int>(
      std::clamp(wanted, static_cast<double>(settings_.exploit_windows),
                 static_cast<double>(std::max(settings_.exploit_windows, settings_.max_exploit_windows))));
}

void PathSelector::record(Path p, double cells, double seconds) {
  if (p != current_ || cells <= 0 || seconds < 0) return;
  cells_ += cells;
  seconds_ += seconds;
  const double window =
      current_ == best_ ? settings_.window_cells : settings_.probe_share * settings_.window_cells;
  if (cells_ >= window && seconds_ > 0) finish_window();
}

// A window of the current path is done: its rate replaces the last one of
// that path, and the next path follows. The two first windows measure each
// path once; after that the faster path runs exploit_windows windows and the
// other one window.
void PathSelector::finish_window() {
  const double rate = cells_ / seconds_;
  cells_ = seconds_ = 0;
  if (++windows_ <= settings_.warmup_windows) return;
  rate_[index(current_)] = rate;
  const double mine = rate_[index(best_)], theirs = rate_[index(other(best_))];
  if (theirs > 0 && theirs > mine * (1.0 + settings_.margin)) best_ = other(best_);
  if (rate_[index(other(current_))] == 0) {
    current_ = other(current_); // the first window of the other path
    return;
  }
  if (current_ != best_ || ++on_best_ >= exploit_windows()) {
    // Leaving the path just measured again, or time to measure the other one.
    const bool probe = current_ == best_;
    current_ = probe ? other(best_) : best_;
    on_best_ = 0;
    return;
  }
}

} // namespace indentlab
