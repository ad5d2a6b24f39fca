/// @file validate_punch.cpp
/// Validation of the punch (validation.hpp).

#include <algorithm>

#include "indentlab/error.hpp"
#include "indentlab/punch.hpp"
#include "text.hpp"
#include "validation.hpp"

namespace indentlab::scene_detail {

void check_punch(const Scene& s) {
  // Punch (section 1); only the active shape's parameters are checked.
  switch (s.punch.shape) {
  case PunchShape::Wedge:
  case PunchShape::Cone: check_range("punch.tan_theta", s.punch.tan_theta); break;
  case PunchShape::Sphere: check_range("punch.radius", s.punch.radius); break;
  case PunchShape::Parabola: check_range("punch.b", s.punch.b); break;
  case PunchShape::Profile: check_table("punch.points", s.punch.points, "x", "h", "a profile"); break;
  case PunchShape::Power:
    if (!(s.punch.k > 0.0))
      throw InputError("punch.k", "punch.k = " + fmt(s.punch.k) + ": allowed range k > 0");
    check_range("punch.n", s.punch.n);
    break;
  }
}

void check_sphere_clears_penetration(const Scene& s) {
  if (s.punch.shape == PunchShape::Sphere) {
    double p_max = Punch(s).penetration(s.time.t_end);
    for (const auto& pt : s.motion.points)
      if (s.motion.kind == MotionKind::Table && pt.first <= s.time.t_end) p_max = std::max(p_max, pt.second);
    if (!(p_max < s.punch.radius))
      throw InputError("punch.radius", "punch.radius = " + fmt(s.punch.radius) +
                                           ": the sphere must be larger than the largest penetration p = " +
                                           fmt(p_max) + " before time.t_end");
  }
}

} // namespace indentlab::scene_detail
