// A film of a run (indentlab-batch --frames DIR --video FILE.mp4): ffmpeg is
// installed by scripts/install-deps.sh, so the film must be made; ffprobe (not
// IndentLab) reads back its frame count and size, which must be those of the
// PNG frames written. Label render.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "indentlab/ui/frame_export.hpp"
#include "indentlab/ui/offscreen.hpp"

namespace fs = std::filesystem;

namespace {

std::string capture(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[512];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0)
    out.append(buf, n);
  pclose(p);
  return out;
}

} // namespace

TEST(Film, FramesBecomeAnMp4OfTheirCountAndSize) {
  ASSERT_TRUE(indentlab::ui::ffmpeg_available())
      << "ffmpeg is not on PATH; scripts/install-deps.sh installs it";
  const fs::path root = fs::path(INDENTLAB_RENDER_OUT_DIR) / "film";
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path frames = root / "frames", film = root / "fig2.mp4";
  // 0.2 / (0.5 * 0.02) = 20 steps, a frame every 3 steps and the last: 7 frames.
  const std::string cmd = std::string(INDENTLAB_BATCH_EXE) +
                          " --preset fig2 --set grid.dx=0.02 --set time.t_end=0.2 --quiet --frames " +
                          frames.string() + " --every 3 --size 320x180 --video " + film.string();
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << cmd;
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(frames))
    pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 7);
  ASSERT_TRUE(fs::exists(film));
  const std::string probe = capture("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                    "stream=nb_read_frames,width,height,codec_name -of csv=p=0 " +
                                    film.string());
  EXPECT_EQ(probe, "h264,320,180," + std::to_string(pngs) + "\n") << probe;
}

namespace {

/// Pixels of the load curve's yellow (1.0, 0.82, 0.25) in a rectangle (fractions of the image).
int yellow_pixels(const indentlab::ui::RgbaImage& img, double x0, double y0, double x1, double y1) {
  int n = 0;
  for (int y = static_cast<int>(y0 * img.height); y < static_cast<int>(y1 * img.height); ++y)
    for (int x = static_cast<int>(x0 * img.width); x < static_cast<int>(x1 * img.width); ++x) {
      const unsigned char* p = &img.rgba[4 * (static_cast<size_t>(y) * img.width + x)];
      n += p[0] > 220 && p[1] > 170 && p[1] < 235 && p[2] < 110;
    }
  return n;
}

} // namespace

// Frames and a film of an impact: the plots layout gains
// a fourth chart, p(t) and P(t), under X(t); a prescribed motion keeps three.
TEST(Film, AnImpactsFramesShowTheLoadAndBecomeAFilm) {
  ASSERT_TRUE(indentlab::ui::ffmpeg_available());
  const fs::path root = fs::path(INDENTLAB_RENDER_OUT_DIR) / "film_impact";
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path frames = root / "frames", film = root / "impact.mp4";
  // impact_cylinder: 220 steps; a frame every 50 and the last: 50 ... 200, 220.
  const std::string cmd = std::string(INDENTLAB_BATCH_EXE) + " --preset impact_cylinder --quiet --frames " +
                          frames.string() + " --every 50 --size 640x480 --layout plots --video " +
                          film.string();
  int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << cmd;
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(frames))
    pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, 5);
  ASSERT_TRUE(fs::exists(film));
  // The chart column is the right 40 %; its bottom quarter is the punch chart,
  // where the load P(t) is drawn in yellow.
  const auto impact = indentlab::ui::read_png((frames / "sigma_yy_00220.png").string());
  EXPECT_GT(yellow_pixels(impact, 0.62, 0.78, 0.99, 0.99), 100);
  const fs::path fig2 = root / "fig2";
  rc = std::system((std::string(INDENTLAB_BATCH_EXE) +
                    " --preset fig2 --set grid.dx=0.02 --set time.t_end=0.2 " + "--quiet --frames " +
                    fig2.string() + " --every 100 --size 640x480 --layout plots")
                       .c_str());
  ASSERT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0);
  const auto prescribed = indentlab::ui::read_png((fig2 / "sigma_yy_00020.png").string());
  EXPECT_LT(yellow_pixels(prescribed, 0.62, 0.78, 0.99, 0.99), 10) << "X(t) chart there, no load curve";
}
