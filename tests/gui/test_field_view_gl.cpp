// The field view's two OpenGL paths: the surfaceless EGL
// context (the default where it works) against Qt's GLX context on an
// offscreen surface, the path the view had before. Run under Xvfb.
//  - the same frame at the same size draws the same picture on both, within
//    the render tests' thresholds (tests/support/image_match.hpp: mean
//    absolute difference per channel <= 1.5 levels, at most 1 % of the pixels
//    off by more than 24 levels), and the picture is not blank;
//  - two EGL views at once: closing one leaves the other drawing (the
//    surfaceless display is shared; it must outlive every view on it);
//  - a resized EGL view draws at its new size the picture of a GLX view of
//    that size;
//  - the painted section (QPainter, the field resampled at the view's
//    pixels: what a view on a software renderer draws) against VTK's picture
//    of the same frame at full resolution (the field as a texture of one
//    texel a node), for a grid coarser and one finer than the pixels;
//  - the section is painted where the context renders in software and no
//    backend was asked for, drawn by VTK where one was;
//  - the colour bar's title inside the view down to the smallest view;
//  - the colour bar drawn from its cached image is, pixel for pixel, the bar
//    drawn as 256 rectangles every paint (the way before the cache), at
//    sizes that put its corner at fractions of a pixel; the image is made
//    once for repaints of one map and size, again when the map or the size
//    changes (a cache never rebuilt draws the old map's bar and fails).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QResizeEvent>
#include <QSurfaceFormat>

#include "indentlab/frame.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/ui/offscreen.hpp"

#include "support/image_match.hpp"

namespace {

using namespace indentlab;
using gui::FieldView;

using image_match::expect_within_thresholds;

/// The default scene on a coarse grid, run to t = 0.4 once for every frame below.
const Simulation& sample_run() {
  static const std::unique_ptr<Simulation> sim = [] {
    Scene s = scene_from_preset("fig2");
    s.grid.dx = 0.02;
    s.grid.width = s.grid.depth = 1.0;
    s.boundary.layer_cells = 10;
    s.time.t_end = 0.4;
    validate(s);
    auto run = std::make_unique<Simulation>(s);
    while (!run->finished())
      run->step();
    return run;
  }();
  return *sim;
}

/// A frame of sigma_yy part way through the default scene (coarse grid).
const Frame& sample_frame() {
  static const Frame frame = [] {
    Frame f;
    fill_frame(sample_run(), FieldKind::SigmaYY, f);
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

/// A view of `backend` at w x h showing the sample frame; its picture.
std::unique_ptr<FieldView> open_view(FieldView::Backend backend, int w, int h) {
  auto v = std::make_unique<FieldView>(nullptr, backend);
  v->resize(w, h);
  v->showFrame(sample_frame());
  return v;
}

bool have_egl() {
  for (const auto& b : ui::offscreen_backends())
    if (b == "egl") return true;
  return false;
}

void expect_same_picture(const QImage& a, const QImage& b) {
  const ui::RgbaImage ra = to_rgba(a), rb = to_rgba(b);
  EXPECT_GT(ui::distinct_colours(ra), 300) << "blank frame?";
  EXPECT_GT(ui::distinct_colours(rb), 300) << "blank frame?";
  const ui::ImageDifference d = ui::compare_images(ra, rb);
  expect_within_thresholds(d);
}

TEST(FieldViewGl, EglDrawsWhatGlxDraws) {
  if (!have_egl()) GTEST_SKIP() << "built without EGL";
  auto egl = open_view(FieldView::Backend::Egl, 900, 420);
  auto glx = open_view(FieldView::Backend::Glx, 900, 420);
  ASSERT_EQ(egl->backendName(), "egl");
  ASSERT_EQ(glx->backendName(), "glx");
  expect_same_picture(egl->grabView(), glx->grabView());
}

TEST(FieldViewGl, TwoEglViewsCloseOneKeepTheOther) {
  if (!have_egl()) GTEST_SKIP() << "built without EGL";
  auto a = open_view(FieldView::Backend::Egl, 640, 320);
  auto b = open_view(FieldView::Backend::Egl, 640, 320);
  ASSERT_EQ(a->backendName(), "egl");
  ASSERT_EQ(b->backendName(), "egl");
  const QImage before = b->grabView();
  a.reset();
  b->refresh(); // render again after the other view's context is gone
  expect_same_picture(b->grabView(), before);
}

TEST(FieldViewGl, ResizedEglViewMatchesGlxAtTheNewSize) {
  if (!have_egl()) GTEST_SKIP() << "built without EGL";
  auto egl = open_view(FieldView::Backend::Egl, 500, 300);
  (void)egl->grabView();
  egl->resize(820, 380);
  egl->refresh();
  auto glx = open_view(FieldView::Backend::Glx, 820, 380);
  ASSERT_EQ(egl->grabView().size(), QSize(820, 380));
  expect_same_picture(egl->grabView(), glx->grabView());
}

/// A frame of a smooth field over the whole half-space (sigma_yy, even in
/// x): nx x ny nodes at spacing h, the surface flat, no punch in the view.
Frame smooth_frame(int nx, int ny, double h) {
  Frame f;
  f.nx = nx;
  f.ny = ny;
  f.h = h;
  f.t = 0.5;
  f.field = FieldKind::SigmaYY;
  f.values.resize(static_cast<size_t>(nx) * static_cast<size_t>(ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      f.values[static_cast<size_t>(j) * static_cast<size_t>(nx) + static_cast<size_t>(i)] =
          static_cast<float>(std::cos(8.0 * i * h) * std::cos(6.0 * j * h));
  f.v.assign(static_cast<size_t>(nx), 0.0);
  f.u = f.sigma_yy = f.v;
  f.face.assign(static_cast<size_t>(nx), -1.0); // above the view: the punch is not drawn
  return f;
}

/// The painted section against VTK's, the same frame and size, overlays off
/// but the surface line; the measured difference.
ui::ImageDifference painted_against_vtk(const Frame& f, int w, int h) {
  FieldView vtk(nullptr, FieldView::Backend::Glx), painted(nullptr, FieldView::Backend::Painter);
  EXPECT_FALSE(vtk.sectionPainted());
  EXPECT_TRUE(painted.sectionPainted());
  for (FieldView* v : {&vtk, &painted}) {
    v->options().show_punch = false;
    v->options().show_contact = false;
    v->resize(w, h);
    v->showFrame(f);
  }
  EXPECT_EQ(vtk.colourRange(), painted.colourRange());
  const ui::RgbaImage a = to_rgba(vtk.grabView()), b = to_rgba(painted.grabView());
  EXPECT_GT(ui::distinct_colours(a), 200) << "blank frame?";
  EXPECT_GT(ui::distinct_colours(b), 200) << "blank frame?";
  const ui::ImageDifference d = ui::compare_images(a, b);
  std::printf("%d x %d nodes in %d x %d: mean difference %.3f levels, %.4f of the pixels off by > 24\n", f.nx,
              f.ny, w, h, d.mean_abs, d.differing_fraction);
  return d;
}

// Measured (Mesa llvmpipe 15, Xvfb, 900 x 420): d/50 mean 0.57 levels, 0.0020
// of the pixels off by more than 24; d/400 0.29 and 0.0020. What differs:
// VTK interpolates the colours of the nodes, the painter the values (then
// maps them), and the surface line's antialiasing. The limits are the render
// tests' (1.5 levels, 1 %): the painted picture moved right by one pixel
// measured 2.80 and 1.95 levels (0.011, 0.0097 of the pixels off).
TEST(FieldViewGl, PaintedSectionMatchesVtkOnACoarseGrid) {
  const ui::ImageDifference d = painted_against_vtk(smooth_frame(101, 101, 0.02), 900, 420);
  expect_within_thresholds(d);
}

TEST(FieldViewGl, PaintedSectionMatchesVtkOnAGridFinerThanThePixels) {
  // d/400 over 2 d x 1 d: 1601 x 401 node columns and rows (mirrored) in a
  // field area of about 720 x 180 px.
  const ui::ImageDifference d = painted_against_vtk(smooth_frame(801, 401, 0.0025), 900, 420);
  expect_within_thresholds(d);
}

TEST(FieldViewGl, SoftwareRenderersAreRecognised) {
  for (const char* s : {"llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe", "Software Rasterizer",
                        "Mesa X11 swrast", "Google SwiftShader"})
    EXPECT_TRUE(FieldView::isSoftwareRenderer(QString::fromLatin1(s))) << s;
  for (const char* s : {"Mesa Intel(R) UHD Graphics 620 (KBL GT2)", "NVIDIA GeForce RTX 3060/PCIe/SSE2",
                        "AMD Radeon RX 6600 (navi23, LLVM 15.0.6, DRM 3.49)", "Apple M1", ""})
    EXPECT_FALSE(FieldView::isSoftwareRenderer(QString::fromLatin1(s))) << s;
}

TEST(FieldViewGl, TheSectionIsPaintedOnASoftwareRendererUnlessABackendIsAsked) {
  unsetenv("INDENTLAB_FIELD_GL");
  FieldView automatic(nullptr, FieldView::Backend::Auto);
  if (automatic.painterMode()) GTEST_SKIP() << "no OpenGL context";
  const bool software = FieldView::isSoftwareRenderer(automatic.glRenderer());
  std::printf("GL renderer: %s\n", automatic.glRenderer().toStdString().c_str());
  EXPECT_FALSE(automatic.glRenderer().isEmpty());
  EXPECT_EQ(automatic.sectionPainted(), software);
  FieldView glx(nullptr, FieldView::Backend::Glx);
  EXPECT_FALSE(glx.sectionPainted()) << "a backend asked for draws the section with VTK";
  setenv("INDENTLAB_FIELD_GL", "glx", 1);
  FieldView by_env(nullptr, FieldView::Backend::Auto);
  unsetenv("INDENTLAB_FIELD_GL");
  EXPECT_FALSE(by_env.sectionPainted()) << "INDENTLAB_FIELD_GL=glx";
  EXPECT_EQ(by_env.backendName(), "glx");
}

TEST(FieldViewGl, ColourBarTitleStaysInsideTheView) {
  // The title has two lines (name, [unit]); from the smallest view (the
  // widget's minimum, 200 x 150) up.
  for (FieldView::Backend b : {FieldView::Backend::Painter, FieldView::Backend::Glx})
    for (int h : {150, 170, 200, 260, 350, 500})
      for (int w : {200, 500, 1100}) {
        FieldView v(nullptr, b);
        v.resize(w, h);
        v.showFrame(sample_frame());
        (void)v.grabView();
        const QRectF box = v.colourBarTitleTextBox(), shown = v.colourBarTitleBox();
        const std::string at =
            std::to_string(w) + " x " + std::to_string(h) + " " + v.backendName().toStdString();
        ASSERT_FALSE(box.isEmpty()) << at;
        EXPECT_EQ(shown, box) << at << ": the title is clipped";
        EXPECT_GE(box.top(), 0) << at;
        EXPECT_LE(box.bottom(), h) << at;
        EXPECT_LE(box.right(), w) << at;
      }
}

/// A frame of the speed |d(u, v)/dt| (one sign: the sequential map) of the
/// sample frame's run.
const Frame& speed_frame() {
  static const Frame frame = [] {
    Frame f;
    fill_frame(sample_run(), FieldKind::Speed, f);
    return f;
  }();
  return frame;
}

QImage rgb(const QImage& im) {
  return im.convertToFormat(QImage::Format_RGB32);
}

/// Where two pictures of one size differ (for the failure message).
std::string where_different(const QImage& a, const QImage& b) {
  QRect box;
  long n = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.pixel(x, y) != b.pixel(x, y)) {
        ++n;
        box |= QRect(x, y, 1, 1);
      }
  return std::to_string(n) + " pixels in " + std::to_string(box.x()) + "," + std::to_string(box.y()) + " " +
         std::to_string(box.width()) + " x " + std::to_string(box.height());
}

TEST(FieldViewGl, CachedColourBarIsTheBarDrawnBinByBin) {
  for (FieldView::Backend b : {FieldView::Backend::Painter, FieldView::Backend::Glx})
    for (const QSize size : {QSize(1133, 411), QSize(997, 433), QSize(641, 287), QSize(203, 151)}) {
      const std::string at = std::to_string(size.width()) + " x " + std::to_string(size.height());
      FieldView cached(nullptr, b), direct(nullptr, b);
      direct.setColourBarCache(false);
      for (FieldView* v : {&cached, &direct}) {
        v->resize(size);
        v->showFrame(sample_frame());
      }
      const long builds0 = cached.colourBarBuilds();
      const QImage a = rgb(cached.grabView()), d = rgb(direct.grabView());
      EXPECT_EQ(direct.colourBarBuilds(), 0);
      EXPECT_EQ(cached.colourBarBuilds(), builds0 + 1) << at;
      ASSERT_EQ(a.size(), d.size());
      EXPECT_TRUE(a == d) << at << " " << cached.backendName().toStdString()
                          << ": the cached bar differs: " << where_different(a, d);
      // Repaints of the same map and size: no new image.
      (void)cached.grabView();
      (void)cached.grabView();
      EXPECT_EQ(cached.colourBarBuilds(), builds0 + 1) << at;
      // Another map (signed sigma_yy: diverging; the speed: sequential).
      for (FieldView* v : {&cached, &direct})
        v->showFrame(speed_frame());
      const QImage a2 = rgb(cached.grabView()), d2 = rgb(direct.grabView());
      EXPECT_EQ(cached.colourBarBuilds(), builds0 + 2) << at;
      EXPECT_TRUE(a2 == d2) << at << ": the bar after the map changed: " << where_different(a2, d2);
      EXPECT_FALSE(d2 == d) << at << ": the two maps look alike (the check could not fail)";
      // Another size.
      // (A hidden widget gets its resize event when shown: sent here.)
      for (FieldView* v : {&cached, &direct}) {
        const QSize old = v->size(), now(size.width() - 37, size.height() + 23);
        v->resize(now);
        QResizeEvent e(now, old);
        QApplication::sendEvent(v, &e);
      }
      const QImage a3 = rgb(cached.grabView()), d3 = rgb(direct.grabView());
      EXPECT_EQ(cached.colourBarBuilds(), builds0 + 3) << at;
      EXPECT_TRUE(a3 == d3) << at << ": the bar after a resize: " << where_different(a3, d3);
    }
}

} // namespace
