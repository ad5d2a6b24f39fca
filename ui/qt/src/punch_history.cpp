#include "indentlab/gui/punch_history.hpp"

#include <algorithm>

namespace indentlab::gui {

void PunchHistory::clear() {
  t_.clear();
  p_.clear();
  t_P_.clear();
  P_.clear();
  changes_.clear();
  touching_ = false;
}

void PunchHistory::append(const std::vector<double>& t, const std::vector<double>& p,
                          const std::vector<double>& t_P, const std::vector<double>& P) {
  const size_t n = std::min({t.size(), p.size(), t_P.size(), P.size()});
  for (size_t k = 0; k < n; ++k) {
    t_.push_back(t[k]);
    p_.push_back(p[k]);
    t_P_.push_back(t_P[k]);
    P_.push_back(P[k]);
    const bool loaded = P[k] > 0.0;
    // Contact ends at the first zero load after a positive one; it starts
    // (at the first touch, or again after a separation) at a positive load.
    if (loaded != touching_) {
      Change c;
      c.t = t_P[k];
      c.touching = loaded;
      const size_t m = t_.size();
      if (m >= 2 && t_[m - 1] > t_[m - 2]) c.speed = (p_[m - 1] - p_[m - 2]) / (t_[m - 1] - t_[m - 2]);
      changes_.push_back(c);
    }
    touching_ = loaded;
  }
}

const PunchHistory::Change* PunchHistory::lastChangeAt(double t) const {
  const Change* last = nullptr;
  for (const auto& c : changes_) {
    if (c.t > t + 1e-12) break;
    last = &c;
  }
  return last;
}

} // namespace indentlab::gui
