// The field view's two OpenGL paths (issue 11, item 1): the surfaceless EGL
// context (the default where it works) against Qt's GLX context on an
// offscreen surface, the path the view had before. Run under Xvfb.
//  - the same frame at the same size draws the same picture on both, within
//    the render tests' thresholds (tests/render/test_render.cpp: mean
//    absolute difference per channel <= 1.5 levels, at most 1 % of the pixels
//    off by more than 24 levels), and the picture is not blank;
//  - two EGL views at once: closing one leaves the other drawing (the
//    surfaceless display is shared; it must outlive every view on it);
//  - a resized EGL view draws at its new size the picture of a GLX view of
//    that size.

#include <cstring>
#include <memory>

#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QSurfaceFormat>

#include "indentlab/frame.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/ui/offscreen.hpp"

namespace {

using namespace indentlab;
using gui::FieldView;

constexpr double kMaxMeanAbs = 1.5, kMaxDiffering = 0.01; // as tests/render/test_render.cpp

/// A frame of sigma_yy part way through the default scene (coarse grid).
const Frame& sample_frame() {
  static const Frame frame = [] {
    Scene s = scene_from_preset("fig2");
    s.grid.dx = 0.02;
    s.grid.width = s.grid.depth = 1.0;
    s.boundary.layer_cells = 10;
    s.time.t_end = 0.4;
    validate(s);
    Simulation sim(s);
    while (!sim.finished())
      sim.step();
    Frame f;
    fill_frame(sim, FieldKind::SigmaYY, f);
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
  EXPECT_TRUE(d.same_size);
  EXPECT_LE(d.mean_abs, kMaxMeanAbs);
  EXPECT_LE(d.differing_fraction, kMaxDiffering);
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

} // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int k = 1; k < argc; ++k)
    if (std::strcmp(argv[k], "--gtest_list_tests") == 0) return RUN_ALL_TESTS();
  QSurfaceFormat::setDefaultFormat(FieldView::surfaceFormat());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
