// The field shown has one owner (MainWindow::field()): after a replay, a
// reset, a preset change and a pinned reference, the field list, the frame
// the view draws, its colour bar's title and the exported PNG name the same
// field, and the values drawn are that field's, compared node by node with
// a Simulation of the same scene stepped here (fill_frame of the field the
// user chose, not of the one the window reports).

#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <QImageReader>

#include "gui_harness.hpp"
#include "indentlab/frame.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/ui/field_style.hpp"
#include "support/scratch_dir.hpp"

namespace {

using indentlab::gui::testing::open_window;
using namespace indentlab;
using gui::MainWindow;
using gui::RunState;

std::string scratch_dir() {
  return indentlab::testing::scratch_dir_for_test("indentlab_test_field_state").string();
}

/// As a user picks from a list: the item with `data` made current, then activated.
void pick(QComboBox* box, const QVariant& data) {
  const int idx = data.typeId() == QMetaType::QString ? box->findText(data.toString()) : box->findData(data);
  ASSERT_GE(idx, 0) << data.toString().toStdString();
  box->setCurrentIndex(idx);
  emit box->activated(idx);
}

QComboBox* field_list(MainWindow& w) {
  return w.findChild<QComboBox*>("field");
}

/// Waits (a condition, up to 10 s) for the view to draw a frame of `field`,
/// then checks that the list, the window's state, the frame shown, the view's
/// frame, the colour bar's title and the exported PNG all name it (as a
/// difference to the reference when `difference`).
void expect_one_field(MainWindow& w, FieldKind field, const std::string& when, bool difference = false) {
  SCOPED_TRACE(when);
  QElapsedTimer c;
  c.start();
  while (!(w.fieldView()->hasFrame() && w.fieldView()->frame().field == field) && c.elapsed() < 10000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  const Geometry g = w.fieldView()->frame().geometry;
  const QString name = QString::fromUtf8(ui::field_title(field, g));
  EXPECT_EQ(static_cast<FieldKind>(field_list(w)->currentData().toInt()), field)
      << "the list says " << field_list(w)->currentText().toStdString();
  EXPECT_EQ(w.field(), field);
  EXPECT_EQ(w.controller().field(), field) << "the worker computes another field";
  ASSERT_NE(w.shownFrame(), nullptr);
  EXPECT_EQ(w.shownFrame()->field, field);
  EXPECT_EQ(w.fieldView()->frame().field, field);
  w.fieldView()->grabView(); // paints the labels
  EXPECT_EQ(w.fieldView()->colourBarTitle().section('\n', 0, 0).toStdString(),
            ((difference ? QStringLiteral("\u0394 ") : QString()) + name).toStdString());
  const QString png = QString::fromStdString(scratch_dir() + "/view.png");
  ASSERT_TRUE(w.exportView(png));
  QImageReader reader(png);
  EXPECT_EQ(reader.text("Field").toStdString(),
            ((difference ? QStringLiteral("difference of ") : QString()) + name).toStdString())
      << "the exported picture";
}

/// The frame shown against a Simulation of `scene` stepped to the same step,
/// its `field` filled directly.
void expect_values_of(MainWindow& w, const Scene& scene, FieldKind field) {
  const Frame& shown = w.fieldView()->frame();
  Simulation sim(scene);
  while (sim.step_index() < shown.step)
    sim.step();
  Frame direct;
  fill_frame(sim, field, direct);
  ASSERT_EQ(shown.values.size(), direct.values.size());
  float vmax = 0;
  for (float v : direct.values)
    vmax = std::max(vmax, std::abs(v));
  ASSERT_GT(vmax, 0.0f) << "a field that is zero everywhere cannot tell two fields apart";
  for (size_t k = 0; k < direct.values.size(); ++k)
    ASSERT_NEAR(shown.values[k], direct.values[k], 1e-6f * vmax) << "node " << k;
}

Scene short_scene(const char* preset, double t_end) {
  Scene s = scene_from_preset(preset);
  s.time.t_end = t_end;
  validate(s);
  return s;
}

TEST(FieldState, SaveOpenThenAPresetShowTheListedField) {
  // The reported sequence: div u shown, saved, opened again (fig2 stores
  // snapshots of u, v and sigma_yy: the replay falls back to u), a preset
  // picked: the new run must compute u, as the list says.
  const Scene a = short_scene("fig2", 0.1);
  auto w = open_window(a);
  pick(field_list(*w), static_cast<int>(FieldKind::Divergence));
  ASSERT_TRUE(w->runSteps(a.steps()));
  expect_one_field(*w, FieldKind::Divergence, "div u chosen");
  expect_values_of(*w, a, FieldKind::Divergence);
  const QString run = QString::fromStdString(scratch_dir() + "/run.h5");
  ASSERT_TRUE(w->saveRun(run)) << w->bannerText().toStdString();
  ASSERT_TRUE(w->openRun(run)) << w->bannerText().toStdString();
  expect_one_field(*w, FieldKind::U, "replay of a run without div u snapshots");
  // Asking the replay for a field it does not store: the list returns to one it does.
  pick(field_list(*w), static_cast<int>(FieldKind::Curl));
  expect_one_field(*w, FieldKind::U, "curl u asked of the replay");
  pick(field_list(*w), static_cast<int>(FieldKind::V));
  expect_one_field(*w, FieldKind::V, "v asked of the replay");

  pick(w->findChild<QComboBox*>("preset"), QStringLiteral("fig3"));
  ASSERT_FALSE(w->replaying());
  const Scene fig3 = scene_from_preset("fig3");
  ASSERT_TRUE(w->runSteps(20));
  expect_one_field(*w, FieldKind::V, "preset fig3 after the replay");
  expect_values_of(*w, fig3, FieldKind::V);
}

TEST(FieldState, ResetAndAGeometryChangeKeepOneField) {
  const Scene cone = short_scene("indent_cone", 0.4);
  auto w = open_window(cone);
  pick(field_list(*w), static_cast<int>(FieldKind::SigmaTT)); // listed in r-z only
  ASSERT_TRUE(w->runSteps(10));
  expect_one_field(*w, FieldKind::SigmaTT, "sigma_tt chosen");
  w->reset();
  ASSERT_TRUE(w->runSteps(10));
  expect_one_field(*w, FieldKind::SigmaTT, "after reset");
  expect_values_of(*w, cone, FieldKind::SigmaTT);
  // A plane preset lists no hoop stress: the list and the worker take the default together.
  pick(w->findChild<QComboBox*>("preset"), QStringLiteral("fig4"));
  ASSERT_TRUE(w->runSteps(10));
  expect_one_field(*w, FieldKind::SigmaYY, "plane preset after sigma_tt");
  expect_values_of(*w, scene_from_preset("fig4"), FieldKind::SigmaYY);
}

TEST(FieldState, APinnedReferenceOfAnotherFieldLeavesTheFieldShown) {
  const Scene a = scene_from_preset("fig2");
  Scene b = a;
  b.motion.V = 0.6 * a.motion.V;
  validate(b);
  auto w = open_window(a);
  ASSERT_TRUE(w->runSteps(15));
  w->pinReference(); // frames of sigma_yy
  pick(field_list(*w), static_cast<int>(FieldKind::Speed));
  w->setScene(b);
  w->setDifference(true);
  ASSERT_TRUE(w->runSteps(15));
  expect_one_field(*w, FieldKind::Speed, "difference asked against a reference of another field");
  EXPECT_FALSE(w->differenceShown());
  expect_values_of(*w, b, FieldKind::Speed);
  // Back to the reference's field: the difference is shown, and still named by the list's field.
  pick(field_list(*w), static_cast<int>(FieldKind::SigmaYY));
  expect_one_field(*w, FieldKind::SigmaYY, "the reference's field", true);
  EXPECT_TRUE(w->differenceShown());
}

TEST(FieldState, AnOlderFrameOfAnotherFieldSaysSo) {
  auto w = open_window(scene_from_preset("fig2"));
  ASSERT_TRUE(w->runSteps(10));
  pick(field_list(*w), static_cast<int>(FieldKind::U));
  ASSERT_TRUE(w->runSteps(10));
  expect_one_field(*w, FieldKind::U, "u from step 10 on");
  w->timeSlider()->setValue(1); // a frame computed as sigma_yy
  ASSERT_EQ(w->fieldView()->frame().field, FieldKind::SigmaYY);
  w->fieldView()->grabView();
  EXPECT_EQ(w->fieldView()->colourBarTitle().section('\n', 0, 0),
            QString::fromUtf8(ui::field_title(FieldKind::SigmaYY, Geometry::Plane)))
      << "the bar names what is drawn";
  EXPECT_TRUE(w->fieldView()->caption().contains(QStringLiteral("before the field changed")))
      << w->fieldView()->caption().toStdString();
}

} // namespace
