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
                          " --preset fig2 --set grid.dx=0.02 --set time.t_end=0.2 --quiet --frames " + frames.string() +
                          " --every 3 --size 320x180 --video " + film.string();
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
