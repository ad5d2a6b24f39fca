// The Mach lines of a sliding punch (ui/render mach_lines.hpp, docs/sliding.md
// "Mach fronts") as the frame export draws them. Two references the drawing
// did not produce:
// - the analytic Mach angle sin(beta) = c / U (Cole and Huth 1958): the drawn
//   line's pixels (those that change when the lines are switched on) fitted
//   by a straight line whose angle to the image rows must match beta within
//   what the rasterisation allows, atan(1 px / the line's length in pixels)
//   (each end's centre is placed to half a pixel across the line);
// - the field the run computed: along several depths the P front (the first
//   point, coming from ahead of the punch where the solid is at rest, where
//   |div u| reaches half its largest value near the line) and the S front
//   (the same for |curl u|) lie where the waves of the load can be, give or
//   take one cell. With U constant, a wave sent at tau from x_p(tau) + xi
//   touches at t the line at the guide's angle through x_p(t) + xi, so
//   every front lies between the lines at that angle through x_p(t) plus the
//   farthest the contact ever reached behind and ahead of the axis
//   (contact_left - x_p and contact_right - x_p over every step); the guide
//   line starts inside that band, at the contact's leading edge now. The
//   cell is the grid's: measured at t = 0.6, 0.8, 1.0 the fronts reach at
//   most 0.87 cell beyond the band at d/100 and 0.48 cell (of d/200) at d/200.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "indentlab/frame.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/ui/field_scene.hpp"
#include "indentlab/ui/mach_lines.hpp"
#include "indentlab/ui/offscreen.hpp"
#include "support/line_fit.hpp"

using namespace indentlab;
using namespace indentlab::ui;
using line_fit::fit;
using line_fit::Fit;
using line_fit::line_pixels;

namespace {

constexpr int kWidth = 1280, kHeight = 720;
constexpr double kDeg = 180.0 / std::numbers::pi;

/// The preset `name` (d/100) run to t, its frames of div u and curl u, and
/// how far behind and ahead of the punch's axis the contact reached over the
/// run (every step's contact_left - x_p, contact_right - x_p).
struct SlideRun {
  Frame div, curl;
  double behind = 0, ahead = 0;
};
SlideRun run_preset(const char* name, double t) {
  Scene scene = scene_from_preset(name);
  scene.time.t_end = t;
  scene.scheme.threads = 1;
  Simulation sim(scene);
  SlideRun r;
  for (int k = 0; k < sim.steps(); ++k) {
    sim.step();
    r.behind = std::min(r.behind, sim.contact_left() - sim.punch_position());
    r.ahead = std::max(r.ahead, sim.contact_right() - sim.punch_position());
  }
  fill_frame(sim, FieldKind::Divergence, r.div);
  fill_frame(sim, FieldKind::Curl, r.curl);
  return r;
}

ViewOptions lines_only(bool mach) {
  ViewOptions v;
  v.show_punch = v.show_contact = v.show_wavefronts = v.show_rayleigh = false;
  v.show_colour_bar = v.show_time_label = false;
  v.show_mach_lines = mach;
  return v;
}

/// The front in row j of the frame: from the right end of the window
/// [x_line - 0.3, x_line + 0.3] leftwards, the first x where |value| reaches
/// half the window's largest |value|, linear between nodes.
double front_x(const Frame& f, int j, double x_line) {
  auto at = [&](int i) { return std::fabs(f.values[static_cast<size_t>(j) * f.nx + i]); };
  const int i0 = std::max(0, static_cast<int>(std::floor((x_line - 0.3 - f.x0) / f.h)));
  const int i1 = std::min(f.nx - 1, static_cast<int>(std::ceil((x_line + 0.3 - f.x0) / f.h)));
  float peak = 0;
  for (int i = i0; i <= i1; ++i)
    peak = std::max(peak, at(i));
  for (int i = i1; i > i0; --i)
    if (at(i - 1) >= 0.5f * peak) {
      const double a = at(i), b = at(i - 1);
      return f.x0 + (i - (0.5 * peak - a) / (b - a)) * f.h;
    }
  return NAN;
}

const double kP[3] = {0.55, 0.95, 0.85}, kS[3] = {0.98, 0.55, 0.85};

} // namespace

TEST(MachLines, OnlyFasterThanTheWave) {
  Frame f;
  f.x0 = -2;
  f.t = 1;
  f.kappa = 0.3; // c2 = 0.548, cR = 0.504
  f.punch_x = f.contact_right = f.contact_left = 0.3;
  for (double U : {0.3, 0.53}) {
    f.punch_speed = U;
    EXPECT_TRUE(mach_lines(f).empty()) << "U = " << U;
  }
  f.punch_speed = 0.75;
  const auto transonic = mach_lines(f);
  ASSERT_EQ(transonic.size(), 1u);
  EXPECT_EQ(transonic[0].wave, 'S');
  f.punch_speed = 1.5;
  const auto supersonic = mach_lines(f);
  ASSERT_EQ(supersonic.size(), 2u);
  EXPECT_EQ(supersonic[0].wave, 'P');
  EXPECT_EQ(mach_label(supersonic[0]), "P  41.8\u00b0");
  EXPECT_EQ(mach_label(supersonic[1]), "S  21.4\u00b0");
  f.x0 = 0; // a punch pressed in place: no lines
  EXPECT_TRUE(mach_lines(f).empty());
}

TEST(MachLines, DrawnAtTheMachAnglesOnTheFieldsFronts) {
  const SlideRun run = run_preset("slide_supersonic", 0.8);
  const Frame& f = run.div;
  ASSERT_TRUE(f.whole_width());
  ASSERT_DOUBLE_EQ(f.punch_speed, 1.5);
  const double U = f.punch_speed, c2 = std::sqrt(f.kappa);

  OffscreenRenderer r(kWidth, kHeight, "auto");
  FieldScene scene;
  scene.attach(r.window());
  scene.update(f, lines_only(false));
  const RgbaImage without = r.render();
  scene.update(f, lines_only(true));
  const RgbaImage with = r.render();
  if (const char* dir = std::getenv("INDENTLAB_TEST_PNG_DIR")) {
    write_png(with, std::string(dir) + "/mach_lines.png");
    write_png(without, std::string(dir) + "/mach_lines_off.png");
  }

  const auto lines = mach_lines(f);
  ASSERT_EQ(lines.size(), 2u);
  for (const MachLine& m : lines) {
    const bool p = m.wave == 'P';
    const double beta = std::asin((p ? 1.0 : c2) / U);
    const auto pixels = line_pixels(with, without, p ? kP : kS);
    ASSERT_GT(pixels.size(), 100u) << m.wave;
    const Fit fl = fit(pixels);
    const double length = fl.length;
    const double drawn = std::atan(std::fabs(fl.dy / fl.dx));
    const double bound = std::atan(1.0 / length);
    std::printf("%c: drawn %.3f deg, asin(c/U) %.3f deg, bound %.3f deg (%.0f px long)\n", m.wave,
                drawn * kDeg, beta * kDeg, bound * kDeg, length);
    EXPECT_NEAR(drawn, beta, bound) << m.wave << " line's angle in the picture";
    EXPECT_GT(fl.dx * fl.dy, 0) << m.wave << ": back and down from the punch";
    // The drawn line goes through its start on the surface, at the contact's leading edge.
    const auto s = scene.to_display(m.from[0], m.from[1]);
    EXPECT_LE(fl.distance({s[0], s[1]}), 1.5) << m.wave << " line's start";

    // The field's front along depths between the surface's near field and
    // the start circle at the far end.
    const Frame& field = p ? run.div : run.curl;
    const double cot = 1 / std::tan(m.angle), depth = -m.to[1];
    for (double share : {0.2, 0.35, 0.5, 0.65, 0.8}) {
      const int j = static_cast<int>(std::lround(share * depth / f.h));
      const double y = j * f.h;
      const double guide = m.from[0] - y * cot, axis = f.punch_x - y * cot;
      const double x = front_x(field, j, guide);
      std::printf("  depth %.2f: front at %.4f, guide %.4f (%+.1f cells), band %.4f..%.4f\n", y, x, guide,
                  (x - guide) / f.h, axis + run.behind, axis + run.ahead);
      EXPECT_LE(x, axis + run.ahead + f.h) << m.wave << " front ahead of the load's band at depth " << y;
      EXPECT_GE(x, axis + run.behind - f.h) << m.wave << " front behind the load's band at depth " << y;
    }
  }
}

TEST(MachLines, NoneForASubRayleighSlider) {
  const SlideRun run = run_preset("slide_subrayleigh", 0.5);
  ASSERT_TRUE(run.div.whole_width());
  OffscreenRenderer r(320, 180, "auto");
  FieldScene scene;
  scene.attach(r.window());
  scene.update(run.div, lines_only(false));
  const RgbaImage without = r.render();
  scene.update(run.div, lines_only(true));
  const RgbaImage with = r.render();
  EXPECT_EQ(with.rgba, without.rgba) << "no line drawn";
}
