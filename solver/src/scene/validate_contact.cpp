/// @file validate_contact.cpp
/// Validation of the contact law's parameters (validation.hpp).

#include <cmath>
#include <string>

#include "indentlab/error.hpp"
#include "text.hpp"
#include "validation.hpp"

namespace indentlab::scene_detail {

void check_contact(const Scene& s) {
  if (s.contact != ContactKind::Friction) return;
  // Coulomb friction (docs/friction.md): |sigma_xy| <= mu |sigma_yy|, mu >= 0.
  // Finite: a large mu is the adhesive limit, reached once no node slips.
  check_finite("friction.mu", s.friction.mu);
  if (!(s.friction.mu >= 0.0))
    throw InputError("friction.mu", "friction.mu = " + fmt(s.friction.mu) + ": allowed range [0, inf)");
}

} // namespace indentlab::scene_detail
