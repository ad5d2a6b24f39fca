/// @file validate_material.cpp
/// Validation of material and units (validation.hpp).

#include <cmath>

#include "indentlab/units.hpp"
#include "text.hpp"
#include "validation.hpp"

namespace indentlab::scene_detail {

void check_material(const Scene& s) {
  // Material (section 2): 0 < kappa <= 1/2 (lam >= 0).
  check_range("material.kappa", s.material.kappa);
}

void check_units(const Scene& s, std::vector<std::string>& warnings) {
  // Units (display only): a known material, a positive length scale.
  if (!s.units.material.empty()) {
    const MaterialData& m = material(s.units.material);
    if (std::abs(m.kappa() - s.material.kappa) > 1e-3 * m.kappa())
      warnings.push_back("units.material = " + m.name + " has (c2/c1)^2 = " + fmt(m.kappa()) +
                         " but material.kappa = " + fmt(s.material.kappa) +
                         "; SI values use its c1 and density; set material.kappa = " + fmt(m.kappa()) +
                         " to simulate it");
  }
  check_range("units.d", s.units.d);
}

} // namespace indentlab::scene_detail
