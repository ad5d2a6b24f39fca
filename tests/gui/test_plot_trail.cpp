// The plot's trail (plot.hpp, plot_trail.cpp): a live series that only grows
// (X(t) during a run) is kept stroked over the background, and a repaint
// strokes it again only in the columns its new points can colour. Checked
// here against the reference of the whole curve stroked at once (the plot
// with its caches off: everything drawn directly, every point stroked, as
// before the trail), pixel for pixel, after every frame of runs of 150
// frames: points added 1 to 40 at a time (noisy, with spikes: sharp joins),
// a second growing curve above the first, pens of 1 to 5 px with round and
// bevel joins, flat and round caps, a translucent one, the plot zoomed in
// (most of the curve beyond the ranges) and not, a gap (NaN) in the curve,
// a resize, a zoom and a scrub back in the middle of a run, and a long
// history thinned as the panel thins it (its last point replaced each
// frame). And that the
// trail is what draws (built once per background, not per frame), and that
// pens it cannot draw exactly (dashed, miter joins) are left out of it.

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <QImage>
#include <QPen>

#include "gui_harness.hpp"
#include "indentlab/gui/plot.hpp"

using indentlab::gui::testing::differing_pixels;

namespace {

using indentlab::gui::Plot;
using indentlab::gui::PlotMarker;
using indentlab::gui::PlotSeries;

/// A plot like the X(t) one: static dashed and dotted references, event
/// markers with labels, the growing curve and a second growing one above it.
struct EdgePlot {
  Plot plot{QStringLiteral("Contact edge X(t)"), QStringLiteral("t c1 / d"), QStringLiteral("X / d")};
  PlotSeries *ref, *geo, *edge, *stick;
  EdgePlot(bool cache, const QPen& pen) {
    plot.setBackgroundCache(cache);
    plot.resize(254, 361);
    plot.setAutoY(true, 0.0);
    plot.setXRange(0, 1);
    ref = plot.addSeries(QStringLiteral("α t (reference)"), QColor(40, 40, 40), Qt::DashLine, 1.5);
    geo = plot.addSeries(QStringLiteral("X0(t), geometric"), QColor(150, 150, 150), Qt::DotLine, 1.5);
    edge = plot.addSeries(QStringLiteral("X (sub-grid)"), QColor(20, 140, 60));
    edge->setPen(pen);
    stick = plot.addSeries(QStringLiteral("c, stick zone's edge"), QColor(0, 114, 178), Qt::SolidLine, 1.6);
    QList<QPointF> r, g;
    for (int k = 0; k <= 200; ++k) {
      r.append(QPointF(k / 200.0, 0.62 * k / 200.0));
      g.append(QPointF(k / 200.0, 0.45 * k / 200.0));
    }
    ref->replace(r);
    geo->replace(g);
    ref->setStatic(true);
    geo->setStatic(true);
    plot.setMarkers({{0.31, QStringLiteral("contact"), QColor("#ff7f0e"), Qt::SolidLine}});
  }
  QImage shot() { return plot.grab().toImage().convertToFormat(QImage::Format_ARGB32); }
};

/// A run's X(t) and c(t): `n` samples over t in [0, 1), noisy with spikes.
struct RunData {
  std::vector<QPointF> edge, stick;
  RunData(int n, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0, 1);
    for (int k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      double x = 0.6 * t + 0.01 * g(rng);
      if (k % 53 == 7) x += 0.15 * std::abs(g(rng));
      edge.push_back(QPointF(t, x));
      stick.push_back(QPointF(t, 0.3 * t + 0.004 * g(rng)));
    }
  }
};

QPen pen_of(double width, Qt::PenJoinStyle join, Qt::PenCapStyle cap, QColor colour = QColor(20, 140, 60)) {
  QPen pen(colour);
  pen.setWidthF(width);
  pen.setJoinStyle(join);
  pen.setCapStyle(cap);
  return pen;
}

struct Outcome {
  int frames = 0;
  long worst = 0; // differing pixels of the worst frame
};

/// The samples so far as the panel draws a long history: at most about
/// `most` points, every stride-th and the last (0: all of them).
QList<QPointF> thinned(const QList<QPointF>& all, qsizetype most) {
  if (most == 0) return all;
  const qsizetype n = all.size(), stride = std::max<qsizetype>(1, n / most);
  QList<QPointF> out;
  for (qsizetype k = 0; k < n; k += stride)
    out.append(all[k]);
  if (n > 0 && (n - 1) % stride != 0) out.append(all[n - 1]);
  return out;
}

/// Grows both plots' curves over a run, frame by frame, comparing each
/// frame's pictures. `events(frame, edge, stick)` may change the points so
/// far before both plots get them (and do to both plots what a user does).
/// `most`: the curves thinned (thinned()) as they grow.
template <class Events>
Outcome grow(EdgePlot& cached, EdgePlot& direct, const RunData& data, Events&& events, qsizetype most = 0) {
  Outcome out;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> step(1, 40);
  QList<QPointF> e, s;
  size_t k = 0;
  while (k < data.edge.size()) {
    const size_t next = std::min(data.edge.size(), k + static_cast<size_t>(step(rng)));
    for (; k < next; ++k) {
      e.append(data.edge[k]);
      s.append(data.stick[k]);
    }
    events(out.frames, e, s);
    for (EdgePlot* p : {&cached, &direct}) {
      p->edge->replace(thinned(e, most)); // as the panel does: the whole history so far, every frame
      p->stick->replace(thinned(s, most));
    }
    out.worst = std::max(out.worst, differing_pixels(cached.shot(), direct.shot()));
    ++out.frames;
  }
  return out;
}

void no_events(int, QList<QPointF>&, QList<QPointF>&) {}

} // namespace

TEST(PlotTrail, AGrowingCurveIsTheWholeCurveStrokedAtOnce) {
  const std::vector<QPen> pens{pen_of(2.0, Qt::RoundJoin, Qt::FlatCap), // the live curves' pen
                               pen_of(1.0, Qt::RoundJoin, Qt::FlatCap),
                               pen_of(1.6, Qt::RoundJoin, Qt::FlatCap),
                               pen_of(3.0, Qt::BevelJoin, Qt::FlatCap),
                               pen_of(5.0, Qt::RoundJoin, Qt::RoundCap),
                               pen_of(2.5, Qt::RoundJoin, Qt::FlatCap, QColor(20, 140, 60, 120))};
  int runs = 0;
  for (const QPen& pen : pens)
    for (const bool zoomed : {false, true}) {
      EdgePlot cached(true, pen), direct(false, pen);
      if (zoomed) // about the middle of the run, 6x in x and 3x in y: most points beyond the ranges
        for (EdgePlot* p : {&cached, &direct}) {
          p->plot.setYRange(0, 0.7);
          p->plot.zoomAt(p->plot.toWidget(QPointF(0.5, 0.3)), 1.0 / 6, true, false);
          p->plot.zoomAt(p->plot.toWidget(QPointF(0.5, 0.3)), 1.0 / 3, false, true);
        }
      const Outcome o = grow(cached, direct, RunData(1500, 11 + runs), no_events);
      EXPECT_EQ(o.worst, 0) << "pen " << pen.widthF() << " px, join " << pen.joinStyle() << ", cap "
                            << pen.capStyle() << ", alpha " << pen.color().alpha() << ", zoomed " << zoomed;
      EXPECT_GT(o.frames, 60);
      // The trail drew the frames: built again only with the background (a new automatic y range).
      EXPECT_EQ(cached.plot.trailSeries(), 2u);
      EXPECT_EQ(cached.plot.trailBuilds(), cached.plot.backgroundBuilds());
      EXPECT_LT(cached.plot.trailBuilds(), o.frames / 4);
      ++runs;
    }
  EXPECT_EQ(runs, 12);
}

TEST(PlotTrail, AResizeAZoomAScrubBackAndAGapRedrawItWhole) {
  EdgePlot cached(true, pen_of(2.0, Qt::RoundJoin, Qt::FlatCap)),
      direct(false, pen_of(2.0, Qt::RoundJoin, Qt::FlatCap));
  long builds_before_scrub = 0, builds_after_scrub = 0;
  size_t kept_at_scrub = 99;
  auto both = [&](auto&& f) {
    f(cached.plot);
    f(direct.plot);
  };
  const Outcome o =
      grow(cached, direct, RunData(1500, 3), [&](int frame, QList<QPointF>& e, QList<QPointF>& s) {
        if (frame == 10) both([](Plot& p) { p.resize(300, 330); });
        if (frame == 20) both([](Plot& p) { p.zoomAt(p.toWidget(QPointF(0.2, 0.1)), 0.5); });
        if (frame == 30) both([](Plot& p) { p.resetView(); });
        if (frame == 40) e.append(QPointF(e.back().x() + 1e-4, std::nan(""))); // the curve breaks there
        if (frame == 50) { // scrubbed back to half the run so far
          builds_before_scrub = cached.plot.trailBuilds();
          e.resize(e.size() / 2);
          s.resize(s.size() / 2);
        }
        if (frame == 51) kept_at_scrub = cached.plot.trailSeries();
        if (frame == 52) builds_after_scrub = cached.plot.trailBuilds();
      });
  EXPECT_EQ(o.worst, 0);
  EXPECT_GT(o.frames, 60);
  // The frame scrubbed back draws its curves directly, the next one draws the trail whole.
  EXPECT_EQ(kept_at_scrub, 0u);
  EXPECT_EQ(builds_after_scrub, builds_before_scrub + 1) << "the trail was not drawn whole after the scrub";
}

// A long history thinned as the panel thins it (every stride-th sample and
// the last, here to about 100 points): each frame replaces the last point;
// the stride's change replaces them all.
TEST(PlotTrail, AThinnedCurveWhoseLastPointMovesIsTheWholeCurve) {
  for (const bool zoomed : {false, true}) {
    EdgePlot cached(true, pen_of(2.0, Qt::RoundJoin, Qt::FlatCap)),
        direct(false, pen_of(2.0, Qt::RoundJoin, Qt::FlatCap));
    if (zoomed)
      for (EdgePlot* p : {&cached, &direct}) {
        p->plot.setYRange(0, 0.7);
        p->plot.zoomAt(p->plot.toWidget(QPointF(0.4, 0.25)), 0.25);
      }
    int kept = 0; // frames drawn through the trail (seen at the next frame)
    const Outcome o = grow(
        cached, direct, RunData(1500, 21),
        [&](int frame, QList<QPointF>&, QList<QPointF>&) {
          kept += frame > 0 && cached.plot.trailSeries() == 2;
        },
        100);
    EXPECT_EQ(o.worst, 0) << "zoomed " << zoomed;
    EXPECT_GT(kept, 0.7 * o.frames) << "of " << o.frames;
    // Drawn whole with the background and after each of the stride's 14 changes, not every frame.
    EXPECT_LE(cached.plot.trailBuilds(), cached.plot.backgroundBuilds() + 15);
    EXPECT_LT(cached.plot.trailBuilds(), o.frames / 2);
  }
}

// The last point replaced by points short of it (x back to the left): the
// columns it coloured are restored too.
TEST(PlotTrail, ALastPointReplacedShortOfItIsErased) {
  EdgePlot cached(true, pen_of(2.0, Qt::RoundJoin, Qt::FlatCap)),
      direct(false, pen_of(2.0, Qt::RoundJoin, Qt::FlatCap));
  QList<QPointF> e;
  for (int k = 0; k <= 40; ++k)
    e.append(QPointF(0.01 * k, 0.2 + 0.05 * std::sin(0.3 * k)));
  for (EdgePlot* p : {&cached, &direct})
    p->plot.setYRange(0, 0.7);
  long worst = 0;
  for (int frame = 0; frame < 3; ++frame) {
    if (frame == 1) e.append(QPointF(0.9, 0.6)); // far right
    if (frame == 2) {                            // that point gone, two short of it in its place
      e.back() = QPointF(0.45, 0.3);
      e.append(QPointF(0.5, 0.25));
    }
    for (EdgePlot* p : {&cached, &direct})
      p->edge->replace(e);
    worst = std::max(worst, differing_pixels(cached.shot(), direct.shot()));
  }
  EXPECT_EQ(worst, 0) << "the replaced point's stroke is left in the trail";
  EXPECT_EQ(cached.plot.trailSeries(), 1u);
  EXPECT_EQ(cached.plot.trailBuilds(), 1);
}

// Two changes between repaints (packets come faster than the redraws): the
// last four points moved, then one appended. The repaint must restore the
// columns of every point changed since the trail drew them, not only of
// those the last change replaced.
TEST(PlotTrail, ChangesBetweenTwoRepaintsAllCount) {
  EdgePlot cached(true, pen_of(2.0, Qt::RoundJoin, Qt::FlatCap)),
      direct(false, pen_of(2.0, Qt::RoundJoin, Qt::FlatCap));
  QList<QPointF> e;
  for (int k = 0; k <= 40; ++k)
    e.append(QPointF(0.01 * k, 0.2 + 0.05 * std::sin(0.3 * k)));
  for (EdgePlot* p : {&cached, &direct}) {
    p->plot.setYRange(0, 0.7);
    p->edge->replace(e);
  }
  EXPECT_EQ(differing_pixels(cached.shot(), direct.shot()), 0);
  for (qsizetype k = e.size() - 4; k < e.size(); ++k)
    e[k].ry() += 0.15;
  for (EdgePlot* p : {&cached, &direct})
    p->edge->replace(e);
  e.append(QPointF(0.45, 0.3));
  for (EdgePlot* p : {&cached, &direct})
    p->edge->replace(e);
  EXPECT_EQ(differing_pixels(cached.shot(), direct.shot()), 0) << "the points moved before the last change";
  EXPECT_EQ(cached.plot.trailSeries(), 1u);
  EXPECT_EQ(cached.plot.trailBuilds(), 1) << "drawn through the trail, not rebuilt";
}

TEST(PlotTrail, PensItCannotDrawExactlyStayOutOfTheTrail) {
  for (const QPen& pen : {QPen(QColor(20, 140, 60), 2.0, Qt::DashLine, Qt::FlatCap, Qt::RoundJoin),
                          QPen(QColor(20, 140, 60), 2.0, Qt::SolidLine, Qt::FlatCap, Qt::MiterJoin),
                          QPen(QColor(20, 140, 60), 2.0, Qt::SolidLine, Qt::SquareCap, Qt::RoundJoin)}) {
    EdgePlot cached(true, pen), direct(false, pen);
    const Outcome o = grow(cached, direct, RunData(300, 9), no_events);
    EXPECT_EQ(o.worst, 0);
    EXPECT_EQ(cached.plot.trailSeries(), 0u) << "the growing curve under it cannot be kept either";
  }
}

TEST(PlotTrail, CurvesThatChangeEveryFrameAreNotKept) {
  EdgePlot cached(true, pen_of(2.0, Qt::RoundJoin, Qt::FlatCap)),
      direct(false, pen_of(2.0, Qt::RoundJoin, Qt::FlatCap));
  for (int frame = 0; frame < 20; ++frame) {
    QList<QPointF> e;
    for (int k = 0; k <= 300; ++k)
      e.append(QPointF(k / 300.0, 0.3 + 0.2 * std::sin(10.0 * k / 300.0 + 0.3 * frame)));
    cached.edge->replace(e);
    direct.edge->replace(e);
    EXPECT_EQ(differing_pixels(cached.shot(), direct.shot()), 0) << frame;
  }
  EXPECT_EQ(cached.plot.trailSeries(), 0u);
  EXPECT_LE(cached.plot.trailBuilds(), 1); // the first frame extends an empty curve
}
