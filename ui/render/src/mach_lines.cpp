// The Mach fronts of a sliding punch (mach_lines.hpp).

#include "indentlab/ui/mach_lines.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace indentlab::ui {

std::vector<MachLine> mach_lines(const Frame& f) {
  std::vector<MachLine> lines;
  const double U = f.punch_speed;
  if (!f.whole_width() || f.t <= 0 || !(U > 0)) return lines;
  const double x_source = f.contact_right;
  for (const auto& [wave, c] : {std::pair{'P', 1.0}, std::pair{'S', std::sqrt(f.kappa)}}) {
    if (!(U > c)) continue;
    MachLine m;
    m.wave = wave;
    m.angle = std::asin(c / U);
    // The envelope of the circles c (t - tau) about U tau, 0 <= tau <= t.
    const double length = f.t * std::sqrt(U * U - c * c);
    const double dx = -std::cos(m.angle), dy = -std::sin(m.angle); // back and down
    m.from = {x_source, 0.0};
    m.to = {x_source + length * dx, length * dy};
    const double past = 0.03 * length + 0.02;
    m.label = {m.to[0] + past * dx, m.to[1] + past * dy};
    lines.push_back(m);
  }
  return lines;
}

std::string mach_label(const MachLine& line) {
  char text[32];
  std::snprintf(text, sizeof text, "%c  %.1f\u00b0", line.wave, line.angle * 180.0 / std::numbers::pi);
  return text;
}

} // namespace indentlab::ui
