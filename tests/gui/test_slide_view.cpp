// The field view of a sliding punch (field_view.hpp, docs/sliding.md) as the
// GUI paints it (the painter draws the section under a software renderer):
// the Mach lines against the analytic angle sin(beta) = c / U, the rule of
// tests/render/test_mach_lines.cpp (the pixels the lines change, of their
// colour, fitted; within atan(1 px / the line's length in pixels)).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include <QApplication>
#include <QImage>

#include "indentlab/frame.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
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

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
