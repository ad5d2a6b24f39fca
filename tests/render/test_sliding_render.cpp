// A sliding punch's frame covers the whole width x in [-width, width]
// (docs/sliding.md): the renderer must draw it where its nodes are, never
// mirrored about x = 0. The reference is the scene itself: the punch's axis
// x_p = U t and the frame's node positions x0 + i h, mapped to pixels by the
// renderer's camera (VTK's world-to-display transform), against what the
// image shows.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "indentlab/frame.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/ui/field_scene.hpp"
#include "indentlab/ui/offscreen.hpp"

using namespace indentlab;
using namespace indentlab::ui;

namespace {

constexpr int kWidth = 640, kHeight = 360;

/// The sub-Rayleigh slider (U = 0.3) on a coarse, small grid, run to t = 1:
/// the punch's axis is at x_p = 0.3.
Frame slider_frame() {
  Scene scene = scene_from_preset("slide_subrayleigh");
  scene.grid.dx = 0.02;
  scene.grid.width = 1.0;
  scene.grid.depth = 0.8;
  scene.boundary.layer_cells = 10;
  scene.time.t_end = 1.0;
  scene.scheme.threads = 1;
  Simulation sim(scene);
  for (int k = 0; k < sim.steps(); ++k)
    sim.step();
  Frame f;
  fill_frame(sim, FieldKind::SigmaYY, f);
  return f;
}

/// Colour distance (sum of |RGB differences|) of pixel (c, row) from pixel (c0, row).
int distance(const RgbaImage& im, int c, int c0, int row) {
  auto px = [&](int col) { return &im.rgba[4 * (static_cast<size_t>(row) * im.width + col)]; };
  int d = 0;
  for (int k = 0; k < 3; ++k)
    d += std::abs(int(px(c)[k]) - int(px(c0)[k]));
  return d;
}

} // namespace

TEST(SlidingRender, StressUnderThePunchIsDrawnAtItsAxisNotMirrored) {
  const Frame f = slider_frame();
  ASSERT_TRUE(f.whole_width());
  ASSERT_NEAR(f.punch_x, 0.3, 1e-12);
  ASSERT_NEAR(f.x0, -1.0, 1e-12);

  // The node of the largest |sigma_yy| two rows down: under the punch.
  const int j = 2;
  int i_peak = 0;
  float peak = 0;
  for (int i = 0; i < f.nx; ++i) {
    const float v = std::fabs(f.values[static_cast<size_t>(j * f.nx + i)]);
    if (v > peak) peak = v, i_peak = i;
  }
  const double x_peak = f.x0 + i_peak * f.h;
  EXPECT_LE(std::fabs(x_peak - f.punch_x), f.contact_right - f.contact_left) << "the peak is under the punch";

  ViewOptions view;
  view.mirror = true; // asked for, and refused: a whole-width frame is never mirrored
  view.show_punch = view.show_contact = false;
  view.show_colour_bar = view.show_time_label = false;
  view.follow_range = false; // no saturation: the peak's colour is the farthest from zero's
  view.range_min = -peak;
  view.range_max = peak;
  OffscreenRenderer r(kWidth, kHeight, "auto");
  FieldScene scene;
  scene.attach(r.window());
  scene.update(f, view);
  const RgbaImage im = r.render();

  // Image rows run top down; display y bottom up.
  const auto p = scene.to_display(x_peak, -j * f.h);
  const int row = kHeight - 1 - static_cast<int>(std::lround(p[1]));
  const int far_col = static_cast<int>(std::lround(scene.to_display(f.x0 + 2 * f.h, 0)[0]));
  const int right_col = static_cast<int>(std::lround(scene.to_display(-f.x0 - 2 * f.h, 0)[0]));
  ASSERT_GT(right_col - far_col, 200) << "the whole width is shown";
  int best = far_col, best_d = -1;
  for (int c = far_col; c <= right_col; ++c)
    if (distance(im, c, far_col, row) > best_d) best_d = distance(im, c, far_col, row), best = c;
  EXPECT_NEAR(best, p[0], 2.0) << "the stress peak's column against x_peak on the camera";
  const double axis_col = scene.to_display(f.punch_x, 0)[0];
  EXPECT_NEAR(best, axis_col, 2.0 + std::fabs(x_peak - f.punch_x) * (right_col - far_col) / (-2 * f.x0))
      << "the stress peak's column against the punch's axis x_p";

  // Not mirrored: at -x_peak the colour is far from the peak's.
  const int mirror_col = static_cast<int>(std::lround(scene.to_display(-x_peak, 0)[0]));
  EXPECT_LT(distance(im, mirror_col, far_col, row), best_d / 2) << "an image of the peak at -x_peak";
}
