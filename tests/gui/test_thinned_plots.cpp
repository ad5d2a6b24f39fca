// The plots' curves thinned to their device pixel columns (Plot's curve
// thinning, polyline_thin.hpp) against the same plots stroking every point
// (Plot::setCurveThinning(false): Qt's stroke of every point, the picture
// before thinning; test_polyline_clip and test_plot_trail show that picture
// is Qt's stroke of the whole polylines). The curves are the presets' own:
// every preset run on its own grid and on the 4x finer one (the domain cut
// to what the waves reach by then), frames at two times shown in the live
// plots (contact stress, surface v, X(t) of every step), each plot at the
// sizes the window gives it, at device pixel ratios 1 and 2.
//  - The default grid (at most a few points to a column): the same pixels.
//  - The finer grid: per device column of the plot, at most
//    kFaintPerColumn pixels that differ by more than kFaintLevel grey levels
//    and kClearPerColumn by more than kClearLevel (1.25 times the measured).
//  - Each dense curve stroked alone: every pixel column's inked vertical
//    extent (half coverage) within the other picture's extents of the
//    columns within the pen's half width of it, to kExtentSlack pixels
//    (stroke_compare.hpp, extent_excess): a dropped extreme lies outside by
//    its height above the rest of the curve (a plant that dropped each
//    column's lowest point: 124 px, and the bounds above exceeded).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QLayout>
#include <QPen>

#include "gui_harness.hpp"
#include "indentlab/error.hpp"
#include "indentlab/frame.hpp"
#include "indentlab/gui/plot.hpp"
#include "indentlab/gui/plots.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "stroke_compare.hpp"

namespace {

using namespace indentlab;
namespace gt = indentlab::gui::testing;

/// A run of `s` to time min(t_end, its t_end), on its own grid (fine:
/// dx / 4), the domain cut to 1.1 t_end + 0.4 wide and t_end + 0.4 deep
/// where it validates (the waves reach no further by then): two frames, at
/// half of t_end and at its end, and X(t) of every step.
struct PresetRun {
  Scene scene;
  std::vector<Frame> frames;
  std::vector<double> t, X;
};

PresetRun run_scene(Scene s, double t_end, bool fine) {
  PresetRun r;
  if (fine) s.grid.dx /= 4;
  s.time.t_end = std::min(s.time.t_end, t_end);
  Scene cut = s;
  cut.grid.width = std::min(s.grid.width, 1.1 * s.time.t_end + 0.4);
  cut.grid.depth = std::min(s.grid.depth, s.time.t_end + 0.4);
  try {
    validate(cut);
    s = cut;
  } catch (const InputError&) { // a sliding punch needs its whole width
  }
  s.output.snapshot_interval = 0;
  r.scene = s;
  Simulation sim(s);
  for (int part = 1; part <= 2; ++part) {
    const int upto = sim.steps() * part / 2;
    sim.advance(upto - sim.step_index(), [&] {
      r.t.push_back(sim.time());
      r.X.push_back(sim.edge_subgrid());
    });
    Frame f;
    fill_frame(sim, FieldKind::SigmaYY, f);
    r.frames.push_back(std::move(f));
  }
  return r;
}

/// The sizes the window gives a plot (bench_gui --plots): 199 x 265 in a
/// 1280 x 720 window, 254 x 361 in 1500 x 950, 373 x 416 in 1920 x 1080.
const QSize kSizes[] = {{199, 265}, {254, 361}, {373, 416}};

QImage shot(gui::Plot* plot, qreal dpr, bool thinned) {
  plot->setCurveThinning(thinned);
  QImage img(static_cast<int>(plot->width() * dpr), static_cast<int>(plot->height() * dpr),
             QImage::Format_ARGB32_Premultiplied);
  img.setDevicePixelRatio(dpr);
  img.fill(Qt::white);
  plot->render(&img);
  return img;
}

/// `s` as its plot maps it (widget pixels), in the pieces its non-finite points split it into.
std::vector<QPolygonF> mapped(gui::Plot* plot, const gui::PlotSeries* s) {
  std::vector<QPolygonF> out(1);
  for (const QPointF& q : s->points()) {
    if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
      out.emplace_back();
      continue;
    }
    out.back().append(plot->toWidget(q));
  }
  return out;
}

/// Points per device column of the data rectangle, of the points in it.
double density(gui::Plot* plot, const gui::PlotSeries* s, qreal dpr) {
  const QRectF a = plot->dataRect();
  long n = 0;
  for (const auto& piece : mapped(plot, s))
    for (const QPointF& q : piece)
      n += q.x() >= a.left() && q.x() <= a.right();
  return static_cast<double>(n) / (a.width() * dpr);
}

/// The bounds on the finer grid, 1.25 times the largest measured over every
/// preset's frames, plot, size and device pixel ratio (this test's
/// printout): pixels beyond kFaintLevel 1.48 a device column at most
/// (slide_supersonic's X(t) at 199 px, its steps), beyond kClearLevel
/// 0.46 (the contact stress of fig4 and X(t) of the sliding presets, 199
/// px). No bound on the worst pixel: a step or a spike's flank
/// moved by part of a pixel changes a pixel by up to most of its contrast
/// (212 levels, measured).
constexpr double kFaintPerColumn = 1.85, kClearPerColumn = 0.58;

struct Worst {
  double faint = 0, clear = 0;
  int worst = 0;
  long extents = 0, changed_default = 0;
};

void compare_plots(gui::PlotPanel& panel, const std::string& what, bool fine, Worst& w) {
  const std::vector<gui::Plot*> plots = panel.plots();
  const std::vector<const gui::PlotSeries*> dense = {panel.stressSeries(), panel.displacementSeries(),
                                                     panel.edgeSeries()};
  for (size_t k = 0; k < 3; ++k) {
    gui::Plot* plot = plots[k];
    plot->setBackgroundCache(false); // everything drawn at the image's device pixel ratio
    for (QSize size : kSizes) {
      plot->resize(size);
      for (qreal dpr : {1.0, 2.0}) {
        const QImage exact = shot(plot, dpr, false), thin = shot(plot, dpr, true);
        const double columns = exact.width();
        const double faint =
            static_cast<double>(gt::pixel_difference(exact, thin, gt::kFaintLevel).over) / columns;
        const auto clear_difference = gt::pixel_difference(exact, thin, gt::kClearLevel);
        const double clear = static_cast<double>(clear_difference.over) / columns;
        const long changed = gt::differing_pixels(exact, thin);
        // The curve alone, black, stroked with every point and thinned: the extents.
        QPen pen = dense[k]->pen();
        pen.setColor(Qt::black);
        const QRectF clip = plot->dataRect().adjusted(-1, -1, 1, 1);
        long extents = 0;
        for (const QPolygonF& piece : mapped(plot, dense[k])) {
          if (piece.size() < 2) continue;
          const QImage e = gt::stroke_curve(piece, pen, size.width(), size.height(), dpr, clip, false);
          const QImage t = gt::stroke_curve(piece, pen, size.width(), size.height(), dpr, clip, true);
          extents = std::max<long>(extents, gt::extent_excess(e, t, gt::kInkLevel, gt::reach(pen, dpr)));
        }
        std::printf(
            "%s plot %zu %dx%d dpr %.0f: %.1f points/column, %ld pixels changed; a device column: %.2f "
            "beyond %d levels, %.2f beyond %d; worst %d; extent excess %ld px\n",
            what.c_str(), k, size.width(), size.height(), dpr, density(plot, dense[k], dpr), changed, faint,
            gt::kFaintLevel, clear, gt::kClearLevel, clear_difference.worst, extents);
        SCOPED_TRACE(what + ", plot " + std::to_string(k) + ", " + std::to_string(size.width()) +
                     " px, dpr " + std::to_string(dpr));
        EXPECT_LE(extents, gt::kExtentSlack) << "a column's extreme dropped";
        if (!fine) {
          EXPECT_EQ(changed, 0) << "the default grid's curves are stroked as before";
        }
        EXPECT_LE(faint, kFaintPerColumn);
        EXPECT_LE(clear, kClearPerColumn);
        w.changed_default += fine ? 0 : changed;
        w.faint = std::max(w.faint, faint);
        w.clear = std::max(w.clear, clear);
        w.worst = std::max(w.worst, clear_difference.worst);
        w.extents = std::max(w.extents, extents);
      }
    }
  }
}

/// `name`, or "bench_gui" for bench_gui's fig2 (the punch slowed to stay
/// within x <= 1 over a run to t = 2.5: the densest curves the window shows).
void check_preset(const std::string& name, bool fine, Worst& w) {
  Scene s = scene_from_preset(name == "bench_gui" ? "fig2" : name);
  double t_end = 1.0;
  if (name == "bench_gui") {
    t_end = s.time.t_end = 2.5;
    s.motion.V = std::min(s.motion.V, s.punch.tan_theta / t_end);
  }
  const PresetRun r = run_scene(s, t_end, fine);
  gui::PlotPanel panel;
  panel.layout()->setEnabled(false); // the plots keep the sizes they are given
  panel.setScene(r.scene);
  for (const Frame& f : r.frames) {
    panel.showFrame(f);
    const size_t n = static_cast<size_t>(std::upper_bound(r.t.begin(), r.t.end(), f.t + 1e-12) - r.t.begin());
    panel.setEdgeHistory(r.t, r.X, n);
    compare_plots(panel, name + (fine ? " fine" : " default") + " t " + std::to_string(f.t), fine, w);
  }
}

std::vector<std::string> names() {
  std::vector<std::string> n = preset_names();
  n.push_back("bench_gui");
  return n;
}

} // namespace

TEST(ThinnedPlots, PresetsCurvesOnTheDefaultGridAreStrokedAsBefore) {
  Worst w;
  for (const std::string& name : names())
    check_preset(name, false, w);
  std::printf("default grids: %ld pixels changed, extent excess %ld px\n", w.changed_default, w.extents);
}

TEST(ThinnedPlots, PresetsCurvesOnTheFinerGridDifferOnlyWithinTheBounds) {
  Worst w;
  for (const std::string& name : names())
    check_preset(name, true, w);
  std::printf("finer grids: a device column at most %.2f pixels beyond %d levels, %.2f beyond %d, worst %d; "
              "extent excess %ld px\n",
              w.faint, gt::kFaintLevel, w.clear, gt::kClearLevel, w.worst, w.extents);
}
