// The window that follows a sliding punch (follow_view.hpp).

#include "indentlab/ui/follow_view.hpp"

namespace indentlab::ui {

std::optional<std::array<double, 2>> follow_window(const Frame& f, const ViewOptions& o) {
  if (!o.follow_punch || !f.whole_width()) return std::nullopt;
  const double w = o.follow_width > 0 ? o.follow_width : -f.x0;
  return std::array<double, 2>{f.punch_x - 0.5 * w, f.punch_x + 0.5 * w};
}

} // namespace indentlab::ui
