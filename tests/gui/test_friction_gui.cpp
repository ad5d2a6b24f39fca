// Friction in the GUI (docs/friction.md, "In the GUI"), against the run file
// of the same scene run headless by indentlab-batch (its /friction group:
// each node's state and the surface shear, written by the solver's recorder):
//  - the contact bar's colour at each node's centre, in the window's view
//    (painted) and in a VTK view of the same frame, is the state the file
//    holds for that node at that step, node by node, in both geometries (a
//    slow wedge and a slow cone with mu = 0.3: the centre sticks, the rim
//    slips, both states are asserted present);
//  - the fourth plot's curve is the file's surface shear, mirrored (odd in x
//    in plane strain, even in r), the stick edge marked at +-c, and it is
//    drawn: the plot's pixels at its sticking nodes are the curve's colour;
//  - the run replayed from the file shows the same frame (states, shear,
//    stick edge: equal), the same bar colours node by node and the same
//    shear curve;
//  - a smooth run's frame carries no states and its window no shear plot;
//  - a sliding run replayed draws its contact between the /sliding group's
//    ends, the live run's own, not about the punch's axis.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QImage>
#include <QLineEdit>
#include <QSurfaceFormat>

#include "indentlab/frame.hpp"
#include "indentlab/gui/drawn_text.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/plots.hpp"
#include "indentlab/gui/scene_panel.hpp"
#include "indentlab/gui/shear_plot.hpp"
#include "indentlab/output.hpp"
#include "indentlab/replay.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/ui/contact_bar.hpp"

#include "gui_harness.hpp"
#include "support/scratch_dir.hpp"

namespace {

using indentlab::gui::testing::open_window;
using namespace indentlab;
using gui::FieldView;

std::string temp_path(const std::string& name) {
  return (indentlab::testing::scratch_dir_for_test("indentlab_friction_gui") / name).string();
}

/// A slow punch pressed with friction mu = 0.3 on a coarse grid to t = 1.2:
/// the wedge of Fig. 2 (plane) or a cone (tan_theta 0.2, V = 0.05, r-z).
Scene friction_scene(Geometry g) {
  Scene s;
  s.name = "friction_gui";
  s.geometry = g;
  s.contact = ContactKind::Friction;
  s.friction.mu = 0.3;
  s.grid.dx = 0.02;
  s.grid.width = s.grid.depth = 1.0;
  s.boundary.layer_cells = 10;
  s.time.t_end = 1.2;
  if (g == Geometry::Axisymmetric) {
    s.punch.shape = PunchShape::Cone;
    s.punch.tan_theta = 0.2;
    s.motion.V = 0.05;
  }
  validate(s);
  return s;
}

/// The scene run headless by indentlab-batch; its run file read back.
RunFile run_headless(const Scene& s, const std::string& h5) {
  const std::string json = temp_path(s.name + ".json");
  {
    std::ofstream out(json);
    out << scene_to_json_text(s);
  }
  const std::string cmd = std::string(INDENTLAB_BATCH_EXE) + " " + json + " --output " + h5 + " --quiet";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::filesystem::remove(json);
  return read_run_file(h5);
}

void remove_run(const std::string& h5) {
  std::filesystem::remove(h5);
  std::filesystem::remove(h5.substr(0, h5.size() - 3) + ".xdmf");
}

/// The state a drawn pixel shows: the colour of stick or of slip (within
/// 40 levels in each channel), else Free (no bar there).
NodeContact drawn_state(const QImage& image, QPointF at) {
  const QColor c =
      image.pixelColor(static_cast<int>(std::floor(at.x())), static_cast<int>(std::floor(at.y())));
  for (NodeContact s : {NodeContact::Stick, NodeContact::Slip}) {
    const auto rgb = ui::contact_state_colour(s);
    if (std::abs(c.red() - 255 * rgb[0]) <= 40 && std::abs(c.green() - 255 * rgb[1]) <= 40 &&
        std::abs(c.blue() - 255 * rgb[2]) <= 40)
      return s;
  }
  return NodeContact::Free;
}

/// The file's state of node i at stored step `row`.
NodeContact file_state(const RunFile& f, size_t row, int i) {
  return static_cast<NodeContact>(
      static_cast<int>(f.state[row * static_cast<size_t>(f.nx) + static_cast<size_t>(i)]));
}

/// The colour drawn at each node's centre on the face (x_i, depth f_i), both
/// sides of the axis (a whole-width frame's nodes at x0 + i h), against the
/// file's state; nodes out of contact are checked for no bar only away from
/// the contact's ends (within half a cell of an end the bar may cover them).
/// `both`: the centre sticks and the rim slips, at least 3 nodes each.
/// Returns the state drawn at each node shown (by signed index: -i at -x_i),
/// for the replay's comparison.
std::map<int, int> expect_bar_is_file_state(FieldView& view, const Frame& f, const RunFile& file, size_t row,
                                            const char* what, bool both = true) {
  const QImage image = view.grabView();
  const bool whole = f.whole_width();
  const double left = whole ? f.contact_left : -f.edge_subgrid,
               right = whole ? f.contact_right : f.edge_subgrid;
  std::map<int, int> seen; // signed node index -> state drawn
  int stick = 0, slip = 0;
  for (int k = whole ? 0 : 1 - f.nx; k < f.nx; ++k) {
    const int i = std::abs(k);
    const double x = whole ? f.x0 + k * f.h : k * f.h;
    if (!view.worldAt(view.widgetAt(x, 0.01))) continue; // outside the view
    const NodeContact want = file_state(file, row, i);
    const NodeContact got = drawn_state(image, view.widgetAt(x, f.face[static_cast<size_t>(i)]));
    seen[k] = static_cast<int>(got);
    if (want == NodeContact::Free && std::min(std::fabs(x - left), std::fabs(x - right)) < 0.5 * f.h)
      continue;
    EXPECT_EQ(static_cast<int>(got), static_cast<int>(want)) << what << ": node " << i << " at x = " << x;
    stick += want == NodeContact::Stick;
    slip += want == NodeContact::Slip;
  }
  if (both) {
    EXPECT_GT(stick, 2) << what << ": the centre sticks";
    EXPECT_GT(slip, 2) << what << ": the rim slips";
  } else {
    EXPECT_GT(stick + slip, 2) << what << ": nodes in contact";
  }
  return seen;
}

/// The legend of the view's last paint: the two states named, the stick
/// zone's edge the file's (to the 3 decimals shown), and no text over
/// another or cut at an edge.
void expect_legend_reads_file(FieldView& view, const RunFile& file, size_t row) {
  bool stick = false, slip = false, zone = false;
  char edge[32];
  std::snprintf(edge, sizeof edge, "%.3f d", file.stick_edge[row]);
  for (const gui::DrawnText& t : view.drawnText()) {
    stick = stick || t.text == QStringLiteral("stick");
    slip = slip || t.text == QStringLiteral("slip");
    if (t.text.startsWith(QStringLiteral("stick zone"))) {
      zone = true;
      EXPECT_TRUE(t.text.contains(QString::fromLatin1(edge))) << t.text.toStdString() << " for c = " << edge;
    }
  }
  EXPECT_TRUE(stick && slip && zone);
  for (const QString& problem : gui::text_layout_problems(view.drawnText(), QRectF(view.rect())))
    ADD_FAILURE() << problem.toStdString();
}

/// The file's shear at `row` as the plot draws it: mirrored with `sign`.
QList<QPointF> file_shear_curve(const RunFile& file, size_t row, double sign) {
  QList<QPointF> out;
  const size_t nx = static_cast<size_t>(file.nx);
  for (size_t i = nx - 1; i > 0; --i)
    out.append(QPointF(-file.x[i], sign * file.sigma_xy[row * nx + i]));
  for (size_t i = 0; i < nx; ++i)
    out.append(QPointF(file.x[i], file.sigma_xy[row * nx + i]));
  return out;
}

void expect_shear_plot_is_file_shear(gui::ShearPlot& plot, const RunFile& file, size_t row, Geometry g,
                                     const Frame& f) {
  ASSERT_TRUE(plot.isVisible());
  const QList<QPointF> want = file_shear_curve(file, row, g == Geometry::Plane ? -1.0 : 1.0);
  const QList<QPointF>& got = plot.shearSeries()->points();
  ASSERT_EQ(got.size(), want.size());
  for (qsizetype k = 0; k < got.size(); ++k) {
    EXPECT_DOUBLE_EQ(got[k].x(), want[k].x()) << k;
    EXPECT_EQ(got[k].y(), want[k].y()) << k;
  }
  const double c = file.stick_edge[row];
  ASSERT_GT(c, 0);
  ASSERT_EQ(plot.markers().size(), 2u);
  EXPECT_EQ(plot.markers()[0].x, -c);
  EXPECT_EQ(plot.markers()[1].x, c);
  // Drawn: at the sticking nodes (the shear inside the cone, off the bounds'
  // dashes) the pixel under the point is the curve's colour.
  const QImage image = plot.grab().toImage();
  const QColor curve = plot.shearSeries()->pen().color();
  const auto xr = plot.xRange();
  int checked = 0;
  for (int i = 1; i < f.nx; ++i) {
    if (f.contact_state[static_cast<size_t>(i)] != NodeContact::Stick || i * f.h > xr[1]) continue;
    const QPointF at = plot.toWidget(QPointF(i * f.h, f.sigma_xy[static_cast<size_t>(i)]));
    const QColor px =
        image.pixelColor(static_cast<int>(std::floor(at.x())), static_cast<int>(std::floor(at.y())));
    EXPECT_LE(std::abs(px.red() - curve.red()) + std::abs(px.green() - curve.green()) +
                  std::abs(px.blue() - curve.blue()),
              90)
        << "node " << i << ": " << px.name().toStdString();
    ++checked;
  }
  EXPECT_GT(checked, 2);
}

/// The X(t) plot's c(t): at each frame's time the file's stick edge of
/// that step (0 where the centre does not stick), up to the step shown.
void expect_stick_history_is_file(gui::PlotPanel& plots, const RunFile& file, const char* what) {
  const QList<QPointF>& pts = plots.stickEdgeSeries()->points();
  ASSERT_TRUE(plots.stickEdgeSeries()->isVisible()) << what;
  ASSERT_GE(pts.size(), 2) << what;
  for (const QPointF& q : pts) {
    if (q.x() == 0) { // the step-0 frame (not stored): the punch just touches, nothing sticks yet
      EXPECT_EQ(q.y(), 0.0) << what;
      continue;
    }
    const auto it = std::lower_bound(file.t.begin(), file.t.end(), q.x() - 1e-12);
    ASSERT_TRUE(it != file.t.end() && std::fabs(*it - q.x()) < 1e-12) << what << ": t = " << q.x();
    EXPECT_EQ(q.y(), std::max(0.0, file.stick_edge[static_cast<size_t>(it - file.t.begin())]))
        << what << ": t = " << q.x();
  }
  EXPECT_EQ(pts.back().x(), file.t.back()) << what;
}

void check_friction_gui(Geometry g) {
  const Scene scene = friction_scene(g);
  const std::string h5 = temp_path(g == Geometry::Plane ? "plane.h5" : "rz.h5");
  const RunFile file = run_headless(scene, h5);
  ASSERT_FALSE(file.state.empty()) << "the headless run wrote no /friction group";
  const size_t row = file.t.size() - 1;

  auto w = open_window(scene, 1400, 900);
  ASSERT_TRUE(w->runSteps(scene.steps(), 60000));
  const Frame live = *w->shownFrame();
  ASSERT_EQ(live.step, scene.steps());
  ASSERT_DOUBLE_EQ(live.t, file.t[row]);
  ASSERT_EQ(live.contact_state.size(), static_cast<size_t>(file.nx));

  // The window's view (painted under a software renderer) and a VTK view.
  const auto in_window = expect_bar_is_file_state(*w->fieldView(), live, file, row, "live, window");
  FieldView vtk(nullptr, FieldView::Backend::Glx);
  vtk.resize(900, 480);
  vtk.showFrame(live);
  expect_bar_is_file_state(vtk, live, file, row, "live, VTK");
  expect_legend_reads_file(*w->fieldView(), file, row);
  expect_legend_reads_file(vtk, file, row);
  expect_shear_plot_is_file_shear(*w->plots()->shearPlot(), file, row, g, live);
  expect_stick_history_is_file(*w->plots(), file, "live");
  const std::string csv = w->plots()->csv();
  EXPECT_NE(csv.find(g == Geometry::Plane ? "# sigma_xy(x,0,t)" : "# sigma_rz(r,0,t)"), std::string::npos);

  // Replayed: the same frame's friction data, bar and curve.
  ASSERT_TRUE(w->openRun(QString::fromStdString(h5)));
  QApplication::processEvents();
  const Frame replayed = *w->shownFrame();
  EXPECT_EQ(replayed.contact_state, live.contact_state);
  EXPECT_EQ(replayed.sigma_xy, live.sigma_xy);
  EXPECT_EQ(replayed.stick_edge, live.stick_edge);
  const auto in_replay = expect_bar_is_file_state(*w->fieldView(), replayed, file, row, "replay, window");
  // The replay's banner (no snapshots) leaves the view a little lower: the
  // nodes both views show.
  int compared = 0;
  for (const auto& [node, state] : in_window)
    if (const auto it = in_replay.find(node); it != in_replay.end()) {
      EXPECT_EQ(it->second, state) << "the colour drawn at node " << node;
      ++compared;
    }
  EXPECT_GT(compared, 2 * static_cast<int>(std::ceil(live.edge_subgrid / live.h)));
  expect_shear_plot_is_file_shear(*w->plots()->shearPlot(), file, row, g, replayed);
  expect_stick_history_is_file(*w->plots(), file, "replay");
  remove_run(h5);
}

TEST(FrictionGui, PlaneContactBarAndShearPlotAreTheSolversLiveAndReplayed) {
  check_friction_gui(Geometry::Plane);
}

TEST(FrictionGui, AxisymmetricContactBarAndShearPlotAreTheSolversLiveAndReplayed) {
  check_friction_gui(Geometry::Axisymmetric);
}

TEST(FrictionGui, ASmoothRunHasNoStatesAndNoShearPlot) {
  Scene s = friction_scene(Geometry::Plane);
  s.contact = ContactKind::Smooth;
  auto w = open_window(s, 1400, 900);
  ASSERT_TRUE(w->runSteps(20));
  EXPECT_TRUE(w->shownFrame()->contact_state.empty());
  EXPECT_TRUE(w->shownFrame()->sigma_xy.empty());
  EXPECT_FALSE(w->plots()->shearPlot()->isVisible());
  EXPECT_TRUE(w->plots()->shearPlot()->shearSeries()->points().isEmpty());
  EXPECT_FALSE(w->plots()->stickEdgeSeries()->isVisible());
  EXPECT_TRUE(w->plots()->stickEdgeSeries()->points().isEmpty());
}

// A slider with friction (whole-width frames, the punch's axis at x_p):
// the bar's colours are the file's states there too, live and replayed.
TEST(FrictionGui, ASlidingFrictionRunsBarIsTheSolversLiveAndReplayed) {
  Scene s = scene_from_preset("slide_subrayleigh");
  s.contact = ContactKind::Friction;
  s.friction.mu = 0.3;
  s.grid.dx = 0.04; // some 9 px a cell in the view
  s.boundary.layer_cells = 10;
  s.output.snapshot_interval = 0;
  validate(s);
  const std::string h5 = temp_path("slide_friction.h5");
  const RunFile file = run_headless(s, h5);
  ASSERT_FALSE(file.state.empty());
  const size_t row = file.t.size() - 1;
  auto w = open_window(s, 1400, 900);
  ASSERT_TRUE(w->runSteps(s.steps(), 60000));
  const Frame live = *w->shownFrame();
  ASSERT_TRUE(live.whole_width());
  const auto in_window = expect_bar_is_file_state(*w->fieldView(), live, file, row, "sliding, live", false);
  ASSERT_TRUE(w->openRun(QString::fromStdString(h5)));
  const Frame replayed = *w->shownFrame();
  EXPECT_EQ(replayed.contact_state, live.contact_state);
  const auto in_replay =
      expect_bar_is_file_state(*w->fieldView(), replayed, file, row, "sliding, replay", false);
  for (const auto& [node, state] : in_window) {
    if (const auto it = in_replay.find(node); it != in_replay.end()) {
      EXPECT_EQ(it->second, state) << "the colour drawn at node " << node;
    }
  }
  remove_run(h5);
}

// A slow slider's stick zone lies off its axis (sliding.md): the legend's
// ends and the shear plot's markers are those of the batch summary's
// stick_left, stick_right (Simulation's own), the centre-based c(t) hidden.
TEST(FrictionGui, ASlowSlidersStickZoneIsTheSolversEnds) {
  Scene s;
  s.name = "slow_slider";
  s.punch.shape = PunchShape::Parabola;
  s.punch.b = 0.4;
  s.motion.V = 0.02;
  s.motion.U = 0.003;
  s.contact = ContactKind::Friction;
  s.friction.mu = 0.3;
  s.grid.dx = 0.04;
  s.grid.width = 1.6;
  s.grid.depth = 1.0;
  s.boundary.layer_cells = 8;
  s.time.t_end = 0.8;
  validate(s);
  const std::string json = temp_path("slow_slider.json"), summary = temp_path("slow_slider_summary.json");
  {
    std::ofstream out(json);
    out << scene_to_json_text(s);
  }
  const std::string cmd =
      std::string(INDENTLAB_BATCH_EXE) + " " + json + " --summary " + summary + " --quiet";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  nlohmann::json sum;
  std::ifstream(summary) >> sum;
  std::filesystem::remove(json);
  std::filesystem::remove(summary);
  ASSERT_TRUE(sum["stick_left"].is_number()) << sum.dump();
  const double left = sum["stick_left"], right = sum["stick_right"];

  auto w = open_window(s, 1400, 900);
  ASSERT_TRUE(w->runSteps(s.steps(), 60000));
  char want[64];
  std::snprintf(want, sizeof want, "stick zone x = %.3f to %.3f d", left, right);
  bool found = false;
  (void)w->fieldView()->grabView();
  for (const gui::DrawnText& t : w->fieldView()->drawnText())
    found = found || t.text == QString::fromLatin1(want);
  EXPECT_TRUE(found) << "no legend '" << want << "'";
  const auto& m = w->plots()->shearPlot()->markers();
  ASSERT_EQ(m.size(), 2u);
  // The same nodes: x0 + i h here, the solver's node_x(i), to round-off.
  EXPECT_NEAR(m[0].x, left, 1e-12);
  EXPECT_NEAR(m[1].x, right, 1e-12);
  EXPECT_FALSE(w->plots()->stickEdgeSeries()->isVisible());
}

// A frictionless slider's contact is not symmetric about the punch's axis:
// the replay must read its ends, not make them up about x_p.
TEST(FrictionGui, ASlidingRunReplaysItsOwnContactEnds) {
  const Scene s = scene_from_preset("slide_subrayleigh"); // the contact spans 0.368 to 0.544 about 0.45
  const std::string h5 = temp_path("slide.h5");
  const RunFile file = run_headless(s, h5);
  ASSERT_EQ(file.slide_left.size(), file.t.size());
  auto w = open_window(s, 1400, 900);
  ASSERT_TRUE(w->runSteps(s.steps(), 60000));
  const Frame live = *w->shownFrame();
  ASSERT_TRUE(live.whole_width());
  ASSERT_GT(live.contact_right - live.contact_left, 0);
  const double asymmetry = (live.contact_right - live.punch_x) - (live.punch_x - live.contact_left);
  EXPECT_GT(std::fabs(asymmetry), 1e-3) << "a symmetric contact would not tell the two ways apart";
  ASSERT_TRUE(w->openRun(QString::fromStdString(h5)));
  const Frame replayed = *w->shownFrame();
  EXPECT_EQ(replayed.t, live.t);
  EXPECT_EQ(replayed.punch_x, live.punch_x);
  EXPECT_EQ(replayed.contact_left, live.contact_left);
  EXPECT_EQ(replayed.contact_right, live.contact_right);
  remove_run(h5);
}

// The Contact panel: friction among the laws, mu set with validate's range
// (friction.mu >= 0), a refused value keeping the scene, a blank field the
// default; mu is editable only with friction contact.
TEST(FrictionGui, ScenePanelSetsMuWithItsRange) {
  gui::ScenePanel panel;
  panel.setScene(friction_scene(Geometry::Plane));
  QLineEdit* mu = panel.findChild<QLineEdit*>("friction.mu");
  ASSERT_NE(mu, nullptr);
  EXPECT_TRUE(mu->isEnabled());
  EXPECT_EQ(mu->text(), QStringLiteral("0.3"));
  ASSERT_TRUE(panel.enter("friction.mu", "0.5")) << panel.lastError().toStdString();
  EXPECT_EQ(panel.scene().friction.mu, 0.5);
  EXPECT_FALSE(panel.enter("friction.mu", "-0.1"));
  const std::string error = panel.lastError().toStdString();
  EXPECT_NE(error.find("friction.mu"), std::string::npos) << error;
  EXPECT_NE(error.find("[0, inf)"), std::string::npos) << error;
  EXPECT_EQ(panel.scene().friction.mu, 0.5);
  ASSERT_TRUE(panel.enter("friction.mu", "")) << panel.lastError().toStdString();
  EXPECT_EQ(panel.scene().friction.mu, FrictionSpec{}.mu);

  // Another law: mu is not the scene's to set; friction chosen in the list.
  Scene smooth = friction_scene(Geometry::Plane);
  smooth.contact = ContactKind::Smooth;
  panel.setScene(smooth);
  EXPECT_FALSE(mu->isEnabled());
  auto* contact = panel.findChild<QComboBox*>("contact");
  ASSERT_NE(contact, nullptr);
  const int k = contact->findData(static_cast<int>(ContactKind::Friction));
  ASSERT_GE(k, 0);
  contact->setCurrentIndex(k);
  Q_EMIT contact->activated(k);
  EXPECT_EQ(panel.scene().contact, ContactKind::Friction);
  EXPECT_TRUE(mu->isEnabled());
}

} // namespace
