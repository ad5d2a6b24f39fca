#pragma once
/// @file receivers.hpp
/// Receivers: points of the solid where u, v (and other fields) are sampled
/// every step, the seismograph habit of wave codes; and the predicted P, S
/// and Rayleigh arrival times there (docs/receivers.md).
///
/// Sampling is bilinear interpolation of the nodal values of
/// Simulation::node_value() on the cell that holds the point: with
/// x = (i0 + fx) h, y = (j0 + fy) h, 0 <= fx, fy <= 1,
///   f(x, y) = (1-fx)(1-fy) f[i0,j0] + fx (1-fy) f[i0+1,j0]
///           + (1-fx) fy f[i0,j0+1] + fx fy f[i0+1,j0+1],
/// so a receiver on a node records that node's value exactly.
/// Units as everywhere (docs/method.md section 2): x, y in d, t in d/c1.

#include <string>
#include <vector>

#include "indentlab/field_kind.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"

namespace indentlab {

/// Predicted first arrivals at a point (d/c1). The waves leave the contact
/// region, which starts at the punch axis (x = 0, y = 0) at t = 0 and whose
/// edge follows the geometric X0(t) (h(X0) = p(t), docs/method.md section 1).
/// A wave of speed c leaving the surface point (X0(s), 0) at time s reaches
/// (x, y) at s + sqrt((x - X0(s))^2 + y^2) / c; the arrival is the minimum
/// over s >= 0. While dX0/dt < c that minimum is at s = 0 (distance / c from
/// the axis); a supersonic edge (Fig. 4) gets there first, at X0(s) = x on
/// the surface. Rayleigh: the same with the horizontal distance |x - X0(s)|
/// and cR (a surface wave; below the surface it decays with depth).
struct Arrivals {
  double p = 0;        ///< P wave (c1 = 1)
  double s = 0;        ///< S wave (c2 = sqrt(kappa))
  double rayleigh = 0; ///< Rayleigh wave (cR)
};
Arrivals predicted_arrivals(const Scene& scene, double x, double y);

/// Bilinear sample of a field at (x, y) (0 <= x <= width, 0 <= y <= depth),
/// as described in the file comment. Out-of-range points are clamped to the grid.
double sample_field(const Simulation& sim, FieldKind kind, double x, double y);

/// Records the scene's receivers every step, in memory.
class ReceiverTraces {
public:
  /// Receivers and fields from scene.receivers and output.receiver_fields
  /// (u and v first, always).
  explicit ReceiverTraces(const Scene& scene);

  /// Append the samples of the current state (time sim.time()).
  void record(const Simulation& sim);
  /// The nodes record() reads (each field's, each receiver's nodes of
  /// nonzero weight), for Simulation::set_probes: then record() inside a
  /// blocked pass's on_step() samples each step as step() would.
  std::vector<Simulation::Probe> probes(const Simulation& sim) const;

  std::size_t count() const { return positions_.size(); }
  const PointTable& positions() const { return positions_; }
  const std::vector<FieldKind>& fields() const { return fields_; }
  const std::vector<Arrivals>& arrivals() const { return arrivals_; }
  /// Times of the samples (one per recorded step).
  const std::vector<double>& t() const { return t_; }
  /// Samples of field index f (into fields()): t().size() x count(),
  /// row-major (sample k of receiver r at k * count() + r).
  const std::vector<double>& values(std::size_t f) const { return values_[f]; }
  /// Samples of the last record() for field f, count() values.
  std::vector<double> last(std::size_t f) const;

private:
  PointTable positions_;
  std::vector<FieldKind> fields_;
  std::vector<Arrivals> arrivals_;
  std::vector<double> t_;
  std::vector<std::vector<double>> values_;
};

} // namespace indentlab
