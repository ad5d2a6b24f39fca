/// @file validate_geometry.cpp
/// The combinations of geometry and scheme an engine does not implement,
/// refused here and nowhere else (validation.hpp).

#include <string>

#include "indentlab/error.hpp"
#include "validation.hpp"

namespace indentlab::scene_detail {

void refuse_unsupported_combinations(const Scene& s) {
  // Combinations the axisymmetric engine does not implement, refused here only.
  if (s.geometry == Geometry::Axisymmetric && s.scheme.surface != SurfaceScheme::Sbp)
    throw InputError("scheme.surface", "scheme.surface = " + std::string(to_string(s.scheme.surface)) +
                                           ": geometry = axisymmetric supports only sbp (the paper's "
                                           "closure is plane strain only)");
  // Friction is a law of the nodal contact of the SBP closure (docs/friction.md).
  if (s.contact == ContactKind::Friction && s.scheme.surface != SurfaceScheme::Sbp)
    throw InputError("scheme.surface", "scheme.surface = " + std::string(to_string(s.scheme.surface)) +
                                           ": contact = friction supports only sbp (the paper's closure "
                                           "has no friction law)");
  // The sliding punch: the plane's whole width with the SBP closure only.
  if (s.sliding() && s.geometry == Geometry::Axisymmetric)
    throw InputError("motion.U", "motion.U is set: a sliding punch needs geometry = plane (an axisymmetric "
                                 "punch cannot slide along its axis of symmetry); remove motion.U");
  if (s.sliding() && s.scheme.surface != SurfaceScheme::Sbp)
    throw InputError("scheme.surface", "scheme.surface = " + std::string(to_string(s.scheme.surface)) +
                                           ": a sliding punch (motion.U) supports only sbp");
}

} // namespace indentlab::scene_detail
