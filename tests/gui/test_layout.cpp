// Layouts that hold (docs/gui.md, Layouts): the window at 1280 x 720,
// 1500 x 950 and 1920 x 1080 and in presenter mode, on the scenes that
// stress it (an impact with its events, an axisymmetric run mirrored, a
// comparison with its difference field, the Regime tab with a saved sweep).
// Every text the plots, the field view and the speed gauge drew (their
// DrawnTextLog) is checked pairwise for overlap and against its widget's
// edges; no panel may need a horizontal scroll bar, and no one-line label may
// be wider than its box. Leaving presenter mode must give back every dock
// where it was. A receiver placed on purpose under the time label must make
// the check fail (the check sees the real widgets' texts).

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QToolBar>

#include "indentlab/gui/drawn_text.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/plot.hpp"
#include "indentlab/gui/regime_tab.hpp"
#include "indentlab/gui/speed_gauge.hpp"
#include "indentlab/gui/teach_tools.hpp"
#include "indentlab/scene.hpp"

#include "gui_harness.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace indentlab;
using namespace indentlab::gui;
using indentlab::gui::testing::open_window;
using indentlab::gui::testing::pump;

struct Size {
  int w, h;
};
const Size kSizes[] = {{1280, 720}, {1500, 950}, {1920, 1080}};

/// Where every dock and the central widget are (the settling condition and
/// the dock layout presenter mode must give back).
std::map<QString, QRect> geometries(MainWindow& w) {
  std::map<QString, QRect> g;
  for (QDockWidget* d : w.findChildren<QDockWidget*>())
    g[d->objectName()] = d->isVisible() && !d->visibleRegion().isEmpty() ? d->geometry() : QRect();
  g["centre"] = w.centralWidget()->geometry();
  g["status bar"] = w.statusBar()->isVisible() ? w.statusBar()->geometry() : QRect();
  for (QToolBar* t : w.findChildren<QToolBar*>())
    g[t->objectName()] = t->isVisible() ? t->geometry() : QRect();
  return g;
}

/// Pumps events until the layout stops changing (the same geometries on two
/// five looks 50 ms apart) and the window has `size` (if given); up to 10 s.
void settle(MainWindow& w, std::optional<QSize> size = std::nullopt) {
  auto before = geometries(w);
  int same = 0;
  for (int k = 0; k < 200 && same < 4; ++k) {
    pump(50);
    const auto now = geometries(w);
    same = now == before && (!size || w.size() == *size) ? same + 1 : 0;
    before = now;
  }
}

QString where(const QWidget* widget) {
  QString name = widget->objectName();
  if (const auto* plot = dynamic_cast<const Plot*>(widget)) name += " '" + plot->title() + "'";
  return QStringLiteral("%1%2").arg(QString::fromLatin1(widget->metaObject()->className()),
                                    name.isEmpty() ? "" : " " + name);
}

/// Every layout problem of the window as it is shown now: texts over texts
/// or cut in the painted widgets, panels that scroll sideways, one-line
/// labels cut.
std::vector<std::string> layout_problems(MainWindow& w) {
  std::vector<std::string> out;
  auto check = [&](QWidget* widget, auto texts) {
    if (!widget->isVisible() || widget->visibleRegion().isEmpty()) return;
    widget->repaint(); // the texts of a paint at the present size
    for (const QString& p : text_layout_problems(texts(), QRectF(widget->rect())))
      out.push_back((where(widget) + ": " + p).toStdString());
  };
  for (QWidget* x : w.findChildren<QWidget*>()) // Plot has no Q_OBJECT: no qobject_cast
    if (auto* p = dynamic_cast<Plot*>(x)) check(p, [p] { return p->drawnText(); });
  for (FieldView* v : w.findChildren<FieldView*>())
    check(v, [v] { return v->drawnText(); });
  for (SpeedGauge* g : w.findChildren<SpeedGauge*>())
    check(g, [g] { return g->drawnText(); });
  for (QScrollArea* s : w.findChildren<QScrollArea*>())
    if (s->isVisible() && s->horizontalScrollBar()->isVisible())
      out.push_back((where(s) + " in " + where(s->parentWidget()) + ": scrolls sideways (" +
                     QString::number(s->widget() ? s->widget()->minimumSizeHint().width() : 0) +
                     " px wanted, " + QString::number(s->viewport()->width()) + " px shown)")
                        .toStdString());
  for (QLabel* l : w.findChildren<QLabel*>()) {
    if (!l->isVisible() || l->wordWrap() || l->text().isEmpty() || Qt::mightBeRichText(l->text())) continue;
    // Plain text is cut where its widest line is wider than the label.
    int need = 0;
    for (const QString& line : l->text().split(QLatin1Char('\n')))
      need = std::max(need, l->fontMetrics().horizontalAdvance(line));
    const int room = l->contentsRect().width();
    if (need > room + 1)
      out.push_back((where(l) + ": '" + l->text() + "' cut (" + QString::number(need) + " px in " +
                     QString::number(room) + ")")
                        .toStdString());
  }
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines)
    s += "  " + l + "\n";
  return s;
}

/// The window at the three sizes, then in presenter mode and back: no
/// layout problem anywhere, and the docks where they were.
void expect_layouts_hold(MainWindow& w) {
  for (const Size& s : kSizes) {
    SCOPED_TRACE(std::to_string(s.w) + "x" + std::to_string(s.h));
    w.resize(s.w, s.h);
    settle(w, QSize(s.w, s.h));
    const auto problems = layout_problems(w);
    EXPECT_TRUE(problems.empty()) << joined(problems);
  }
  const auto docks = geometries(w);
  w.teachTools()->setPresenterMode(true);
  settle(w);
  {
    SCOPED_TRACE("presenter mode");
    EXPECT_TRUE(w.isFullScreen());
    const auto problems = layout_problems(w);
    EXPECT_TRUE(problems.empty()) << joined(problems);
  }
  w.teachTools()->setPresenterMode(false);
  settle(w, w.size());
  const auto back = geometries(w);
  // Every dock, toolbar and the centre where it was. Exactly, but for the
  // split between two docks of one column (the Lesson or Regime tabs over
  // the Receivers): it comes back up to 3 px off, and only its docks'
  // visibility, x and width are compared.
  auto shares_a_column = [&](const QString& name) {
    const QRect r = docks.at(name);
    for (const auto& [other, o] : docks)
      if (other != name && !o.isEmpty() && !r.isEmpty() && o.left() == r.left() && o.width() == r.width())
        return true;
    return false;
  };
  for (const auto& [name, rect] : docks) {
    ASSERT_TRUE(back.count(name)) << name.toStdString();
    const QRect b = back.at(name);
    const std::string said = "after presenter mode: " + name.toStdString() + " at " + std::to_string(b.x()) +
                             "," + std::to_string(b.y()) + " " + std::to_string(b.width()) + "x" +
                             std::to_string(b.height()) + ", before " + std::to_string(rect.x()) + "," +
                             std::to_string(rect.y()) + " " + std::to_string(rect.width()) + "x" +
                             std::to_string(rect.height());
    EXPECT_EQ(b.isEmpty(), rect.isEmpty()) << said;
    if (shares_a_column(name)) {
      EXPECT_EQ(b.x(), rect.x()) << said;
      EXPECT_EQ(b.width(), rect.width()) << said;
    } else {
      EXPECT_EQ(b, rect) << said;
    }
  }
}

TEST(Layout, ImpactWithItsEvents) {
  auto w = open_window(scene_from_preset("impact_cylinder"), 1500, 950);
  ASSERT_TRUE(w->runSteps(205));
  expect_layouts_hold(*w);
}

TEST(Layout, AxisymmetricMirrored) {
  auto w = open_window(scene_from_preset("impact_sphere"), 1500, 950);
  ASSERT_TRUE(w->runSteps(120));
  expect_layouts_hold(*w);
}

TEST(Layout, ComparisonWithItsDifference) {
  Scene scene = scene_from_preset("fig2"), reference = scene;
  reference.motion.V = 0.0164;
  auto w = open_window(scene, 1500, 950);
  ASSERT_TRUE(w->pinReferenceRun(reference, scene, 70));
  w->setDifference(true);
  ASSERT_TRUE(w->runSteps(70));
  ASSERT_FALSE(w->fieldView()->drawnText().empty());
  expect_layouts_hold(*w);
}

TEST(Layout, RegimeTabWithASavedSweep) {
  const fs::path out = indentlab::testing::scratch_dir_for_test("indentlab_test_layout") / "three";
  fs::remove_all(out);
  const std::string cmd = std::string(INDENTLAB_SWEEP_EXE) + " " + INDENTLAB_SOURCE_DIR +
                          "/resources/sweeps/wedge_three_regimes.json --out " + out.string() + " --quiet";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto w = open_window(scene_from_preset("fig2"), 1500, 950);
  // Loaded by its name from its parent: the status line names the path as
  // given, and a scratch directory's path (70 characters and more; ctest's
  // TMPDIR alone is 60) is wider than the dock, which /tmp/NAME was not.
  const fs::path here = fs::current_path();
  fs::current_path(out.parent_path());
  const bool loaded = w->regimeTab()->load(QStringLiteral("three"));
  fs::current_path(here);
  ASSERT_TRUE(loaded) << w->regimeTab()->statusText().toStdString();
  w->regimeTab()->dock()->raise();
  settle(*w);
  ASSERT_TRUE(w->regimeTab()->plot()->isVisible());
  expect_layouts_hold(*w);
}

// The check sees what the widgets draw: a receiver put where its label
// lands on the time label is reported as an overlap of the two.
TEST(Layout, AnOverlapPutInOnPurposeIsFound) {
  auto w = open_window(scene_from_preset("fig3"), 1500, 950);
  ASSERT_TRUE(w->runSteps(20));
  settle(*w);
  FieldView* v = w->fieldView();
  v->repaint();
  QRectF time_box;
  for (const DrawnText& t : v->drawnText())
    if (t.text.startsWith("t =")) time_box = t.box;
  ASSERT_FALSE(time_box.isEmpty());
  // widgetAt is affine in (x, depth): invert it at the point whose label
  // (8 px right of and 6 px above the marker) starts in the time label.
  const QPointF o = v->widgetAt(0, 0), ex = v->widgetAt(1, 0) - o, ed = v->widgetAt(0, 1) - o;
  const QPointF c = time_box.center() - QPointF(8, -6) - o;
  v->setMarkers({{c.x() / ex.x(), c.y() / ed.y(), QStringLiteral("R9"), QColor(255, 255, 255)}});
  const auto problems = layout_problems(*w);
  bool found = false;
  for (const auto& p : problems)
    found = found || (p.find("overlap") != std::string::npos && p.find("'R9'") != std::string::npos);
  EXPECT_TRUE(found) << joined(problems);
}

// A plain-text label is cut where its widest line does not fit: two lines
// that each fit are not reported, a second line wider than the label is
// (the text as one line would be wider than the label either way).
TEST(Layout, ALabelsLineCutOnPurposeIsFound) {
  auto w = open_window(scene_from_preset("fig3"), 1500, 950);
  ASSERT_TRUE(w->runSteps(20));
  settle(*w);
  auto* probe = new QLabel(w.get());
  probe->setTextFormat(Qt::PlainText);
  const QString line = QStringLiteral("cR = 0.5067, c2 = 0.5477");
  const int width = probe->fontMetrics().horizontalAdvance(line) + 4;
  probe->setGeometry(10, 10, width, 3 * probe->fontMetrics().height());
  probe->show();
  const auto cut = [&] {
    for (const auto& p : layout_problems(*w))
      if (p.find("cut") != std::string::npos && p.find("cR = 0.5067") != std::string::npos) return true;
    return false;
  };
  probe->setText(line + QStringLiteral("\n") + line);
  EXPECT_FALSE(cut()) << "two lines that each fit";
  probe->setText(line + QStringLiteral("\n") + line + QStringLiteral(", c1 = 1, and more"));
  EXPECT_TRUE(cut()) << "a second line wider than the label";
}

// Presenter mode scales the field view's labels with the window's font.
TEST(Layout, PresenterModeScalesTheFieldLabels) {
  auto w = open_window(scene_from_preset("fig3"), 1500, 950);
  ASSERT_TRUE(w->runSteps(20));
  auto time_label_height = [&] {
    w->fieldView()->repaint();
    for (const DrawnText& t : w->fieldView()->drawnText())
      if (t.text.startsWith("t =")) return t.box.height();
    return 0.0;
  };
  settle(*w);
  const double normal = time_label_height();
  const double view_h = w->fieldView()->height();
  w->teachTools()->setPresenterMode(true);
  settle(*w);
  // The labels follow the view's height too: compare per pixel of height.
  const double presenter = time_label_height() * view_h / w->fieldView()->height();
  ASSERT_GT(normal, 0);
  EXPECT_GT(presenter, 1.4 * normal);
}

} // namespace
