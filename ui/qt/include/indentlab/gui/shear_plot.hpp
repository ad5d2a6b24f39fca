#pragma once
/// @file shear_plot.hpp
/// The fourth live plot of a friction run (docs/friction.md, "In the GUI"):
/// the surface shear sigma_xy(x, 0, t) the punch exerts (sigma_rz(r, 0, t)
/// in r-z), between the friction cone's bounds +-mu |sigma_yy| (dashed: a
/// node on them slips), with the stick zone's edge marked. Mirrored to x < 0
/// as the other surface curves: odd in x in plane strain (the shear changes
/// sign with x), even in r-z (the section at -r is the half-plane theta + pi).
/// Shown only for scenes with friction contact; other runs' frames carry no
/// shear and the plot stays hidden, costing nothing.

#include <QList>
#include <QPointF>

#include "indentlab/frame.hpp"
#include "indentlab/gui/plot.hpp"
#include "indentlab/scene.hpp"

namespace indentlab::gui {

class ShearPlot : public Plot {
public:
  explicit ShearPlot(QWidget* parent = nullptr);
  /// A new run: titles in the scene's geometry, mu, curves cleared; shown
  /// only with contact = friction (wanted()).
  void setScene(const Scene& scene);
  bool wanted() const { return wanted_; }
  /// The frame's shear, the cone's bounds and the stick edge's markers
  /// ("stick" at +-stick_edge; a whole-width frame's at the ends of its
  /// stick zone, ui::stick_run; none when nothing sticks).
  void showFrame(const Frame& frame);
  PlotSeries* shearSeries() const { return shear_; }
  PlotSeries* boundSeries() const { return bound_hi_; }

  /// A frame's surface values as a curve (x, value): mirrored to x < 0 with
  /// `sign` (value(-x) = sign value(x)); a whole-width frame's as it is.
  static QList<QPointF> mirroredCurve(const Frame& frame, const std::vector<double>& values, double sign);

private:
  bool wanted_ = false;
  double mu_ = 0;
  PlotSeries *shear_, *bound_hi_, *bound_lo_;
};

} // namespace indentlab::gui
