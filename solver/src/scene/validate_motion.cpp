/// @file validate_motion.cpp
/// Validation of time and motion (validation.hpp).

#include "indentlab/error.hpp"
#include "text.hpp"
#include "validation.hpp"

namespace indentlab::scene_detail {

void check_time(const Scene& s) {
  check_range("time.t_end", s.time.t_end, 0.0, true, 1e4, false);
}

void check_motion(const Scene& s) {
  switch (s.motion.kind) {
  case MotionKind::Velocity: check_range("motion.V", s.motion.V, 0.0, true, 10.0, false); break;
  case MotionKind::Acceleration: check_range("motion.a", s.motion.a, 0.0, true, 100.0, false); break;
  case MotionKind::Table:
    check_table("motion.points", s.motion.points, "t", "p", "a motion table", false);
    if (s.motion.points.back().first < s.time.t_end)
      throw InputError("motion.points", "the table ends at t=" + fmt(s.motion.points.back().first) +
                                            " before time.t_end=" + fmt(s.time.t_end) +
                                            "; extend the table or shorten time.t_end");
    break;
  case MotionKind::Impact:
    // docs/impact.md: mass per unit length in rho d^2 (rho d^3 axisymmetric), V0 over c1 (strains of
    // order V0: linear elasticity wants V0 well below 1), force in (lam+2mu) d.
    check_range("motion.mass", s.motion.mass, 0.0, true, 1e6, false);
    check_range("motion.V0", s.motion.V0, 0.0, true, 1.0, false);
    check_range("motion.force", s.motion.force, 0.0, false, 1e4, false);
    break;
  }
  // Sliding (docs/sliding.md): U/c1 from 0 (today's punch on the whole
  // width) to 3 c1, well past the supersonic boundary c1.
  if (s.motion.U) check_range("motion.U", *s.motion.U, 0.0, false, 3.0, false);
}

} // namespace indentlab::scene_detail
