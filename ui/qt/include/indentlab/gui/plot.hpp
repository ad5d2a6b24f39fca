#pragma once
/// @file plot.hpp
/// A light 2-D line plot drawn with QPainter: series
/// updated in place (no rebuild, one repaint), dashed or dotted reference
/// series, vertical event markers, axis ticks at 1-2-5 multiples with a
/// precision that follows the tick step, axis labels with units, an optional
/// reversed y axis (depth downwards) and a legend that wraps instead of
/// cutting its text.
///
/// Usage (a receiver trace with a pinned reference and arrival markers):
///
///     auto* plot = new Plot(tr("Receiver at (0.5, 0.3)"), tr("t c1 / d"), tr("u / d"));
///     PlotSeries* u = plot->addSeries(tr("u"), Qt::darkRed);
///     PlotSeries* ref = plot->addSeries(tr("u, reference"), Qt::darkRed, Qt::DashLine, 1.5);
///     plot->setMarkers({{0.58, tr("P"), QColor(0, 120, 90)}, {1.08, tr("S"), Qt::magenta}});
///     u->append({t, value});   // or u->replace(points): the plot repaints once, later
///
/// Ranges are automatic by default (nice-rounded to the tick step, kept while
/// the data fills them, so that the axes do not jump every frame) or fixed
/// with setXRange/setYRange. All coordinates are data units; nothing is
/// owned by the caller (series belong to their plot).
///
/// Redraw cost: what does not change between frames (the
/// layout, and the picture of the title, grid, ticks, tick labels, axis
/// labels and legend) is kept, a background pixmap rebuilt only when the
/// size, the ranges, the font, the markers or a style (title, labels, a
/// series' name, pen, visibility or legend entry) change; it holds the marker
/// lines and the static series (PlotSeries::setStatic) too. A repaint draws
/// that pixmap and then only the live curves, the marker labels and the frame. setBackgroundCache(false)
/// draws everything directly, the same picture (the tests compare them).
///
/// A live series that only grows (each change keeps its points, but perhaps
/// the last one, and adds some at its end: X(t), p(t), P(t) during a run,
/// thinned or not) is kept too, in a second pixmap, the trail: the
/// background with those curves stroked over it. A repaint restores the
/// background and strokes the curves again only in the columns the changed
/// points (gone and new) can colour, then draws the trail. The trail is the
/// same picture as the whole curves stroked at once (plot_trail.cpp says
/// why; test_plot_trail compares them); it is rebuilt with the background
/// and whenever such a series changes otherwise (a new run, a scrub back, a
/// new pen).

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <QColor>
#include <QList>
#include <QPen>
#include <QPixmap>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>

#include "indentlab/gui/drawn_text.hpp"

namespace indentlab::gui {

/// Tick positions and labels of one axis.
struct Ticks {
  double step = 0;             ///< spacing, a multiple 1, 2 or 5 of a power of ten (data units)
  std::vector<double> values;  ///< the multiples of step inside [lo, hi], ascending
  int exponent = 0;            ///< labels show value / 10^exponent (a multiple of 3; 0: none)
  int decimals = 0;            ///< digits after the point of every label (of the scaled values)
  std::vector<QString> labels; ///< one per value, same precision for all
};

/// Ticks for [lo, hi] with at most `max_intervals` steps between them
/// (indentlab::ui::axis_ticks, shared with the figure charts, with Qt labels): the
/// step is the smallest of 1, 2, 5 x 10^k that is at least (hi - lo) /
/// max_intervals. Labels carry exactly the decimals the step needs; values
/// of magnitude >= 1e4 or < 1e-2 are shown scaled by 10^exponent (exponent a
/// multiple of 3, named in the axis label). hi <= lo: no ticks.
Ticks nice_ticks(double lo, double hi, int max_intervals);

/// [lo, hi] widened to multiples of its nice_ticks step (for auto ranges);
/// an empty or inverted range is widened about its value.
std::array<double, 2> nice_range(double lo, double hi, int max_intervals);

class Plot;

/// One polyline of a plot: points in data units, drawn in order.
class PlotSeries {
public:
  const QString& name() const { return name_; }
  void setName(const QString& name);
  const QList<QPointF>& points() const { return points_; }
  qsizetype count() const { return points_.size(); }
  QPointF at(qsizetype i) const { return points_.at(i); }
  /// Replace the points in place (one repaint of the plot, later).
  void replace(QList<QPointF> points);
  void append(const QPointF& p);
  void clear();
  bool isVisible() const { return visible_; }
  void setVisible(bool visible);
  const QPen& pen() const { return pen_; }
  void setPen(const QPen& pen);
  /// Shown in the legend (default true; an invisible series never is).
  bool inLegend() const { return in_legend_; }
  void setInLegend(bool on);
  /// Counted by the automatic ranges (default true).
  bool fitsRange() const { return fits_range_; }
  void setFitsRange(bool on);
  /// Filled dots of this radius (pixels) at the points, in the pen's colour
  /// (default 0: none). With the pen style Qt::NoPen: dots only (a scatter).
  qreal pointRadius() const { return point_radius_; }
  void setPointRadius(qreal radius);
  /// Points that change rarely (a reference over the whole run): drawn into
  /// the plot's kept background with the grid, redrawn only when they (or
  /// the background) change. Only the series before the first live one (in
  /// drawing order, without dots) go there, so that the stacking of the
  /// curves is the same either way. Default false.
  bool isStatic() const { return static_; }
  void setStatic(bool on);

private:
  friend class Plot;
  explicit PlotSeries(Plot* plot) : plot_(plot) {}
  /// The points changed: their first `kept` are those before, of `before` points.
  void points_changed(qsizetype kept, qsizetype before);
  Plot* plot_;
  QString name_;
  QList<QPointF> points_;
  QPen pen_;
  bool visible_ = true, in_legend_ = true, fits_range_ = true, static_ = false;
  qreal point_radius_ = 0;
  bool grows_ = false;      // the last change kept every point but perhaps the last one, and lost none
  qsizetype unchanged_ = 0; // leading points unchanged since the plot's trail last drew them
};

/// A vertical line at x with a short label at its top (events, arrivals).
struct PlotMarker {
  double x = 0;
  QString label;
  QColor colour = QColor(90, 90, 90);
  Qt::PenStyle style = Qt::DashLine;
};

/// Where the marker labels go (pixels): each label is a box of its width and
/// `line_height` to the right of its line (pulled left at the right edge),
/// in the first row from the top of `area` where it overlaps no label placed
/// before it (markers taken by increasing x). Rows are stacked down to half
/// the height of `area` (or `rows` of them, if given); a label that finds no
/// free row there is not drawn (std::nullopt: its line still is). No two
/// returned boxes intersect, and every box lies inside `area`'s columns.
/// @param line_x   x of each marker's line, widget pixels (any order).
/// @param widths   width of each label's box, pixels (same length).
std::vector<std::optional<QRectF>> place_marker_labels(const std::vector<double>& line_x,
                                                       const std::vector<double>& widths, const QRectF& area,
                                                       double line_height,
                                                       std::optional<int> rows = std::nullopt);

class Plot : public QWidget {
public:
  Plot(const QString& title, const QString& x_label, const QString& y_label, QWidget* parent = nullptr);
  ~Plot() override;

  /// A new series (owned by the plot), drawn above the earlier ones.
  PlotSeries* addSeries(const QString& name, const QColor& colour, Qt::PenStyle style = Qt::SolidLine,
                        qreal width = 2.0);
  /// Remove and delete a series of this plot.
  void removeSeries(PlotSeries* series);
  std::vector<PlotSeries*> series() const;

  void setMarkers(std::vector<PlotMarker> markers);
  const std::vector<PlotMarker>& markers() const { return markers_; }

  /// Fixed ranges (auto off for that axis).
  void setXRange(double lo, double hi);
  void setYRange(double lo, double hi);
  /// Automatic ranges from the visible series (y: over the points inside the
  /// x range). `include` widens the automatic y range to contain it (e.g. 0).
  void setAutoX(bool on);
  void setAutoY(bool on, std::optional<double> include = std::nullopt);
  /// Forget the kept automatic ranges (a new run).
  void resetAutoRanges();
  /// Additional values the automatic y range holds (e.g. a reference's
  /// extent away from a singular point, whose own points do not fit the
  /// range); empty: none. Set again to the same values, nothing changes.
  void setYIncludes(std::vector<double> values);

  /// The user's view: the mouse wheel zooms about the cursor (over the data,
  /// both axes; over the x tick labels, x only; left of the data, y only),
  /// a drag pans, a double click returns to the automatic (or fixed) ranges.
  /// While zoomed or panned the ranges shown are the user's, whatever the
  /// data or setXRange/setYRange do; they stay across frames and runs.
  bool userView() const { return view_.has_value(); }
  /// Return to the automatic (or fixed) ranges (as a double click).
  void resetView();
  /// Zoom by `factor` (< 1: in) about the data point under widget position
  /// `at`, on the axes given (the wheel's action; tests).
  void zoomAt(QPointF at, double factor, bool zoom_x = true, bool zoom_y = true);
  /// Pan the view by a drag of `pixels` (the drag's action; tests).
  void panBy(QPointF pixels);
  /// The data point under a widget position (the inverse of toWidget).
  QPointF toData(const QPointF& widget);
  /// y grows downwards (depth): larger values lower on screen.
  void setYReversed(bool on);
  bool yReversed() const { return y_reversed_; }

  void setTitle(const QString& title);
  void setXLabel(const QString& label);
  void setYLabel(const QString& label);
  const QString& title() const { return title_; }

  /// Ranges and ticks as the next paint draws them (data units).
  std::array<double, 2> xRange();
  std::array<double, 2> yRange();
  Ticks xTicks();
  Ticks yTicks();
  /// The data rectangle in widget pixels, and where a data point is drawn
  /// (widget pixels), as the next paint lays them out (hit-testing, tests).
  QRectF dataRect();
  QPointF toWidget(const QPointF& data);
  /// Every text of the last paint (title, tick and axis labels, legend,
  /// marker labels), widget pixels, as drawn (layout tests).
  std::vector<DrawnText> drawnText() const;
  /// Paints so far (benchmarks, tests).
  long paints() const { return paints_; }
  /// Keep the layout and the background pixmap between repaints (default
  /// on); off: every repaint lays out and draws the axes, ticks and text
  /// again, as before the cache (tests, benchmarks).
  void setBackgroundCache(bool on);
  bool backgroundCache() const { return cache_on_; }
  /// Stroke the dense solid curves (five points or more to a device pixel
  /// column) thinned to the points their columns show (polyline_thin.hpp:
  /// the same extremes in every column, a few pixels some grey levels off
  /// Qt's stroke of every point), default on; off: every point (tests,
  /// benchmarks). Dashed and dotted curves are stroked whole either way.
  void setCurveThinning(bool on);
  bool curveThinning() const { return thin_curves_; }
  /// Times the layout was computed and the background pixmap drawn (tests:
  /// a range change rebuilds them, new points inside the ranges do not).
  long layoutBuilds() const { return layout_builds_; }
  long backgroundBuilds() const { return background_builds_; }
  /// Times the trail (the background with the growing curves) was drawn
  /// whole, and how many series it holds now (tests).
  long trailBuilds() const { return trail_builds_; }
  std::size_t trailSeries() const { return trail_series_.size(); }

  /// Something changed: repaint once, later (series call this themselves).
  void changed();

  /// Where the title, ticks, legend and data rectangle go (plot_layout.hpp,
  /// seen by the plot's own sources only).
  struct Layout;

  QSize sizeHint() const override { return {360, 260}; }
  QSize minimumSizeHint() const override { return {150, 140}; }

protected:
  void paintEvent(QPaintEvent* event) override;
  void changeEvent(QEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
  friend class PlotSeries;
  /// Everything the layout and the background depend on.
  struct CacheKey {
    int w = -1, h = -1;
    qreal dpr = 0;
    QString font;
    std::array<double, 2> x{}, y{};
    bool y_reversed = false;
    unsigned long style = 0, still = 0;
    bool operator==(const CacheKey&) const = default;
  };
  const Layout& layout_now();
  void update_ranges();
  /// A style changed (title, labels, a series' name, pen, visibility, legend): re-lay out.
  void restyled();
  void paint_background(QPainter& p, const Layout& L);
  /// The live series from `first` on, the dots, the marker labels and the frame.
  void paint_curves(QPainter& p, const Layout& L, size_t first);
  void paint_legend(QPainter& p, const Layout& L);
  struct Mapper;
  /// The lines of series_[from, to) (visible, two points or more), the
  /// painter clipped to `clip` (widget pixels); `thin`: the dense solid ones
  /// thinned to the painter's device pixel columns (polyline_thin.hpp).
  void draw_lines(QPainter& p, const Mapper& m, size_t from, size_t to, const QRectF& clip, bool thin);
  /// The end of the live series that go into the trail: series_[background_series_, end)
  /// are solid lines whose last change was an extension (or invisible).
  size_t trail_end() const;
  /// Bring the trail up to date with series_[background_series_, end) (the background current).
  void update_trail(const Layout& L, size_t end);

  QString title_, x_label_, y_label_;
  std::vector<std::unique_ptr<PlotSeries>> series_;
  std::vector<PlotMarker> markers_;
  bool auto_x_ = true, auto_y_ = true, y_reversed_ = false;
  std::optional<double> y_include_;
  std::vector<double> y_includes_;
  // home_x_, home_y_: the automatic (or fixed) ranges; x_, y_: the ranges
  // shown, the user's view_ (x0, x1, y0, y1) where one is set.
  std::array<double, 2> home_x_{0, 1}, home_y_{0, 1}, x_{0, 1}, y_{0, 1};
  std::optional<std::array<double, 4>> view_;
  bool dragging_ = false;
  QPointF drag_last_;
  bool have_auto_x_ = false, have_auto_y_ = false;
  bool ranges_dirty_ = true;
  long paints_ = 0;
  bool cache_on_ = true;
  bool thin_curves_ = true;
  unsigned long style_ = 0;      // bumped by restyled()
  unsigned long still_ = 0;      // bumped when the points of a static series or the markers change
  size_t background_series_ = 0; // series_[0, this) are drawn into the background
  std::unique_ptr<Layout> layout_;
  CacheKey layout_key_, background_key_;
  QPixmap background_;
  // The trail: background_ with the growing series stroked over it, as of
  // trail_series_ (where each one's points were drawn).
  struct TrailSeries {
    const PlotSeries* s;
    std::vector<double> x; // widget x of each point drawn (NaN: not finite)
  };
  QPixmap trail_;
  std::vector<TrailSeries> trail_series_;
  long trail_background_ = -1; // background_builds_ the trail was drawn on
  long trail_builds_ = 0;
  DrawnTextLog background_text_, curve_text_; // the texts of the background and of the last paint
  long layout_builds_ = 0, background_builds_ = 0;
};

} // namespace indentlab::gui
