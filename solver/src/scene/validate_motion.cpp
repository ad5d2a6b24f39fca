/// @file validate_motion.cpp
/// Validation of time and motion (validation.hpp).

#include "indentlab/error.hpp"
#include "text.hpp"
#include "validation.hpp"

namespace indentlab::scene_detail {

void check_time(const Scene& s) {
  check_range("time.t_end", s.time.t_end);
}

namespace {

// A table of U(t) (docs/sliding.md): from t = 0 to at least time.t_end, t
// increasing, every U in the constant U's range. The monotone cubic stays
// between neighbouring values, so U(t) keeps that range between the points.
void check_speed_table(const Scene& s) {
  const PointTable& t = s.motion.U_table;
  if (t.size() < 2)
    throw InputError("motion.U", "motion.U has " + std::to_string(t.size()) +
                                     " points: a table of U(t) needs at least 2 points [t, U]");
  if (t[0].first != 0.0)
    throw InputError("motion.U[0]",
                     "motion.U[0] = " + pair_text(t[0]) + ": a table of U(t) must start at t = 0");
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string k = "motion.U[" + std::to_string(i) + "]";
    if (i > 0 && !(t[i].first > t[i - 1].first))
      throw InputError(k, k + " = " + pair_text(t[i]) +
                              ": t must increase strictly (t = " + fmt(t[i - 1].first) + " before it)");
    const KeyRange& r = *key_range("motion.U");
    if (!(t[i].second >= r.lo && t[i].second <= r.hi))
      throw InputError(k, k + " = " + pair_text(t[i]) + ": U must be in the allowed range " +
                              range_text(r.lo, r.lo_open, r.hi, r.hi_open) + " (in c1)");
  }
  if (t.back().first < s.time.t_end)
    throw InputError("motion.U", "the table of U(t) ends at t=" + fmt(t.back().first) +
                                     " before time.t_end=" + fmt(s.time.t_end) +
                                     "; extend the table or shorten time.t_end");
}

} // namespace

void check_motion(const Scene& s) {
  switch (s.motion.kind) {
  case MotionKind::Velocity: check_range("motion.V", s.motion.V); break;
  case MotionKind::Acceleration: check_range("motion.a", s.motion.a); break;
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
    check_range("motion.mass", s.motion.mass);
    check_range("motion.V0", s.motion.V0);
    check_range("motion.force", s.motion.force);
    break;
  }
  // Sliding (docs/sliding.md): U/c1 from 0 (today's punch on the whole
  // width) to 3 c1, well past the supersonic boundary c1.
  if (s.motion.U) check_range("motion.U", *s.motion.U);
  if (!s.motion.U_table.empty()) check_speed_table(s);
}

} // namespace indentlab::scene_detail
