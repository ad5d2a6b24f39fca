/// @file path_selector.cpp
/// The measured choice of path (indentlab/path_selector.hpp).

#include "indentlab/path_selector.hpp"

namespace indentlab {

void PathSelector::record(Path p, double cells, double seconds) {
  if (p != current_ || cells <= 0 || seconds < 0) return;
  cells_ += cells;
  seconds_ += seconds;
  if (cells_ >= settings_.window_cells && seconds_ > 0) finish_window();
}

// A window of the current path is done: its rate replaces the last one of
// that path, and the next path follows. The two first windows measure each
// path once; after that the faster path runs exploit_windows windows and the
// other one window.
void PathSelector::finish_window() {
  rate_[index(current_)] = cells_ / seconds_;
  cells_ = seconds_ = 0;
  ++windows_;
  const double mine = rate_[index(best_)], theirs = rate_[index(other(best_))];
  if (theirs > 0 && theirs > mine * (1.0 + settings_.margin)) best_ = other(best_);
  if (rate_[index(other(current_))] == 0) {
    current_ = other(current_); // the first window of the other path
    return;
  }
  if (current_ != best_ || ++on_best_ >= settings_.exploit_windows) {
    // Leaving the path just measured again, or time to measure the other one.
    const bool probe = current_ == best_;
    current_ = probe ? other(best_) : best_;
    on_best_ = 0;
    return;
  }
}

} // namespace indentlab
