#pragma once
/// @file full_plane.hpp
/// Plane strain over the whole width x in [-width, width], without the
/// symmetry line: the geometry of a sliding punch (docs/sliding.md), whose
/// contact is not symmetric about any fixed line. The plane's stencil, row
/// coefficients and SBP surface row (geometry/plane.hpp); the left ghost
/// column is clamped (zero) like the right one, every column has weight 1 and
/// each surface node carries the stress over h. Internal header.

#include "geometry/plane.hpp"

namespace indentlab {

struct FullPlaneGeometry : PlaneGeometry {
  /// The paper's closure is written for the half domain: not here.
  static constexpr bool paper_closure = false;
  /// The weights cover the whole domain.
  static constexpr double mirror = 1.0;
  /// Column 0 is the left far end: one-sided x-derivatives there, as at the right end.
  static constexpr bool symmetry_line = false;
  /// Column weight of the mass: 1 in every column (no half cell at a symmetry line).
  static double column_weight(int) { return 1.0; }
  /// Surface each node's contact stress acts on: h.
  static double surface_area(int, double h) { return h; }
  /// The left ghost column stays zero (a clamped node beyond column 0, as the
  /// right ghost beyond column nx - 1): nothing to write.
  template <typename Real> static void mirror_row(Real*, Real*) {}
};

} // namespace indentlab
