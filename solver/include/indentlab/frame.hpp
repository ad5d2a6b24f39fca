#pragma once
/// @file frame.hpp
/// A frame: the plain arrays that leave the solver for drawing (docs/method.md
/// section 5: scene -> solver -> frame -> drawing). Only the one field shown
/// plus the surface data; no Qt, no VTK. Owned by value; copied or swapped
/// under the hand-off lock.

#include <cstdint>
#include <vector>

#include "indentlab/field_kind.hpp"
#include "indentlab/scene.hpp"

namespace indentlab {

class Simulation;

/// A surface node's contact state under friction (docs/friction.md), as the
/// run file's /friction/state stores it: out of contact, sticking to the
/// punch, or slipping along it.
enum class NodeContact : std::uint8_t { Free = 0, Stick = 1, Slip = 2 };

/// The state of a node from its contact stress (in contact where
/// sigma_yy < 0) and the friction law's stick flag.
inline NodeContact node_contact(double sigma_yy, bool stick) {
  if (!(sigma_yy < 0.0)) return NodeContact::Free;
  return stick ? NodeContact::Stick : NodeContact::Slip;
}

struct Frame {
  int step = 0; ///< steps done
  double t = 0; ///< time (d/c1)
  int nx = 0, ny = 0;
  double h = 0; ///< grid spacing (d); node (i, j) is at x = x0 + i h, y = j h
  /// x of node 0 (d): 0 on the half domain x >= 0 (mirrored to draw); -width
  /// (rounded to the grid) when the punch slides and the run covers the whole
  /// width (docs/sliding.md), drawn as it is, never mirrored.
  double x0 = 0;
  double punch_x = 0;     ///< the punch's axis x_p(t) (d); 0 when it does not slide
  double punch_speed = 0; ///< the punch's horizontal speed U(t) (c1); 0 when it does not slide
  /// The contact region [contact_left, contact_right] in x (d): [-edge_subgrid,
  /// edge_subgrid] when the punch does not slide; both at punch_x without contact.
  double contact_left = 0, contact_right = 0;
  double kappa = 0.3;
  /// Plane strain (x, y) or axisymmetric (r, z): x is r, y is z, node i at r = i h.
  Geometry geometry = Geometry::Plane;
  FieldKind field = FieldKind::SigmaYY;
  std::vector<float> values; ///< the field, ny*nx, x fastest, from x0 (mirror to draw when x0 = 0)
  std::vector<double> sigma_yy, v, u, face; ///< surface, nx each (face: punch f(x_i, t))
  double edge = -1;                         ///< contact edge, grid node (d)
  double edge_subgrid = -1;                 ///< contact edge, sub-grid (d)
  double load = 0;                          ///< P(t) ((lam+2mu) d)
  double penetration = 0;                   ///< p(t) (d)
  int active_columns = 0, active_rows = 0;
  /// Friction runs only (empty for every other contact law): each surface
  /// node's state, nx values, and the shear sigma_xy(x_i, 0) the punch
  /// exerts, nx values ((lam+2mu), at the time of sigma_yy).
  std::vector<NodeContact> contact_state;
  std::vector<double> sigma_xy;
  /// Friction runs: x of the stick zone's edge (d); -1 when the centre does
  /// not stick or the run has no friction.
  double stick_edge = -1;
  /// True when the frame covers the whole width x in [x0, -x0] (a sliding run).
  bool whole_width() const { return x0 < 0; }
};

/// Fill a frame from the current state; computes the one field asked for.
void fill_frame(const Simulation& sim, FieldKind field, Frame& frame);

} // namespace indentlab
