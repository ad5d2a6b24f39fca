// The window's keys and its PNG export (docs/gui.md):
//  - while a parameter field is being edited, Space and the arrows edit it
//    (a space typed, the run not started); Enter ends the editing, the
//    focus goes to the field view and Space runs;
//  - Export view as PNG… writes the size asked (2x the view, 1920 x 1080),
//    read back from the file, and the view keeps its own size.

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QImage>
#include <QSurfaceFormat>
#include <QTest>

#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/scene_panel.hpp"
#include "indentlab/scene.hpp"

#include "gui_harness.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace indentlab;
using namespace indentlab::gui;
using indentlab::gui::testing::open_window;

/// Pumps events until `done()` or 10 s; whether it came.
template <class F> bool wait_for(F done) {
  QElapsedTimer c;
  c.start();
  while (!done() && c.elapsed() < 10000)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  return done();
}

TEST(WindowKeys, SpaceEditsAFieldBeingEditedAndRunsAfterEnter) {
  auto w = open_window(scene_from_preset("fig2"));
  w->activateWindow();
  NumberField* field = w->scenePanel()->field(QStringLiteral("motion.V"));
  ASSERT_NE(field, nullptr);
  field->setFocus();
  ASSERT_TRUE(wait_for([&] { return field->hasFocus(); }));
  const QString before = field->text();
  field->end(false);
  QTest::keyClick(field, Qt::Key_Space);
  EXPECT_EQ(field->text(), before + " ") << "Space goes to the field being edited";
  QTest::keyClick(field, Qt::Key_Left);
  EXPECT_EQ(field->cursorPosition(), before.size()) << "Left moves the field's cursor";
  EXPECT_EQ(w->controller().state(), RunState::Paused) << "the run did not start";
  field->setText(before);
  QTest::keyClick(field, Qt::Key_Return);
  ASSERT_TRUE(wait_for([&] { return w->fieldView()->hasFocus(); })) << "Enter ends the editing";
  QTest::keyClick(w->fieldView(), Qt::Key_Space);
  EXPECT_TRUE(wait_for([&] { return w->controller().state() == RunState::Running; }))
      << "Space runs once no field is edited";
}

TEST(WindowExport, PngAtTheSizeAsked) {
  auto w = open_window(scene_from_preset("fig3"));
  ASSERT_TRUE(w->runSteps(20));
  const QSize shown = w->fieldView()->size();
  const indentlab::testing::ScratchDir dir("indentlab_test_export_size");
  for (const QSize asked : {shown * 2, QSize(1920, 1080)}) {
    const std::string path = (dir / "view.png").string();
    ASSERT_TRUE(w->exportView(QString::fromStdString(path), asked));
    const QImage written(QString::fromStdString(path));
    EXPECT_EQ(written.size(), asked);
    EXPECT_EQ(w->fieldView()->size(), shown) << "the view keeps its size";
    // Not blank: more than one colour in the picture's middle row.
    const QRgb first = written.pixel(0, written.height() / 2);
    bool varied = false;
    for (int x = 0; x < written.width() && !varied; x += 7)
      varied = written.pixel(x, written.height() / 2) != first;
    EXPECT_TRUE(varied);
  }
  // The sizes offered: as shown, twice, three times, Full HD, 4K.
  const auto sizes = MainWindow::exportSizes(shown);
  ASSERT_EQ(sizes.size(), 5u);
  EXPECT_EQ(sizes[0].second, shown);
  EXPECT_EQ(sizes[1].second, shown * 2);
  EXPECT_EQ(sizes[3].second, QSize(1920, 1080));
}

} // namespace
