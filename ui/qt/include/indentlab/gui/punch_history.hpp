#pragma once
/// @file punch_history.hpp
/// The punch's side of a run as the GUI sees it
/// (docs/impact.md): per step the penetration p (d), the load P
/// ((lam+2mu) d) and the time the load refers to, t_P (d/c1; t - dt for the
/// default closure), exactly the run file's /series/p, /series/P and
/// /series/t_P; and the changes of contact found in them: contact ends at
/// the first sample of zero load after a positive one (the summary's
/// `contact_time`), and starts again at the next positive load (a punch
/// pushed back by a force lands again). No Qt, no VTK.

#include <cstddef>
#include <optional>
#include <vector>

namespace indentlab::gui {

class PunchHistory {
public:
  /// A change of contact at time t (the load's time t_P).
  struct Change {
    double t = 0;
    bool touching = false;       ///< true: the punch touches (first or again); false: it separates
    std::optional<double> speed; ///< punch speed p' there (c1), (p_k - p_{k-1}) / (t_k - t_{k-1})
  };

  /// Forget everything (a new run).
  void clear();
  /// Append the samples of one packet (equal lengths: t, p, t_P, P).
  void append(const std::vector<double>& t, const std::vector<double>& p, const std::vector<double>& t_P,
              const std::vector<double>& P);

  const std::vector<double>& t() const { return t_; }
  const std::vector<double>& penetration() const { return p_; }
  const std::vector<double>& loadTime() const { return t_P_; }
  const std::vector<double>& load() const { return P_; }
  size_t size() const { return t_.size(); }
  /// Every change of contact so far, in time order.
  const std::vector<Change>& changes() const { return changes_; }
  /// The last change at or before time t (nullptr: none yet).
  const Change* lastChangeAt(double t) const;

private:
  std::vector<double> t_, p_, t_P_, P_;
  std::vector<Change> changes_;
  bool touching_ = false;
};

} // namespace indentlab::gui
