#pragma once
/// @file speed_gauge.hpp
/// Readout of the contact-edge speed alpha = dX/dt (plane strain) or of the
/// contact radius's da/dt (axisymmetric) against cR, c2 and c1
/// (docs/method.md section 2): a scale with the three speeds marked and the
/// current speed as a marker coloured by its regime.

#include <cstddef>
#include <optional>
#include <vector>

#include <QColor>
#include <QFont>
#include <QRectF>
#include <QString>
#include <QWidget>

#include "indentlab/gui/drawn_text.hpp"

#include "indentlab/diagnostics.hpp"
#include "indentlab/scene.hpp"

namespace indentlab::gui {

/// The edge speed as the text readout shows it, with `decimals` digits after
/// the point: a speed that rounds to zero there prints as 0.0000 (never
/// "-0.0000") and reads "standing"; a negative one "receding"; any other the
/// regime's detail (regime_detail), in its colour (SpeedGauge::colour).
struct SpeedReadout {
  QString number; ///< e.g. "0.4021", "0.0000", "-0.0312"
  QString word;   ///< "standing", "receding", "sub-Rayleigh", ...
  QColor colour;
};
SpeedReadout speed_readout(double alpha, double kappa, int decimals = 4);

/// The edge speed (dX/dt, or da/dt in r-z) the readout shows at the newest
/// sample n - 1 of the edge history (t, X): the least-squares slope of X over
/// the newest samples [k0, n - 1], where k0 is the latest sample such that the
/// window lasts at least `min_window` (d/c1) AND X moved by at least one grid
/// cell `h` across it. Why a cell: the sub-grid edge is clamped to its grid
/// cell and stands still for a good part of each cell's passage (in
/// impact_sphere at d/37, 0.45 of the 1.4 d/c1 the edge took to cross the
/// 8th cell), so a window of fixed length reads 0 on those plateaus. The
/// window does not reach back past the start of the current contact (X < 0
/// before it) nor past a turn of X (a sample beyond which X would have gone
/// further one way than the window's ends differ by more than h/50: the
/// impact's maximum approach), so that the rebound reads "receding" at once.
/// Nothing (no speed) when X[n - 1] < 0 (no contact) or fewer than three
/// samples are in the window.
std::optional<double> live_edge_speed(const std::vector<double>& t, const std::vector<double>& X,
                                      std::size_t n, double h, double min_window);

class SpeedGauge : public QWidget {
  Q_OBJECT
public:
  explicit SpeedGauge(QWidget* parent = nullptr);
  void setMaterial(double kappa);
  /// What is measured: the contact edge X (plane strain) or the contact
  /// radius a (axisymmetric); names the caption, the symbol and the tooltip
  /// (geometry_words).
  void setSceneGeometry(Geometry geometry);
  /// "Contact edge" or "Contact radius".
  QString caption() const;
  /// "α = dX/dt" or "da/dt".
  QString speedSymbol() const;
  /// Current speed (nullopt: not known yet) and the reference where one applies.
  void setSpeed(std::optional<double> alpha, std::optional<double> reference);
  std::optional<double> speed() const { return alpha_; }
  Regime regime() const { return regime_; }
  /// Colour of each regime (also used by the text readout).
  static QColor colour(Regime regime);
  QSize sizeHint() const override { return {320, 56}; }

  /// Where the labels cR, c2, c1 under their marks are drawn (widget
  /// pixels), in that order: centred under the mark unless two would
  /// overlap, then each on the outer side of its own mark.
  std::vector<QRectF> markLabelRects() const;
  /// The texts of the last paint (the marks' labels), widget pixels (layout tests).
  const std::vector<DrawnText>& drawnText() const { return text_log_.items(); }

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  QFont markFont() const;
  double scaleEnd() const; // speed at the right end of the scale
  double kappa_ = 0.3, cR_ = 0, c2_ = 0;
  Geometry geometry_ = Geometry::Plane;
  std::optional<double> alpha_, reference_;
  Regime regime_ = Regime::SubRayleigh;
  DrawnTextLog text_log_;
};

} // namespace indentlab::gui
