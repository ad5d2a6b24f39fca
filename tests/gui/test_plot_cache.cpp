// The plots' background cache (the plots re-laid out and
// re-drew their text every frame). A Plot keeps its layout and a pixmap of
// the title, grid, ticks, tick labels, axis labels and legend, and redraws
// only the curves, markers and frame per repaint. Checked here: the cached
// picture is pixel for pixel the picture drawn without the cache (the
// reference: everything drawn directly, as before the cache), after new
// points, after a range change, a style change and a resize; a range or
// style change rebuilds the pixmap (a stale one would show the old ticks and
// fail the comparison), new points inside the ranges and a style set again
// to what it is do not.

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>

#include "gui_harness.hpp"
#include "indentlab/gui/plot.hpp"

using indentlab::gui::testing::differing_pixels;

namespace {

using indentlab::gui::Plot;
using indentlab::gui::PlotMarker;
using indentlab::gui::PlotSeries;

/// A plot like the live ones: title, axis labels with units, a legend of
/// three entries (one long, wrapped), a dashed reference, dots, event
/// markers with labels, automatic y containing 0.
struct Fixture {
  Plot plot{QStringLiteral("Contact stress σzz(r, 0, t)"), QStringLiteral("r / d (mirrored)"),
            QStringLiteral("σzz / (λ+2μ)")};
  PlotSeries *num, *ref, *dots;
  explicit Fixture(bool cache, QSize size = {520, 300}) {
    plot.setBackgroundCache(cache);
    plot.resize(size);
    plot.setAutoY(true, 0.0);
    plot.setXRange(-1, 1);
    ref = plot.addSeries(QStringLiteral("Hertz −p0 √(1 − r²/a²), R = 0.2, a long legend entry that wraps"),
                         QColor(40, 40, 40), Qt::DashLine, 1.5);
    num = plot.addSeries(QStringLiteral("numerical"), QColor(200, 40, 40));
    dots = plot.addSeries(QStringLiteral("samples"), QColor(30, 90, 200), Qt::NoPen);
    dots->setPointRadius(2.5);
    plot.setMarkers({{-0.4, QStringLiteral("cR"), QColor("#ff7f0e"), Qt::SolidLine},
                     {0.3, QStringLiteral("c2"), QColor("#ff7f0e"), Qt::SolidLine}});
    curves(1.0, 0.0);
  }
  void curves(double amplitude, double phase) {
    QList<QPointF> a, b, c;
    for (int k = 0; k <= 200; ++k) {
      const double x = -1 + 2.0 * k / 200;
      a.append(QPointF(x, -amplitude * std::exp(-8 * x * x) * std::cos(3 * x + phase)));
      b.append(QPointF(x, -amplitude * std::exp(-8 * x * x)));
      if (k % 20 == 0) c.append(QPointF(x, -0.5 * amplitude * std::exp(-8 * x * x)));
    }
    num->replace(a);
    ref->replace(b);
    dots->replace(c);
  }
  QImage shot() { return plot.grab().toImage().convertToFormat(QImage::Format_ARGB32); }
};

TEST(PlotCache, CachedPictureIsThePictureDrawnDirectly) {
  Fixture cached(true), direct(false);
  const QImage first = cached.shot(), second = cached.shot(), ref = direct.shot();
  EXPECT_EQ(cached.plot.backgroundBuilds(), 1);
  EXPECT_EQ(direct.plot.backgroundBuilds(), 0);
  EXPECT_EQ(differing_pixels(first, ref), 0);
  EXPECT_EQ(differing_pixels(second, ref), 0) << "the kept pixmap drew another picture";
}

TEST(PlotCache, NewPointsInsideTheRangesKeepTheBackground) {
  Fixture cached(true), direct(false);
  cached.shot();
  const auto y0 = cached.plot.yRange();
  for (double phase : {0.3, 0.9, 1.7}) { // same amplitude: the kept automatic range holds
    cached.curves(1.0, phase);
    direct.curves(1.0, phase);
    // What the panel does every frame: styles set again to what they are.
    cached.ref->setVisible(true);
    cached.num->setName(QStringLiteral("numerical"));
    cached.plot.setTitle(cached.plot.title());
    const QImage a = cached.shot(), b = direct.shot();
    EXPECT_EQ(cached.plot.yRange(), y0);
    EXPECT_EQ(differing_pixels(a, b), 0) << phase;
  }
  EXPECT_EQ(cached.plot.backgroundBuilds(), 1) << "new points inside the ranges rebuilt the background";
  EXPECT_EQ(cached.plot.layoutBuilds(), 1);
}

TEST(PlotCache, ARangeChangeRebuildsTheBackground) {
  Fixture cached(true);
  const QImage before = cached.shot();
  const long builds = cached.plot.backgroundBuilds();
  // The data grows past the kept automatic y range: new ticks and labels.
  cached.curves(3.0, 0.0);
  const QImage after = cached.shot();
  EXPECT_EQ(cached.plot.backgroundBuilds(), builds + 1);
  Fixture direct(false);
  direct.curves(3.0, 0.0);
  EXPECT_EQ(cached.plot.yRange(), direct.plot.yRange());
  EXPECT_GT(differing_pixels(before, after), 0);
  EXPECT_EQ(differing_pixels(after, direct.shot()), 0) << "stale background after an automatic range change";
  // A fixed x range moved (the surface plots' x axis follows the wave front).
  cached.plot.setXRange(-2, 2);
  direct.plot.setXRange(-2, 2);
  EXPECT_EQ(differing_pixels(cached.shot(), direct.shot()), 0) << "stale background after setXRange";
  cached.plot.setYRange(-5, 1);
  direct.plot.setYRange(-5, 1);
  EXPECT_EQ(differing_pixels(cached.shot(), direct.shot()), 0) << "stale background after setYRange";
  EXPECT_EQ(cached.plot.backgroundBuilds(), builds + 3);
}

TEST(PlotCache, StyleAndSizeChangesRebuildTheBackground) {
  Fixture cached(true), direct(false);
  cached.shot();
  auto both = [&](auto&& change) {
    change(cached);
    change(direct);
    return differing_pixels(cached.shot(), direct.shot());
  };
  EXPECT_EQ(both([](Fixture& f) { f.plot.setTitle(QStringLiteral("Contact radius a(t)")); }), 0);
  EXPECT_EQ(both([](Fixture& f) { f.plot.setYLabel(QStringLiteral("a / d")); }), 0);
  EXPECT_EQ(both([](Fixture& f) { f.num->setName(QStringLiteral("a (sub-grid)")); }), 0);
  EXPECT_EQ(both([](Fixture& f) { f.ref->setVisible(false); }), 0); // leaves the legend
  EXPECT_EQ(both([](Fixture& f) { f.num->setPen(QPen(Qt::darkGreen, 3)); }), 0);
  EXPECT_EQ(both([](Fixture& f) { f.plot.setYReversed(true); }), 0);
  EXPECT_EQ(both([](Fixture& f) { f.plot.resize(700, 240); }), 0);
  QFont big = cached.plot.font();
  big.setPointSizeF(big.pointSizeF() * 1.6); // presenter mode's larger fonts
  EXPECT_EQ(both([&](Fixture& f) { f.plot.setFont(big); }), 0);
  EXPECT_EQ(cached.plot.backgroundBuilds(), 9);
}

// A static series (a reference over the whole run) is drawn into the
// background below the live curves: the same picture as drawn directly, kept
// while only the live curves change, rebuilt when its own points or the
// markers change.
TEST(PlotCache, StaticSeriesAndMarkersGoIntoTheBackground) {
  Fixture cached(true), direct(false);
  cached.ref->setStatic(true);
  direct.ref->setStatic(true);
  EXPECT_EQ(differing_pixels(cached.shot(), direct.shot()), 0);
  const long builds = cached.plot.backgroundBuilds();
  for (double phase : {0.4, 1.1}) { // the live curves move, the reference stays
    QList<QPointF> a;
    for (int k = 0; k <= 200; ++k) {
      const double x = -1 + 2.0 * k / 200;
      a.append(QPointF(x, -std::exp(-8 * x * x) * std::cos(3 * x + phase)));
    }
    cached.num->replace(a);
    direct.num->replace(a);
    EXPECT_EQ(differing_pixels(cached.shot(), direct.shot()), 0) << phase;
  }
  EXPECT_EQ(cached.plot.backgroundBuilds(), builds);
  // The reference itself changes: a stale background would show the old one.
  QList<QPointF> flat;
  for (int k = 0; k <= 20; ++k)
    flat.append(QPointF(-1 + 0.1 * k, -0.6));
  cached.ref->replace(flat);
  direct.ref->replace(flat);
  EXPECT_EQ(differing_pixels(cached.shot(), direct.shot()), 0) << "stale static series";
  EXPECT_EQ(cached.plot.backgroundBuilds(), builds + 1);
  // New markers (events found): their lines are in the background.
  const std::vector<PlotMarker> m{{0.6, QStringLiteral("c1"), QColor("#ff7f0e"), Qt::SolidLine}};
  cached.plot.setMarkers(m);
  direct.plot.setMarkers(m);
  EXPECT_EQ(differing_pixels(cached.shot(), direct.shot()), 0) << "stale marker lines";
  EXPECT_EQ(cached.plot.backgroundBuilds(), builds + 2);
}

// A live series still empty at the first repaint (X(t) before the first
// step: the references are static, the run's curve comes later, with no new
// layout): its points are drawn when they come.
TEST(PlotCache, ALiveSeriesEmptyAtFirstIsDrawnWhenItsPointsCome) {
  Fixture cached(true), direct(false);
  for (Fixture* f : {&cached, &direct}) {
    f->plot.setYRange(-1.2, 0.6); // fixed: the new points bring no new layout
    f->ref->setStatic(true);
    f->num->clear();
    f->dots->clear();
  }
  EXPECT_EQ(differing_pixels(cached.shot(), direct.shot()), 0);
  QList<QPointF> pts; // the live curve alone (the static reference unchanged)
  for (int k = 0; k <= 200; ++k) {
    const double x = -1 + 2.0 * k / 200;
    pts.append(QPointF(x, -std::exp(-8 * x * x) * std::cos(3 * x)));
  }
  cached.num->replace(pts);
  direct.num->replace(pts);
  const QImage a = cached.shot(), b = direct.shot();
  EXPECT_EQ(differing_pixels(a, b), 0) << "the live curve is missing";
  long red = 0; // the live curve's colour, 200, 40, 40
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      red += a.pixel(x, y) == qRgb(200, 40, 40);
  EXPECT_GT(red, 100);
}

} // namespace
