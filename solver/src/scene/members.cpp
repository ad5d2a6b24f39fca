/// @file members.cpp
/// Scene's derived sizes: grid points, steps, time step, stability bound and
/// memory (scene.hpp).

#include <algorithm>

#include "indentlab/axisymmetric.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/stability.hpp"
#include "sizes.hpp"

namespace indentlab {

using scene_detail::clamp_to_int;
using scene_detail::points_along;
using scene_detail::steps_double;

int Scene::nx() const {
  const int half = clamp_to_int(points_along(grid.width, grid.dx));
  // Sliding: both sides of x = 0, the node at x = 0 once.
  return sliding() ? clamp_to_int(2.0 * half - 1.0) : half;
}
double Scene::x_origin() const {
  return sliding() ? -(clamp_to_int(points_along(grid.width, grid.dx)) - 1) * grid.dx : 0.0;
}
int Scene::ny() const {
  return clamp_to_int(points_along(grid.depth, grid.dx));
}
int Scene::steps() const {
  return std::max(1, clamp_to_int(steps_double(*this)));
}
double Scene::dt() const {
  return time.t_end / steps();
}
double Scene::courant_limit() const {
  const double kappa = material.kappa;
  if (geometry == Geometry::Axisymmetric && kappa > 0.0 && kappa <= 0.5) return axisym_courant_limit(kappa);
  if (scheme.surface == SurfaceScheme::Sbp && kappa > 0.0 && kappa <= 0.5) return sbp_courant_limit(kappa);
  return interior_courant_limit(kappa);
}
double Scene::memory_bytes() const {
  const double bytes_per_real = scheme.precision == Precision::Double ? 8.0 : 4.0;
  // u, v at two time levels plus two work arrays; surface histories are streamed.
  return (sliding() ? 2.0 : 1.0) * points_along(grid.width, grid.dx) * points_along(grid.depth, grid.dx) *
         bytes_per_real * 6.0;
}

} // namespace indentlab
