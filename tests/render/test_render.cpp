// Render tests: offscreen frames through OSMesa and EGL with no X
// server. Image baselines live in tests/render/baselines; a missing or failing
// baseline writes the rendered image to the build tree (out/) for a person to
// look at, and the test fails. To (re)make a baseline, look at out/<name>.png
// and copy it to baselines/<name>.png.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "indentlab/frame.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/ui/field_scene.hpp"
#include "indentlab/ui/frame_export.hpp"
#include "indentlab/ui/offscreen.hpp"
#include "indentlab/ui/surface_plots.hpp"

#include "support/image_match.hpp"

namespace fs = std::filesystem;
using namespace indentlab;
using namespace indentlab::ui;

namespace {

constexpr int kWidth = 640, kHeight = 360;
const image_match::Baselines kBaselines{INDENTLAB_BASELINE_DIR, INDENTLAB_RENDER_OUT_DIR};

/// The Fig. 2 scene after `steps` steps, as a frame of `field`.
Frame fig2_frame(FieldKind field, int steps) {
  Scene scene = scene_from_preset("fig2");
  scene.grid.dx = 0.02; // the baselines were drawn at the paper's grid
  scene.scheme.threads = 1;
  Simulation sim(scene);
  for (int k = 0; k < steps; ++k)
    sim.step();
  Frame f;
  fill_frame(sim, field, f);
  return f;
}

RgbaImage render_frame(const std::string& backend, const Frame& frame, const ViewOptions& view) {
  OffscreenRenderer r(kWidth, kHeight, backend);
  FieldScene scene;
  scene.attach(r.window());
  scene.update(frame, view);
  return r.render();
}

ViewOptions guides() {
  ViewOptions v;
  v.show_wavefronts = true;
  v.show_rayleigh = true;
  return v;
}

int run(const std::string& command) {
  const int rc = std::system(command.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string batch() {
  return std::string("env -u DISPLAY ") + INDENTLAB_BATCH_EXE;
}

} // namespace

TEST(Render, NoDisplayIsNeeded) {
  unsetenv("DISPLAY");
  OffscreenRenderer r(64, 64, "auto");
  EXPECT_TRUE(r.backend_name() == "osmesa" || r.backend_name() == "egl");
  EXPECT_NE(r.backend_description().find("GL"), std::string::npos) << r.backend_description();
}

TEST(Render, OsmesaMatchesBaseline) {
  const RgbaImage image = render_frame("osmesa", fig2_frame(FieldKind::SigmaYY, 60), guides());
  EXPECT_GT(distinct_colours(image), 300) << "blank frame?";
  kBaselines.expect_match(image, "fig2_sigma_yy_t060");
}

TEST(Render, OddFieldIsMirroredAndMatchesBaseline) {
  ViewOptions v = guides();
  v.view_depth = 1.2;
  const RgbaImage image = render_frame("osmesa", fig2_frame(FieldKind::U, 60), v);
  EXPECT_GT(distinct_colours(image), 300) << "blank frame?";
  kBaselines.expect_match(image, "fig2_u_t060_depth12");
}

TEST(Render, SequentialFieldWithPlotsMatchesBaseline) {
  const Frame frame = fig2_frame(FieldKind::Speed, 60);
  OffscreenRenderer r(kWidth, kHeight, "osmesa");
  FieldScene scene;
  scene.set_viewport(0, 0, 0.6, 1);
  scene.attach(r.window());
  scene.update(frame, guides());
  SurfacePlots plots;
  plots.attach(r.window(), {0.6, 0, 1, 1});
  std::vector<double> t, X;
  for (int k = 1; k <= 60; ++k) {
    t.push_back(k * 0.01);
    X.push_back(0.18 * k * 0.01);
  }
  plots.update(frame, t, X, 1.0);
  const RgbaImage image = r.render();
  EXPECT_GT(distinct_colours(image), 300) << "blank frame?";
  kBaselines.expect_match(image, "fig2_speed_t060_plots");
}

TEST(Render, EglMatchesOsmesa) {
  const Frame frame = fig2_frame(FieldKind::SigmaYY, 60);
  RgbaImage osmesa = render_frame("osmesa", frame, guides());
  RgbaImage egl;
  try {
    egl = render_frame("egl", frame, guides());
  } catch (const RenderError& e) {
    GTEST_SKIP() << "no EGL here: " << e.what();
  }
  EXPECT_GT(distinct_colours(egl), 300) << "blank EGL frame?";
  const ImageDifference d = compare_images(osmesa, egl);
  image_match::expect_within_thresholds(d);
  if (image_match::beyond_thresholds(d)) {
    kBaselines.keep(osmesa, "backends_osmesa");
    kBaselines.keep(egl, "backends_egl");
  }
}

TEST(Render, EmptyFrameIsNotBlankButCalm) {
  // t = 0: no field yet; the view still shows the solid, the punch and labels.
  Frame f = fig2_frame(FieldKind::SigmaYY, 0);
  const RgbaImage image = render_frame("osmesa", f, guides());
  EXPECT_GT(distinct_colours(image), 20);
}

TEST(Render, UnknownBackendIsAnInputError) {
  EXPECT_THROW(OffscreenRenderer(64, 64, "vulkan"), InputError);
  EXPECT_THROW(OffscreenRenderer(0, 64, "osmesa"), InputError);
}

TEST(Render, PngRoundTrip) {
  RgbaImage a;
  a.width = 3;
  a.height = 2;
  a.rgba = {255, 0,  0,  255, 0,  255, 0,  255, 0,  0,  255, 255,
            10,  20, 30, 255, 40, 50,  60, 255, 70, 80, 90,  255};
  const std::string path = (kBaselines.out_dir() / "roundtrip.png").string();
  write_png(a, path);
  const RgbaImage b = read_png(path);
  EXPECT_EQ(b.width, 3);
  EXPECT_EQ(b.height, 2);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(distinct_colours(a), 6);
  EXPECT_THROW(read_png((kBaselines.out_dir() / "missing.png").string()), RenderError);
}

TEST(RenderBatch, Fig2EveryTenWritesStepsTenToHundred) {
  const fs::path dir = kBaselines.out_dir() / "batch_fig2";
  fs::remove_all(dir);
  const std::string log = (kBaselines.out_dir() / "batch_fig2.log").string();
  ASSERT_EQ(run(batch() + " --preset fig2 --set grid.dx=0.02 --frames " + dir.string() +
                " --field sigma_yy --every 10 2> " + log),
            0);
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.insert(e.path().filename().string());
  std::set<std::string> expected;
  for (int s = 10; s <= 100; s += 10) {
    char n[64];
    std::snprintf(n, sizeof n, "sigma_yy_%05d.png", s);
    expected.insert(n);
  }
  EXPECT_EQ(names, expected);
  const RgbaImage last = read_png((dir / "sigma_yy_00100.png").string());
  EXPECT_EQ(last.width, 1280);
  EXPECT_EQ(last.height, 720);
  EXPECT_GT(distinct_colours(last), 300);
  std::FILE* f = std::fopen(log.c_str(), "r");
  ASSERT_NE(f, nullptr);
  char buf[4096] = {};
  const size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  EXPECT_NE(std::string(buf, n).find("frames: backend "), std::string::npos) << buf;
}

TEST(RenderBatch, LastStepAndSeveralFieldsAndPlots) {
  const fs::path dir = kBaselines.out_dir() / "batch_fields";
  fs::remove_all(dir);
  ASSERT_EQ(run(batch() + " --preset fig2 --set grid.dx=0.02 --set time.t_end=0.25 --frames " + dir.string() +
                " --field u,speed --every 10 --size 320x180 --layout plots --backend egl --quiet"),
            0);
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.insert(e.path().filename().string());
  const std::set<std::string> expected{"u_00010.png",     "u_00020.png",     "u_00025.png",
                                       "speed_00010.png", "speed_00020.png", "speed_00025.png"};
  EXPECT_EQ(names, expected);
}

TEST(RenderBatch, BadValuesExitTwoNamingTheOption) {
  const std::string dir = (kBaselines.out_dir() / "batch_bad").string();
  const std::pair<const char*, const char*> cases[] = {
      {"--field nonsense", "--field"},   {"--every 0", "--every"},      {"--size 10x0", "--size"},
      {"--backend vulkan", "--backend"}, {"--layout grid", "--layout"}, {"--video x.avi", "--video"}};
  for (const auto& [args, option] : cases) {
    const std::string log = (kBaselines.out_dir() / "batch_bad.log").string();
    EXPECT_EQ(run(batch() + " --preset fig2 --frames " + dir + " " + args + " 2> " + log), 2) << args;
    std::FILE* f = std::fopen(log.c_str(), "r");
    ASSERT_NE(f, nullptr);
    char buf[1024] = {};
    const size_t n = std::fread(buf, 1, sizeof buf - 1, f);
    std::fclose(f);
    const std::string msg(buf, n);
    EXPECT_NE(msg.find(option), std::string::npos) << args << ": " << msg;
    EXPECT_EQ(msg.find('\n'), msg.size() - 1) << "one line: " << msg;
  }
  EXPECT_EQ(run(batch() + " --preset fig2 --every 5 2> /dev/null"), 2) << "--every without --frames";
}

TEST(RenderBatch, VideoWithFfmpegOrAClearMessage) {
  const fs::path dir = kBaselines.out_dir() / "batch_video";
  fs::remove_all(dir);
  const fs::path film = kBaselines.out_dir() / "fig2.mp4";
  fs::remove(film);
  const std::string log = (kBaselines.out_dir() / "batch_video.log").string();
  const int rc = run(batch() + " --preset fig2 --set grid.dx=0.02 --set time.t_end=0.2 --frames " +
                     dir.string() + " --every 2 --size 320x180 --video " + film.string() + " 2> " + log);
  if (ffmpeg_available()) {
    EXPECT_EQ(rc, 0);
    EXPECT_TRUE(fs::exists(film) && fs::file_size(film) > 1000);
  } else {
    EXPECT_EQ(rc, 1);
  }
}
