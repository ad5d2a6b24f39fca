// The field view of a sliding punch (field_view.hpp, docs/sliding.md) as the
// GUI paints it (the painter draws the section under a software renderer):
// the Mach lines against the analytic angle sin(beta) = c / U, the rule of
// tests/render/test_mach_lines.cpp (the pixels the lines change, of their
// colour, fitted; within atan(1 px / the line's length in pixels)); the view
// following the punch against the frames' nodes; the follow option's default.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include <QApplication>
#include <QCheckBox>
#include <QColor>
#include <QImage>

#include "gui_harness.hpp"
#include "indentlab/frame.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/ui/field_style.hpp"
#include "indentlab/ui/mach_lines.hpp"
#include "support/line_fit.hpp"

namespace {

using namespace indentlab;
using gui::FieldView;

/// slide_supersonic (d/100) run to t = 0.8: its frame of div u.
const Frame& supersonic_frame() {
  static const Frame frame = [] {
    Scene s = scene_from_preset("slide_supersonic");
    s.time.t_end = 0.8;
    s.scheme.threads = 1;
    Simulation sim(s);
    while (!sim.finished())
      sim.step();
    Frame f;
    fill_frame(sim, FieldKind::Divergence, f);
    return f;
  }();
  return frame;
}

ui::RgbaImage to_rgba(const QImage& image) {
  const QImage im = image.convertToFormat(QImage::Format_RGBA8888);
  ui::RgbaImage out;
  out.width = im.width();
  out.height = im.height();
  out.rgba.resize(static_cast<size_t>(out.width) * static_cast<size_t>(out.height) * 4);
  for (int y = 0; y < im.height(); ++y)
    std::memcpy(out.rgba.data() + static_cast<size_t>(y) * static_cast<size_t>(out.width) * 4,
                im.constScanLine(y), static_cast<size_t>(out.width) * 4);
  return out;
}

void lines_only(ui::ViewOptions& o, bool mach) {
  o.show_punch = o.show_contact = o.show_wavefronts = o.show_rayleigh = false;
  o.show_mach_lines = mach;
}

} // namespace

TEST(SlideView, PaintedMachLinesAtTheMachAngles) {
  const Frame& f = supersonic_frame();
  FieldView view(nullptr, FieldView::Backend::Painter);
  view.resize(1280, 720);
  lines_only(view.options(), false);
  view.showFrame(f);
  const ui::RgbaImage without = to_rgba(view.grabView());
  lines_only(view.options(), true);
  view.refresh();
  const ui::RgbaImage with = to_rgba(view.grabView());

  const double P[3] = {0.55, 0.95, 0.85}, S[3] = {0.98, 0.55, 0.85};
  for (const ui::MachLine& m : ui::mach_lines(f)) {
    const bool p = m.wave == 'P';
    const double beta = std::asin((p ? 1.0 : std::sqrt(f.kappa)) / f.punch_speed);
    const auto pixels = line_fit::line_pixels(with, without, p ? P : S);
    ASSERT_GT(pixels.size(), 100u) << m.wave;
    const line_fit::Fit fl = line_fit::fit(pixels);
    const double drawn = std::atan(std::fabs(fl.dy / fl.dx)), bound = std::atan(1.0 / fl.length);
    std::printf("%c: painted %.3f deg, asin(c/U) %.3f deg, bound %.3f deg (%.0f px)\n", m.wave,
                drawn * 180 / std::numbers::pi, beta * 180 / std::numbers::pi, bound * 180 / std::numbers::pi,
                fl.length);
    EXPECT_NEAR(drawn, beta, bound) << m.wave;
    // Through its start on the surface (widget y down; line_fit's pixels y up).
    const QPointF s = view.widgetAt(m.from[0], -m.from[1]);
    EXPECT_LE(fl.distance({s.x(), with.height - s.y()}), 1.5) << m.wave << " line's start";
  }
  const auto& texts = view.drawnText();
  int labels = 0;
  for (const auto& t : texts)
    labels += t.text.startsWith(QStringLiteral("P  ")) || t.text.startsWith(QStringLiteral("S  "));
  EXPECT_EQ(labels, 2) << "each line labelled";
}

namespace {

constexpr double kS = 0.4, kU = 1.5;

double g(double x, double depth) {
  return std::exp(-(x * x + depth * depth) / (kS * kS));
}

/// A whole-width frame x in [-2, 2], depth [0, 1] at h = 0.01 of a field that
/// moves with the punch: g = exp(-((x - x_p)^2 + depth^2) / s^2).
Frame moving_frame(double x_p) {
  Frame f;
  f.h = 0.01;
  f.nx = 401;
  f.ny = 101;
  f.x0 = -2;
  f.t = x_p / kU;
  f.punch_x = f.contact_left = f.contact_right = x_p;
  f.punch_speed = kU;
  f.field = FieldKind::SigmaYY;
  f.values.resize(static_cast<size_t>(f.nx) * f.ny);
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i)
      f.values[static_cast<size_t>(j) * f.nx + i] = static_cast<float>(g(f.x0 + i * f.h - x_p, j * f.h));
  return f;
}

int bin_of(double v) {
  const double t = (v + 1) * 256.0 / 2;
  return t <= 0 ? 0 : t >= 255 ? 255 : static_cast<int>(t);
}

} // namespace

// The painted view following the punch over four frames: x_p stays at one
// column (within 1 px, where its field's peak is drawn) and every pixel of
// the field is the analytic field's colour at its centre, by the rule of
// tests/render/test_resample.cpp: none beyond the neighbouring bin, and no
// more pixels in one than the bilinear interpolation error allows, 2 e / (bin
// width) with e = h^2/8 (|g_xx| + |g_yy|) <= h^2/8 * 4 / s^2; beyond the
// grid's end the background.
TEST(SlideView, FollowingKeepsThePunchAtOneColumnAndDrawsItsNodes) {
  FieldView view(nullptr, FieldView::Backend::Painter);
  view.resize(1000, 500);
  ui::ViewOptions& o = view.options();
  o.show_punch = o.show_contact = o.show_wavefronts = o.show_rayleigh = o.show_mach_lines = false;
  o.follow_range = false;
  o.range_min = -1;
  o.range_max = 1;
  o.follow_punch = true;
  const auto& table = ui::colour_table(true);
  const double h = 0.01, allowed = 2 * (h * h / 8 * 4 / (kS * kS)) / (2.0 / 256) + 1e-3;
  double first_column = NAN;
  for (double x_p : {0.0, 0.35, 0.7, 1.05}) {
    view.showFrame(moving_frame(x_p));
    const QImage im = view.grabView().convertToFormat(QImage::Format_RGB32);
    const double column = view.widgetAt(x_p, 0).x();
    const double scale = view.widgetAt(x_p + 1, 0).x() - column; // pixels per d
    if (std::isnan(first_column)) first_column = column;
    EXPECT_NEAR(column, first_column, 1.0) << "x_p = " << x_p << ": the punch moved on screen";
    long pixels = 0, off_by_one = 0, worse = 0, beyond = 0;
    int top_n = 0;
    double top_sum = 0;
    const int row2 = static_cast<int>(view.widgetAt(x_p, 2 * h).y());
    for (int m = 0; m < im.height(); ++m)
      for (int q = 0; q < im.width(); ++q) {
        const auto w = view.worldAt(QPointF(q + 0.5, m + 0.5));
        if (!w || (*w)[1] < 2.5 / scale) continue; // the surface line over the top rows
        const std::uint32_t got = im.pixel(q, m) & 0xffffffu;
        if ((*w)[0] > 2.0) { // past the grid's last node
          beyond +=
              got != (QColor::fromRgbF(float(o.background[0]), float(o.background[1]), float(o.background[2]))
                          .rgb() &
                      0xffffffu);
          continue;
        }
        const int want = bin_of(g((*w)[0] - x_p, (*w)[1]));
        ++pixels;
        if (got == table[static_cast<size_t>(want)]) {
        } else if ((want > 0 && got == table[static_cast<size_t>(want - 1)]) ||
                   (want < 255 && got == table[static_cast<size_t>(want + 1)]))
          ++off_by_one;
        else
          ++worse;
        if (m == row2 && got == table[255]) top_sum += q + 0.5, ++top_n;
      }
    std::printf("x_p %.2f: column %.2f, peak %.2f; %ld pixels, %ld in a neighbouring bin (allowed %.3f), "
                "%ld worse, %ld beyond the grid not background\n",
                x_p, column, top_n ? top_sum / top_n : NAN, pixels, off_by_one, allowed, worse, beyond);
    ASSERT_GT(pixels, 100000);
    EXPECT_EQ(worse, 0) << "x_p = " << x_p;
    EXPECT_LE(static_cast<double>(off_by_one) / static_cast<double>(pixels), allowed) << "x_p = " << x_p;
    EXPECT_EQ(beyond, 0) << "x_p = " << x_p;
    ASSERT_GT(top_n, 0);
    EXPECT_NEAR(top_sum / top_n, column, 1.0) << "x_p = " << x_p << ": the field's peak is not at x_p";
  }
}

// "follow punch": enabled and on for a sliding scene, off and disabled for
// one pressed in place (the main window sets it for every run and replay).
TEST(SlideView, FollowIsOnForASlidingRunOffOtherwise) {
  for (const char* preset : {"slide_transonic", "fig2"}) {
    const bool slides = std::string(preset) != "fig2";
    auto w = gui::testing::open_window(scene_from_preset(preset));
    auto* box = w->findChild<QCheckBox*>("follow_punch");
    ASSERT_NE(box, nullptr);
    EXPECT_EQ(box->isChecked(), slides) << preset;
    EXPECT_EQ(box->isEnabled(), slides) << preset;
    auto* view = w->findChild<FieldView*>();
    ASSERT_NE(view, nullptr);
    EXPECT_EQ(view->options().follow_punch, slides) << preset;
  }
}
