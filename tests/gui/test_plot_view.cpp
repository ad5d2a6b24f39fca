// The plots' ranges and the user's view of them: the contact-stress plot
// spans a few contact half-widths, X from the analytic references (relation
// (19)'s alpha t for the wedge, Hertz's a = sqrt(R p), Sneddon's a = 2 p /
// (pi tan_theta)), with the reference curve inside its y range; the surface
// plot spans the P front c1 t. Zoom, pan and reset through synthesized Qt
// mouse and wheel events, on every plot.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QWheelEvent>

#include "indentlab/analytic.hpp"
#include "indentlab/frame.hpp"
#include "indentlab/gui/plots.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"

namespace {

using namespace indentlab;

/// `preset` on a smaller grid (a faster test; the physics of the first
/// instants is that of the whole half-space), stepped to time t.
Frame frame_at(const char* preset, double t, Scene* out_scene, double dx = 0) {
  Scene s = scene_from_preset(preset);
  s.grid.width = std::min(s.grid.width, 3.0);
  s.grid.depth = std::min(s.grid.depth, 3.0);
  if (dx > 0) s.grid.dx = dx;
  s.time.t_end = t;
  validate(s);
  Simulation sim(s);
  while (!sim.finished())
    sim.step();
  Frame f;
  fill_frame(sim, FieldKind::SigmaYY, f);
  *out_scene = s;
  return f;
}

/// The contact half-width the references give at frame f (independent of
/// the plots' code: the formulas of the papers).
double reference_half_width(const Scene& s, const Frame& f) {
  const double kappa = s.material.kappa;
  if (s.geometry == Geometry::Plane)
    return *analytic::wedge_alpha(kappa, s.punch.tan_theta, s.motion.V) * f.t;
  if (s.punch.shape == PunchShape::Cone) return 2 * f.penetration / (std::numbers::pi * s.punch.tan_theta);
  return std::sqrt(s.punch.radius * f.penetration); // Hertz
}

void expect_contact_in_view(const char* preset, double t, double dx = 0) {
  SCOPED_TRACE(preset);
  Scene s;
  const Frame f = frame_at(preset, t, &s, dx);
  gui::PlotPanel panel;
  panel.setScene(s);
  panel.showFrame(f);
  gui::Plot* stress = panel.plots()[0];
  const double X = std::max(reference_half_width(s, f), f.edge_subgrid);
  ASSERT_GT(X, 3 * f.h) << "a contact of a few cells at least";
  const auto xr = stress->xRange();
  EXPECT_DOUBLE_EQ(xr[0], -xr[1]);
  EXPECT_GE(xr[1], gui::PlotPanel::kContactReach * X) << "the plot covers [-3X, 3X]";
  EXPECT_LE(xr[1], 2 * gui::PlotPanel::kContactReach * X) << "and not much more";
  EXPECT_LT(xr[1], 1.1 * f.t) << "narrower than the P front, the old range";
  // The reference curve, from the first node out, and the run's stress lie in the y range.
  const auto yr = stress->yRange();
  int ref_points = 0;
  for (const QPointF& q : panel.stressReferenceSeries()->points())
    if (std::fabs(q.x()) >= f.h && std::fabs(q.x()) <= xr[1]) {
      ++ref_points;
      EXPECT_GE(q.y(), yr[0]) << "x = " << q.x();
      EXPECT_LE(q.y(), yr[1]) << "x = " << q.x();
    }
  EXPECT_GT(ref_points, 50);
  EXPECT_TRUE(panel.stressReferenceSeries()->isVisible());
  // The reference's pressure fills a good part of the range: comparable by eye.
  double ref_min = 0;
  for (const QPointF& q : panel.stressReferenceSeries()->points())
    if (std::fabs(q.x()) >= f.h) ref_min = std::min(ref_min, q.y());
  EXPECT_GT(-ref_min, 0.3 * (yr[1] - yr[0]));
  // The surface plot: over the fronts.
  const auto vr = panel.plots()[1]->xRange();
  EXPECT_GE(vr[1], std::min(1.1 * f.t, (f.nx - 1) * f.h));
}

TEST(PlotView, ContactStressSpansTheContactWithRobinsonThompson) {
  expect_contact_in_view("fig2", 0.5, 0.02);
}

TEST(PlotView, TheRobinsonThompsonCurveIsRelation18AtEveryFrame) {
  // Two frames of one scene: the curve spans [-alpha t, alpha t] with alpha
  // the root of relation (19), and its points are (18) there.
  Scene s;
  const Frame early = frame_at("fig2", 0.3, &s, 0.02);
  const Frame late = frame_at("fig2", 0.5, &s, 0.02);
  gui::PlotPanel panel;
  panel.setScene(s);
  const double kappa = s.material.kappa, tan_t = s.punch.tan_theta;
  const double alpha = *analytic::wedge_alpha(kappa, tan_t, s.motion.V);
  for (const Frame* f : {&early, &late}) {
    panel.showFrame(*f);
    const auto& pts = panel.stressReferenceSeries()->points();
    ASSERT_GT(pts.size(), 100);
    double reach = 0;
    for (const QPointF& q : pts) {
      reach = std::max(reach, std::fabs(q.x()));
      EXPECT_EQ(q.y(), analytic::wedge_stress(kappa, tan_t, alpha, q.x(), f->t)) << "x = " << q.x();
    }
    EXPECT_DOUBLE_EQ(reach, alpha * f->t);
  }
}

// motion.V is checked only for a punch pressed at speed V and punch.tan_theta
// only for a wedge or a cone (validate): a press that follows a table with
// V = 0, and a parabola with tan_theta = 0, are valid scenes, and the panel
// takes them and their frames (relation (19), which needs both positive, is
// not theirs).
TEST(PlotView, TakesScenesWhoseVOrTanThetaIsNotUsed) {
  Scene table = scene_from_preset("fig2");
  table.motion.kind = MotionKind::Table;
  table.motion.points = {{0.0, 0.0}, {1.0, 0.02}};
  table.motion.V = 0;
  Scene parabola = scene_from_preset("fig2");
  parabola.punch.shape = PunchShape::Parabola;
  parabola.punch.tan_theta = 0;
  for (Scene s : {table, parabola}) {
    s.grid.dx = 0.04;
    s.grid.width = 2.0;
    s.grid.depth = 2.0;
    s.boundary.layer_cells = 12;
    s.time.t_end = 0.2;
    ASSERT_NO_THROW(validate(s));
    Simulation sim(s);
    while (!sim.finished())
      sim.step();
    Frame f;
    fill_frame(sim, FieldKind::SigmaYY, f);
    gui::PlotPanel panel;
    EXPECT_NO_THROW(panel.setScene(s)) << to_string(s.motion.kind) << ", " << to_string(s.punch.shape);
    EXPECT_NO_THROW(panel.showFrame(f)) << to_string(s.motion.kind) << ", " << to_string(s.punch.shape);
  }
}

TEST(PlotView, ContactStressSpansTheContactWithSneddon) {
  expect_contact_in_view("indent_cone", 3.0);
}

TEST(PlotView, ContactStressSpansTheContactWithHertz) {
  expect_contact_in_view("impact_sphere", 2.0);
}

void wheel(QWidget* w, QPointF at, int angle) {
  QWheelEvent e(at, w->mapToGlobal(at), QPoint(), QPoint(0, angle), Qt::NoButton, Qt::NoModifier,
                Qt::NoScrollPhase, false);
  QApplication::sendEvent(w, &e);
}

void mouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButtons held) {
  QMouseEvent e(type, at, w->mapToGlobal(at), Qt::LeftButton, held, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

TEST(PlotView, WheelZoomsAboutTheCursorDragPansDoubleClickResets) {
  Scene s;
  const Frame f = frame_at("fig2", 0.3, &s, 0.02);
  gui::PlotPanel panel;
  panel.resize(1200, 360);
  panel.setScene(s);
  std::vector<double> t{0.1, 0.2, 0.3}, X{0.02, 0.04, 0.06};
  panel.setEdgeHistory(t, X, 3);
  panel.show();
  panel.showFrame(f);
  QApplication::processEvents();
  for (gui::Plot* plot : {panel.plots()[0], panel.plots()[1], panel.plots()[2]}) {
    SCOPED_TRACE(plot->title().toStdString());
    const auto x0 = plot->xRange(), y0 = plot->yRange();
    const QRectF a = plot->dataRect();
    const QPointF at(a.left() + 0.3 * a.width(), a.top() + 0.6 * a.height());
    const QPointF under = plot->toData(at);
    wheel(plot, at, 120); // one notch in
    EXPECT_TRUE(plot->userView());
    const auto x1 = plot->xRange(), y1 = plot->yRange();
    EXPECT_NEAR(x1[1] - x1[0], 0.8 * (x0[1] - x0[0]), 1e-9 * (x0[1] - x0[0]));
    EXPECT_NEAR(y1[1] - y1[0], 0.8 * (y0[1] - y0[0]), 1e-9 * (y0[1] - y0[0]));
    // The point under the cursor stays there, to a pixel (the new tick
    // labels may move the data rectangle by whole pixels).
    const QPointF still = plot->toWidget(under);
    EXPECT_NEAR(still.x(), at.x(), 1.0);
    EXPECT_NEAR(still.y(), at.y(), 1.0);
    // Below the data (over the x tick labels): x only.
    wheel(plot, QPointF(at.x(), a.bottom() + 8), 120);
    EXPECT_NEAR(plot->xRange()[1] - plot->xRange()[0], 0.64 * (x0[1] - x0[0]), 1e-9 * (x0[1] - x0[0]));
    EXPECT_NEAR(plot->yRange()[1] - plot->yRange()[0], y1[1] - y1[0], 1e-9 * (y0[1] - y0[0]));
    // A drag of 60 px to the right: the data move with the mouse.
    const auto x2 = plot->xRange(), y2 = plot->yRange();
    const QPointF grab = plot->toData(at);
    mouse(plot, QEvent::MouseButtonPress, at, Qt::LeftButton);
    mouse(plot, QEvent::MouseMove, at + QPointF(30, 20), Qt::LeftButton);
    mouse(plot, QEvent::MouseMove, at + QPointF(60, 40), Qt::LeftButton);
    mouse(plot, QEvent::MouseButtonRelease, at + QPointF(60, 40), Qt::NoButton);
    const QPointF moved = plot->toWidget(grab);
    EXPECT_NEAR(moved.x(), at.x() + 60, 1.0) << "the grabbed point follows the mouse";
    EXPECT_NEAR(moved.y(), at.y() + 40, 1.0);
    EXPECT_NEAR(plot->xRange()[1] - plot->xRange()[0], x2[1] - x2[0], 1e-9 * (x0[1] - x0[0]));
    EXPECT_NE(plot->yRange()[0], y2[0]);
    // A new frame keeps the user's view; a double click returns to the automatic range.
    const auto kept = plot->xRange();
    panel.showFrame(f);
    EXPECT_EQ(plot->xRange(), kept);
    mouse(plot, QEvent::MouseButtonDblClick, at, Qt::LeftButton);
    EXPECT_FALSE(plot->userView());
    EXPECT_EQ(plot->xRange(), x0);
    EXPECT_EQ(plot->yRange(), y0);
  }
}

} // namespace
