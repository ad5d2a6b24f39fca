// The GUI of an axisymmetric run, under Xvfb:
//  - the geometry switch restarts the run on the axisymmetric engine (its
//    load is that of a Simulation of the r-z scene, not the plane one), with
//    the punch read in r (wedge -> cone); a combination the r-z engine does
//    not implement is refused with the scene's one-line message;
//  - sigma_tt (hoop stress) is in the field list for r-z only;
//  - the revolved 3-D view is offered for r-z only, renders, and keeps its
//    topology between frames;
//  - the plots' overlays equal Hertz's and Sneddon's formulas written out
//    here (E* = 4 kappa (1 - kappa), docs/method.md section 6.3);
//  - a saved r-z run (indentlab-batch) replays as r-z: its field list, its
//    frames' geometry, the 3-D view.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QSurfaceFormat>

#include "indentlab/frame.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/plots.hpp"
#include "indentlab/gui/scene_panel.hpp"
#include "indentlab/gui/speed_gauge.hpp"
#include "indentlab/gui/teach_tools.hpp"
#include "indentlab/gui/trace_plot.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/ui/offscreen.hpp"

#include "gui_harness.hpp"
#include "support/image_match.hpp"
#include "support/scratch_dir.hpp"

namespace {

using indentlab::gui::testing::open_window;
using indentlab::gui::testing::pump;
using namespace indentlab;

/// Choose the item with `data` in a panel's combo box as the user would.
void choose(QComboBox* box, int data) {
  const int idx = box->findData(data);
  ASSERT_GE(idx, 0);
  box->setCurrentIndex(idx);
  emit box->activated(idx);
  pump(50);
}

bool lists(QComboBox* box, FieldKind k) {
  return box->findData(static_cast<int>(k)) >= 0;
}

/// A small fig2: quick steps.
Scene small_fig2() {
  Scene s = scene_from_preset("fig2");
  s.grid.dx = 0.04;
  s.boundary.layer_cells = 15;
  validate(s);
  return s;
}

} // namespace

TEST(AxisymGui, GeometrySwitchRestartsOnTheAxisymmetricEngine) {
  auto w = open_window(small_fig2());
  auto* geometry = w->scenePanel()->findChild<QComboBox*>("geometry");
  ASSERT_NE(geometry, nullptr);
  choose(geometry, static_cast<int>(Geometry::Axisymmetric));
  const Scene& s = w->scenePanel()->scene();
  EXPECT_EQ(s.geometry, Geometry::Axisymmetric);
  EXPECT_EQ(s.punch.shape, PunchShape::Cone) << "the wedge's profile read in r";
  EXPECT_EQ(w->controller().scene().geometry, Geometry::Axisymmetric);
  ASSERT_TRUE(w->runSteps(8));
  const Frame* f = w->shownFrame();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->step, 8) << "the run restarted";
  EXPECT_EQ(f->geometry, Geometry::Axisymmetric);
  // The engine: the load is the r-z one, F = -2 pi Int sigma_zz r dr.
  Simulation axisym(s), plane([&] {
    Scene p = s;
    p.geometry = Geometry::Plane;
    return p;
  }());
  for (int k = 0; k < 8; ++k) {
    axisym.step();
    plane.step();
  }
  ASSERT_GT(axisym.load(), 0);
  EXPECT_NEAR(f->load, axisym.load(), 1e-12 * axisym.load());
  EXPECT_GT(std::fabs(f->load - plane.load()), 0.1 * axisym.load());
  // And back: plane strain again, the cone read as the wedge.
  choose(geometry, static_cast<int>(Geometry::Plane));
  EXPECT_EQ(w->scenePanel()->scene().punch.shape, PunchShape::Wedge);
  EXPECT_EQ(w->controller().scene().geometry, Geometry::Plane);
}

TEST(AxisymGui, CombinationTheEngineLacksIsRefusedWithItsMessage) {
  auto w = open_window(small_fig2());
  auto* panel = w->scenePanel();
  choose(panel->findChild<QComboBox*>("scheme.surface"), static_cast<int>(SurfaceScheme::Paper));
  ASSERT_EQ(panel->scene().scheme.surface, SurfaceScheme::Paper);
  auto* geometry = panel->findChild<QComboBox*>("geometry");
  choose(geometry, static_cast<int>(Geometry::Axisymmetric));
  EXPECT_NE(panel->lastError().indexOf("scheme.surface"), -1) << panel->lastError().toStdString();
  EXPECT_NE(panel->lastError().indexOf("axisymmetric"), -1) << panel->lastError().toStdString();
  EXPECT_EQ(panel->scene().geometry, Geometry::Plane);
  EXPECT_EQ(geometry->currentData().toInt(), static_cast<int>(Geometry::Plane)) << "the switch goes back";
  EXPECT_EQ(w->controller().scene().geometry, Geometry::Plane);
  ASSERT_TRUE(w->runSteps(2)) << "the run goes on";
}

TEST(AxisymGui, HoopStressIsOfferedForAxisymmetricOnly) {
  auto w = open_window(small_fig2());
  auto* field = w->findChild<QComboBox*>("field");
  ASSERT_NE(field, nullptr);
  EXPECT_FALSE(lists(field, FieldKind::SigmaTT));
  EXPECT_TRUE(lists(field, FieldKind::SigmaYY));
  Scene cone = scene_from_preset("indent_cone");
  cone.grid.dx = 0.05;
  w->setScene(cone);
  EXPECT_TRUE(lists(field, FieldKind::SigmaTT));
  w->setField(FieldKind::SigmaTT);
  ASSERT_TRUE(w->runSteps(3));
  EXPECT_EQ(w->shownFrame()->field, FieldKind::SigmaTT);
  // Back to plane strain while sigma_tt is shown: sigma_yy instead.
  w->setScene(small_fig2());
  EXPECT_FALSE(lists(field, FieldKind::SigmaTT));
  EXPECT_EQ(static_cast<FieldKind>(field->currentData().toInt()), FieldKind::SigmaYY);
  ASSERT_TRUE(w->runSteps(2));
  EXPECT_EQ(w->shownFrame()->field, FieldKind::SigmaYY);
}

TEST(AxisymGui, RevolvedViewForAxisymmetricOnlyRendersAndReusesItsTopology) {
  Scene cone = scene_from_preset("indent_cone");
  cone.grid.dx = 0.05;
  auto w = open_window(cone);
  gui::FieldView* view = w->fieldView();
  if (view->painterMode()) GTEST_SKIP() << "no OpenGL 3.2 context: the painter view has no 3-D";
  EXPECT_EQ(view->revolvedScene(), nullptr) << "built only when first shown";
  ASSERT_TRUE(w->setRevolvedView(true));
  ASSERT_NE(view->revolvedScene(), nullptr);
  for (int k = 0; k < 3; ++k)
    ASSERT_TRUE(w->runSteps(5));
  EXPECT_EQ(view->revolvedScene()->topology_builds(), 1);
  const QImage image = view->grabView();
  ASSERT_FALSE(image.isNull());
  const QRgb background = image.pixel(2, image.height() - 3);
  long differ = 0;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2)
      differ += image.pixel(x, y) != background;
  EXPECT_GT(static_cast<double>(differ) / ((image.width() / 2.0) * (image.height() / 2.0)), 0.1)
      << "blank 3-D view?";
  // Plane strain: no 3-D view.
  w->setScene(small_fig2());
  EXPECT_FALSE(view->revolved());
  EXPECT_FALSE(w->setRevolvedView(true));
}

// The painter fallback's revolved view (INDENTLAB_FIELD_GL=painter: the
// field view has no OpenGL context of its own) is rendered through OSMesa:
// checked against the exporter's revolved frame of the same state
// (indentlab-batch --view revolved, another process, the same step), within
// the difference measured between the two (the section of the painter,
// another picture, is far outside it).
TEST(AxisymGui, PainterModeShowsTheRevolvedViewAsTheExporterDraws) {
  Scene cone = scene_from_preset("indent_cone");
  cone.grid.dx = 0.05;
  const int steps = 20;
  cone.time.t_end = (steps + 0.5) * cone.dt(); // steps 0..21: a frame at 20
  validate(cone);
  setenv("INDENTLAB_FIELD_GL", "painter", 1);
  auto w = open_window(cone);
  unsetenv("INDENTLAB_FIELD_GL");
  gui::FieldView* view = w->fieldView();
  ASSERT_TRUE(view->painterMode());
  w->setField(FieldKind::SigmaYY);
  ASSERT_TRUE(w->setRevolvedView(true)) << "painter mode: no 3-D view through OSMesa";
  ASSERT_TRUE(w->runSteps(steps));
  pump(100);
  ASSERT_EQ(w->shownFrame()->step, steps);
  const QImage shown = view->grabView().convertToFormat(QImage::Format_RGBA8888);
  ui::RgbaImage painter{shown.width(), shown.height(), {}};
  for (int y = 0; y < shown.height(); ++y) {
    const uchar* row = shown.constScanLine(y);
    painter.rgba.insert(painter.rgba.end(), row, row + 4 * shown.width());
  }
  const indentlab::testing::ScratchDir dir("indentlab_painter_revolved");
  char t_end[64];
  std::snprintf(t_end, sizeof t_end, "%.17g", cone.time.t_end);
  const std::string cmd = std::string(INDENTLAB_BATCH_EXE) +
                          " --preset indent_cone --set grid.dx=0.05 --set time.t_end=" + t_end +
                          " --frames " + dir.string() + " --field sigma_yy --every " + std::to_string(steps) +
                          " --size " + std::to_string(shown.width()) + "x" + std::to_string(shown.height()) +
                          " --view revolved --quiet";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const ui::RgbaImage exported = ui::read_png((dir / "sigma_zz_00020.png").string());
  const ui::ImageDifference d = ui::compare_images(painter, exported);
  std::printf("painter revolved against the exporter's: %dx%d, mean abs %.3f, differing %.3f %%\n",
              painter.width, painter.height, d.mean_abs, 100 * d.differing_fraction);
  ASSERT_TRUE(d.same_size);
  image_match::expect_within_thresholds(d);
  // Control: the painter's section is another picture.
  ASSERT_TRUE(w->setRevolvedView(false));
  pump(50);
  const QImage section = view->grabView().convertToFormat(QImage::Format_RGBA8888);
  ui::RgbaImage sec{section.width(), section.height(), {}};
  for (int y = 0; y < section.height(); ++y) {
    const uchar* row = section.constScanLine(y);
    sec.rgba.insert(sec.rgba.end(), row, row + 4 * section.width());
  }
  const ui::ImageDifference c = ui::compare_images(sec, exported);
  std::printf("painter section against the exporter's revolved: mean abs %.3f, differing %.3f %%\n",
              c.mean_abs, 100 * c.differing_fraction);
  EXPECT_TRUE(image_match::beyond_thresholds(c)) << "the check does not tell the views apart";
}

TEST(AxisymGui, SavedRunReplaysAsAxisymmetric) {
  const indentlab::testing::ScratchDir dir("indentlab_axisym_gui");
  const std::string path = (dir / "run.h5").string();
  const std::string cmd =
      std::string(INDENTLAB_BATCH_EXE) +
      " --preset indent_cone --set grid.dx=0.05 --set time.t_end=1 --set output.snapshot_interval=0.25"
      " --set 'output.fields=[\"sigma_tt\",\"v\"]' --output " +
      path + " --quiet";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto w = open_window(small_fig2());
  ASSERT_TRUE(w->openRun(QString::fromStdString(path)));
  auto* field = w->findChild<QComboBox*>("field");
  EXPECT_TRUE(lists(field, FieldKind::SigmaTT));
  w->setField(FieldKind::SigmaTT);
  const Frame* f = w->shownFrame();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->geometry, Geometry::Axisymmetric);
  EXPECT_EQ(f->field, FieldKind::SigmaTT);
  float m = 0;
  for (float v : f->values)
    m = std::max(m, std::fabs(v));
  EXPECT_GT(m, 0) << "the snapshot's hoop stress";
  if (!w->fieldView()->painterMode()) {
    EXPECT_TRUE(w->setRevolvedView(true));
  }
  std::filesystem::remove(path);
}

namespace {

/// A frame of the given penetration on 101 surface nodes (h = 0.01).
Frame surface_frame(double p, double t) {
  Frame f;
  f.nx = 101;
  f.ny = 2;
  f.h = 0.01;
  f.t = t;
  f.geometry = Geometry::Axisymmetric;
  f.penetration = p;
  f.sigma_yy.assign(101, 0.0);
  f.v.assign(101, 0.0);
  f.u.assign(101, 0.0);
  f.face.assign(101, 0.0);
  return f;
}

} // namespace

TEST(AxisymGui, OverlaysAreHertzAndSneddon) {
  const double kappa = 0.3, Estar = 4 * kappa * (1 - kappa), pi = std::numbers::pi;
  gui::PlotPanel plots;
  // Paraboloid h = b r^2: Hertz with R = 1/(2b).
  Scene s;
  s.geometry = Geometry::Axisymmetric;
  s.material.kappa = kappa;
  s.punch.shape = PunchShape::Parabola;
  s.punch.b = 0.4;
  s.motion.V = 0.01;
  s.time.t_end = 2;
  plots.setScene(s);
  const double R = 1 / (2 * s.punch.b), p = 0.012;
  plots.showFrame(surface_frame(p, p / s.motion.V));
  const double a = std::sqrt(R * p), p0 = 2 * Estar * a / (pi * R);
  const auto& stress = plots.stressReferenceSeries()->points();
  ASSERT_GT(stress.size(), 100);
  EXPECT_TRUE(plots.stressReferenceSeries()->isVisible());
  int inside = 0;
  for (const QPointF& q : stress) {
    const double r = std::fabs(q.x());
    const double hertz = r < a ? -p0 * std::sqrt(1 - r * r / (a * a)) : 0.0;
    ASSERT_NEAR(q.y(), hertz, 1e-12 * p0) << "r = " << q.x();
    inside += r < a;
  }
  EXPECT_GT(inside, 50);
  // a(t) = sqrt(R V t) over the run.
  const auto& edge = plots.edgeReferenceSeries()->points();
  ASSERT_GT(edge.size(), 100);
  for (const QPointF& q : edge)
    ASSERT_NEAR(q.y(), std::sqrt(R * s.motion.V * q.x()), 1e-12) << "t = " << q.x();

  // The cone h = r tan_theta: Sneddon, a = 2 p / (pi tan_theta),
  // pressure (E* tan_theta / 2) arccosh(a / r).
  s.punch.shape = PunchShape::Cone;
  s.punch.tan_theta = 0.25;
  plots.setScene(s);
  plots.showFrame(surface_frame(p, p / s.motion.V));
  const double ac = 2 * p / (pi * s.punch.tan_theta);
  inside = 0;
  for (const QPointF& q : plots.stressReferenceSeries()->points()) {
    const double r = std::fabs(q.x());
    ASSERT_GT(r, 0) << "the tip is singular: no point there";
    const double sneddon = r < ac ? -0.5 * Estar * s.punch.tan_theta * std::acosh(ac / r) : 0.0;
    ASSERT_NEAR(q.y(), sneddon, 1e-12 * Estar) << "r = " << q.x();
    inside += r < ac;
  }
  EXPECT_GT(inside, 50);
  for (const QPointF& q : plots.edgeReferenceSeries()->points())
    ASSERT_NEAR(q.y(), 2 * s.motion.V * q.x() / (pi * s.punch.tan_theta), 1e-12) << "t = " << q.x();

  // Adhesive contact: the frictionless theories do not apply, nothing drawn.
  s.contact = ContactKind::Adhesive;
  plots.setScene(s);
  plots.showFrame(surface_frame(p, p / s.motion.V));
  EXPECT_FALSE(plots.stressReferenceSeries()->isVisible());
  EXPECT_FALSE(plots.edgeReferenceSeries()->isVisible());
}

// The readouts name what r-z measures: the contact radius a and its da/dt
// (the plane's contact edge X and alpha = dX/dt), the total force F (the
// plane's load per length P), in the gauge, the plots, the lesson panel and
// the SI readout (F in N, P in N/m).
TEST(AxisymGui, ReadoutsNameTheContactRadiusAndTheForce) {
  Scene cone = scene_from_preset("indent_cone");
  cone.grid.dx = 0.05;
  cone.units.material = "steel";
  cone.units.d = 0.01;
  auto w = open_window(cone);
  ASSERT_TRUE(w->runSteps(40));
  pump(100);
  auto* caption = w->findChild<QLabel*>("speed_caption");
  auto* readout = w->findChild<QLabel*>("speed_readout");
  auto* note = w->findChild<QLabel*>("lesson_speed_note");
  ASSERT_TRUE(caption && readout && note);
  auto has = [](const QString& text, const char* what) { return text.indexOf(QString::fromUtf8(what)) >= 0; };
  ASSERT_GT(w->shownFrame()->edge_subgrid, 0) << "no contact radius yet";
  EXPECT_EQ(caption->text().toStdString(), "Contact radius");
  EXPECT_TRUE(has(readout->text(), "da/dt = <b>")) << readout->text().toStdString();
  EXPECT_FALSE(has(readout->text(), "dX/dt")) << readout->text().toStdString();
  EXPECT_TRUE(has(w->speedGauge()->toolTip(), "contact radius, da/dt"));
  EXPECT_TRUE(has(note->text(), "slope of a(t)")) << note->text().toStdString();
  gui::PlotPanel* plots = w->plots();
  EXPECT_EQ(plots->plots()[2]->title().toStdString(), "Contact radius a(t)");
  EXPECT_EQ(plots->plots()[4]->title().toStdString(), "Force on the punch F(t)");
  EXPECT_EQ(plots->loadSeries()->name().toStdString(), "F");
  EXPECT_EQ(plots->edgeGeometricSeries()->name().toStdString(), "a0(t), geometric");
  const std::string csv = plots->csv();
  EXPECT_NE(csv.find("# sigma_zz(r,0,t): r, sigma_zz"), std::string::npos) << csv.substr(0, 200);
  EXPECT_NE(csv.find("# a(t): t, a"), std::string::npos);
  EXPECT_EQ(csv.find("X(t)"), std::string::npos);
  const QString si = w->teachTools()->siLabel()->text();
  EXPECT_TRUE(has(si, " · a = ") && has(si, " · F = ")) << si.toStdString();
  // The force's value and unit: up to the next " · " (or the end).
  const QString force =
      si.mid(si.indexOf(QString::fromUtf8(" · F = ")) + 7).section(QString::fromUtf8(" · "), 0, 0);
  EXPECT_TRUE(force.endsWith("N")) << "a force in N: " << si.toStdString();
  EXPECT_FALSE(has(si, "N/m")) << si.toStdString();
  QComboBox* component = w->teachTools()->tracePlot()->componentBox();
  EXPECT_EQ(component->itemText(0).toStdString(), "u_r (outward)");
  EXPECT_EQ(component->itemText(1).toStdString(), "u_z (into the solid)");
  auto* contact = w->scenePanel()->findChild<QComboBox*>("contact");
  ASSERT_NE(contact, nullptr);
  EXPECT_EQ(contact->itemText(0).toStdString(), "smooth (σrz = 0)");

  // Plane strain: the contact edge, alpha = dX/dt, P per length.
  Scene plane = small_fig2();
  plane.units.material = "steel";
  plane.units.d = 0.01;
  w->setScene(plane);
  ASSERT_TRUE(w->runSteps(20));
  pump(100);
  EXPECT_EQ(caption->text().toStdString(), "Contact edge");
  EXPECT_TRUE(has(readout->text(), "α = dX/dt")) << readout->text().toStdString();
  EXPECT_TRUE(has(note->text(), "slope of X(t)")) << note->text().toStdString();
  EXPECT_EQ(plots->plots()[4]->title().toStdString(), "Load on the punch P(t)");
  EXPECT_TRUE(has(w->teachTools()->siLabel()->text(), " · P = "))
      << w->teachTools()->siLabel()->text().toStdString();
  EXPECT_TRUE(has(w->teachTools()->siLabel()->text(), "N/m"));
  EXPECT_EQ(component->itemText(1).toStdString(), "v (into the solid)");
  EXPECT_EQ(contact->itemText(0).toStdString(), "smooth (σyx = 0)");
}
