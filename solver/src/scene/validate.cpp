/// @file validate.cpp
/// validate() (scene.hpp): the checks of validation.hpp in their order.

#include "indentlab/scene.hpp"
#include "validation.hpp"

namespace indentlab {

namespace scene_detail {

void check_all_finite(const Scene& s) {
  check_finite("material.kappa", s.material.kappa);
  check_finite("punch.tan_theta", s.punch.tan_theta);
  check_finite("punch.b", s.punch.b);
  check_table_finite("punch.points", s.punch.points);
  check_finite("punch.k", s.punch.k);
  check_finite("punch.n", s.punch.n);
  check_finite("punch.radius", s.punch.radius);
  check_finite("motion.V", s.motion.V);
  check_finite("motion.a", s.motion.a);
  check_table_finite("motion.points", s.motion.points);
  check_finite("motion.mass", s.motion.mass);
  check_finite("motion.V0", s.motion.V0);
  check_finite("motion.force", s.motion.force);
  if (s.motion.U) check_finite("motion.U", *s.motion.U);
  check_table_finite("motion.U", s.motion.U_table);
  check_finite("grid.dx", s.grid.dx);
  check_finite("grid.courant", s.grid.courant);
  check_finite("grid.width", s.grid.width);
  check_finite("grid.depth", s.grid.depth);
  check_finite("time.t_end", s.time.t_end);
  check_finite("output.snapshot_interval", s.output.snapshot_interval);
  check_table_finite("receivers", s.receivers);
  check_finite("units.d", s.units.d);
}

} // namespace scene_detail

std::vector<std::string> validate(const Scene& s) {
  using namespace scene_detail;
  std::vector<std::string> warnings;
  check_all_finite(s);
  check_material(s);
  check_punch(s);
  check_time(s);
  check_motion(s);
  check_contact(s);
  refuse_unsupported_combinations(s);
  check_sphere_clears_penetration(s);
  check_grid(s);
  check_scheme(s);
  check_boundary(s);
  check_output(s);
  check_units(s, warnings);
  check_receivers(s);
  check_memory(s);
  check_step_count(s);
  check_contact_region(s);
  far_boundary_warnings(s, warnings);
  return warnings;
}

} // namespace indentlab
