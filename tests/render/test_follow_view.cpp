// A field view that follows a sliding punch (follow_view.hpp, docs/sliding.md
// "Following the punch") as the frame export draws it (FieldScene offscreen):
// whole-width frames of a field that moves with the punch,
//   g(x, depth) = exp(-((x - x_p)^2 + depth^2) / s^2),   x_p = U t,
// at four times. The reference is the frames' own nodes: the image column of
// the field's peak (the mean column of the pixels in its top colour bin, a
// bin 2 s sqrt(ln(256/255)) = 0.05 d across, symmetric about x_p) must be the
// same in every frame to within 1 px, and where the camera maps x_p; beyond
// the grid's end the window shows the background, not the field.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "indentlab/error.hpp"
#include "indentlab/frame.hpp"
#include "indentlab/ui/field_scene.hpp"
#include "indentlab/ui/field_style.hpp"
#include "indentlab/ui/frame_export.hpp"
#include "indentlab/ui/offscreen.hpp"

using namespace indentlab;
using namespace indentlab::ui;

namespace {

constexpr int kWidth = 1000, kHeight = 500;
constexpr double kS = 0.4, kU = 1.5;

/// The whole-width frame x in [-2, 2], depth [0, 1] at h = 0.01 of g about x_p.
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
    for (int i = 0; i < f.nx; ++i) {
      const double x = f.x0 + i * f.h - x_p, d = j * f.h;
      f.values[static_cast<size_t>(j) * f.nx + i] =
          static_cast<float>(std::exp(-(x * x + d * d) / (kS * kS)));
    }
  return f;
}

ViewOptions follow_options(bool follow) {
  ViewOptions v;
  v.show_punch = v.show_contact = false;
  v.show_colour_bar = v.show_time_label = false;
  v.follow_range = false;
  v.range_min = -1;
  v.range_max = 1;
  v.follow_punch = follow;
  return v;
}

const unsigned char* pixel(const RgbaImage& im, int col, int row) {
  return &im.rgba[4 * (static_cast<size_t>(row) * im.width + col)];
}

/// The mean column of the pixels of row `row` in the colour table's top bin.
double peak_column(const RgbaImage& im, int row) {
  const std::uint32_t top = colour_table(true)[255];
  double sum = 0;
  int n = 0;
  for (int c = 0; c < im.width; ++c) {
    const unsigned char* p = pixel(im, c, row);
    if (((std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2]) == top) sum += c + 0.5, ++n;
  }
  return n > 0 ? sum / n : NAN;
}

/// The punch's column in each frame (the field's peak two cells down), and
/// where the camera puts x_p.
struct Columns {
  std::vector<double> peak, camera;
};
Columns render_sequence(bool follow) {
  OffscreenRenderer r(kWidth, kHeight, "auto");
  FieldScene scene;
  scene.attach(r.window());
  Columns out;
  for (double x_p : {0.0, 0.35, 0.7, 1.05}) {
    const Frame f = moving_frame(x_p);
    scene.update(f, follow_options(follow));
    const RgbaImage im = r.render();
    const auto at = scene.to_display(x_p, -2 * f.h);
    const int row = kHeight - 1 - static_cast<int>(std::lround(at[1] - 0.5));
    out.peak.push_back(peak_column(im, row));
    out.camera.push_back(at[0]);
    std::printf("x_p %.2f: peak column %.2f, camera %.2f\n", x_p, out.peak.back(), at[0]);
  }
  return out;
}

} // namespace

TEST(FollowView, ThePunchStaysAtOneColumnWhereItsFieldIs) {
  const Columns c = render_sequence(true);
  for (size_t k = 0; k < c.peak.size(); ++k) {
    ASSERT_FALSE(std::isnan(c.peak[k])) << "frame " << k << ": no peak drawn";
    EXPECT_NEAR(c.peak[k], c.peak[0], 1.0) << "frame " << k << ": the punch moved on screen";
    EXPECT_NEAR(c.peak[k], c.camera[k], 1.0) << "frame " << k << ": the field's peak is not at x_p";
  }
  // The window at x_p = 1.05 reaches x = 2.05, past the grid's end at x = 2:
  // the background there; the field just inside it.
  const Frame f = moving_frame(1.05);
  OffscreenRenderer r(kWidth, kHeight, "auto");
  FieldScene scene;
  scene.attach(r.window());
  scene.update(f, follow_options(true));
  const RgbaImage im = r.render();
  const auto beyond = scene.to_display(2.04, -0.1);
  const auto inside = scene.to_display(1.3, -0.1);
  const unsigned char* b = pixel(im, static_cast<int>(beyond[0]), kHeight - 1 - static_cast<int>(beyond[1]));
  const unsigned char* in = pixel(im, static_cast<int>(inside[0]), kHeight - 1 - static_cast<int>(inside[1]));
  const ViewOptions o;
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(b[k], 255 * o.background[k], 1.5) << "channel " << k << " beyond the grid";
  EXPECT_GT(std::abs(in[0] - b[0]) + std::abs(in[1] - b[1]) + std::abs(in[2] - b[2]), 10)
      << "the field inside";
}

TEST(FollowView, WithoutFollowingThePunchCrossesTheView) {
  const Columns c = render_sequence(false);
  EXPECT_GT(c.peak.back() - c.peak.front(), 100) << "the whole width is shown, the punch moves right";
}

TEST(FollowView, TheFollowOptionTakesAutoOffOrAWidth) {
  EXPECT_EQ(parse_follow("auto", "--follow"), "auto");
  EXPECT_EQ(parse_follow("off", "--follow"), "off");
  EXPECT_EQ(parse_follow("0.8", "--follow"), "0.8");
  for (const char* bad : {"", "0", "-1", "1x", "nan", "inf", "on"}) {
    try {
      parse_follow(bad, "--follow");
      ADD_FAILURE() << "'" << bad << "' taken";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("--follow"), std::string::npos) << m;
      EXPECT_NE(m.find("auto, off, or its width in d (> 0)"), std::string::npos) << m;
    }
  }
}
