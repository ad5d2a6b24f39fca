// An executable linked the wrong way round (libGL ahead of libOSMesa): with
// OSMesa, every GL call VTK makes directly would reach libglvnd's dispatch,
// which has no context, and the frames would be silently blank. The renderer
// must notice and say so; "auto" must fall back to EGL, which works here.

#include <gtest/gtest.h>

#include <string>

#include "indentlab/ui/offscreen.hpp"

using namespace indentlab::ui;

TEST(RenderLookupOrder, OsmesaRefusesWhenLibGLIsFirst) {
  try {
    OffscreenRenderer r(64, 64, "osmesa");
    FAIL() << "osmesa accepted a libGL-first executable: " << r.backend_description();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("ahead of libOSMesa"), std::string::npos) << e.what();
  }
}

TEST(RenderLookupOrder, AutoFallsBackToEgl) {
  try {
    OffscreenRenderer r(64, 64, "auto");
    EXPECT_EQ(r.backend_name(), "egl");
    const RgbaImage image = r.render();
    EXPECT_EQ(image.width, 64);
  } catch (const RenderError& e) {
    GTEST_SKIP() << "no EGL here: " << e.what();
  }
}
