// The GUI under faults of the machine, under Xvfb:
//  - saving the run, exporting the view (PNG) and the plot data (CSV) to a
//    full place and to a read-only place fail with the cause in the banner,
//    leave nothing there, and keep the run: it is saved elsewhere afterwards;
//  - a .partial run file (a run still being written, or cut short) opens and
//    replays; a damaged one is refused with the path in the banner.
// The full place is a small tmpfs mounted in this process's own mount
// namespace (root only; nothing is mounted for the rest of the machine); the
// read-only place a read-only bind mount there, or a chmod 555 directory when
// not root (root ignores permission bits). Without either, the test skips.

#include <sched.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QSurfaceFormat>

#include "gui_harness.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/run_controller.hpp"
#include "indentlab/output.hpp"
#include "indentlab/scene.hpp"
#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace indentlab;
using gui::MainWindow;
using gui::RunState;

using gui::testing::pump;

std::unique_ptr<MainWindow> finished_run() {
  Scene scene = scene_from_preset("fig2");
  scene.time.t_end = 0.5;
  auto w = gui::testing::open_window(scene);
  w->controller().setPaced(false);
  w->runOrPause();
  QElapsedTimer c;
  c.start();
  while (w->controller().state() != RunState::Finished && c.elapsed() < 30000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  pump(100);
  return w;
}

bool mount_namespace() {
  static const bool ok = ::geteuid() == 0 && ::unshare(CLONE_NEWNS) == 0 &&
                         ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) == 0;
  return ok;
}

fs::path fresh(const std::string& name) {
  return indentlab::testing::fresh_scratch_dir_for_test("indentlab_gui_faults_" + name);
}

/// Only `allowed` (file names) in dir.
void expect_only(const fs::path& dir, const std::set<std::string>& allowed) {
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_TRUE(allowed.count(e.path().filename().string())) << "left behind: " << e.path();
}

/// Save, PNG and CSV into `place` fail with `cause` in the banner; the run is
/// then saved into `good`.
void expect_refused_and_run_kept(MainWindow& w, const fs::path& place, const std::string& cause,
                                 const fs::path& good) {
  const auto q = [](const fs::path& p) { return QString::fromStdString(p.string()); };
  EXPECT_FALSE(w.saveRun(q(place / "run.h5")));
  EXPECT_NE(w.bannerText().indexOf(QString::fromStdString(cause)), -1) << w.bannerText().toStdString();
  EXPECT_NE(w.bannerText().indexOf(q(place)), -1) << w.bannerText().toStdString();
  std::printf("  save: %s\n", w.bannerText().toStdString().c_str());
  EXPECT_FALSE(w.exportView(q(place / "view.png")));
  EXPECT_NE(w.bannerText().indexOf(QString::fromStdString(cause)), -1) << w.bannerText().toStdString();
  std::printf("  PNG:  %s\n", w.bannerText().toStdString().c_str());
  EXPECT_FALSE(w.exportPlotData(q(place / "plots.csv")));
  EXPECT_NE(w.bannerText().indexOf(QString::fromStdString(cause)), -1) << w.bannerText().toStdString();
  std::printf("  CSV:  %s\n", w.bannerText().toStdString().c_str());
  // The run is still there.
  ASSERT_TRUE(w.saveRun(q(good / "run.h5"))) << w.bannerText().toStdString();
  EXPECT_TRUE(read_run_file((good / "run.h5").string()).complete);
  EXPECT_TRUE(w.exportView(q(good / "view.png")));
  EXPECT_TRUE(w.exportPlotData(q(good / "plots.csv")));
}

} // namespace

TEST(GuiFaults, SaveAndExportToAFullPlaceShowTheCauseAndKeepTheRun) {
  if (!mount_namespace()) GTEST_SKIP() << "a full place needs a tmpfs in a mount namespace (root)";
  const fs::path dir = fresh("full"), full = dir / "full", good = dir / "good";
  fs::create_directories(full);
  fs::create_directories(good);
  ASSERT_EQ(::mount("tmpfs", full.c_str(), "tmpfs", 0, "size=8k"), 0);
  {
    std::ofstream filler(full / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    for (int i = 0; i < 8 && filler; ++i)
      filler << block << std::flush;
  }
  auto w = finished_run();
  ASSERT_EQ(w->controller().state(), RunState::Finished);
  expect_refused_and_run_kept(*w, full, "No space left on device", good);
  expect_only(full, {"filler"});
  ::umount2(full.c_str(), MNT_DETACH);
}

TEST(GuiFaults, SaveAndExportToAReadOnlyPlaceShowTheCauseAndKeepTheRun) {
  const fs::path dir = fresh("ro"), ro = dir / "ro", good = dir / "good";
  fs::create_directories(ro);
  fs::create_directories(good);
  std::string cause;
  bool mounted = false;
  if (mount_namespace() && ::mount(ro.c_str(), ro.c_str(), nullptr, MS_BIND, nullptr) == 0 &&
      ::mount(nullptr, ro.c_str(), nullptr, MS_BIND | MS_REMOUNT | MS_RDONLY, nullptr) == 0) {
    mounted = true;
    cause = "Read-only file system";
  } else if (::geteuid() != 0) {
    ::chmod(ro.c_str(), 0555);
    cause = "Permission denied";
  } else {
    GTEST_SKIP() << "root without a mount namespace: no read-only place to test";
  }
  auto w = finished_run();
  ASSERT_EQ(w->controller().state(), RunState::Finished);
  expect_refused_and_run_kept(*w, ro, cause, good);
  expect_only(ro, {});
  if (mounted) ::umount2(ro.c_str(), MNT_DETACH);
  ::chmod(ro.c_str(), 0755);
}

TEST(GuiFaults, APartialRunFileOpensAndADamagedOneSaysWhy) {
  const fs::path dir = fresh("partial");
  auto w = finished_run();
  ASSERT_EQ(w->controller().state(), RunState::Finished);
  ASSERT_TRUE(w->saveRun(QString::fromStdString((dir / "run.h5").string()))) << w->bannerText().toStdString();
  {
    // Written by the solver's writer and left unfinished: the destructor
    // flushes and keeps RUN.h5.partial with complete = 0.
    const RunFile src = read_run_file((dir / "run.h5").string());
    RunWriter writer((dir / "cut.h5").string(), src.scene_json, {}, src.x, src.y);
    const std::size_t nx = src.x.size();
    for (std::size_t k = 0; k < src.t.size() / 2; ++k) {
      const auto row = [&](const std::vector<double>& a) {
        return std::vector<double>(a.begin() + static_cast<long>(k * nx),
                                   a.begin() + static_cast<long>((k + 1) * nx));
      };
      writer.append_step(src.t[k], src.X[k], src.X_subgrid[k], src.P[k], src.p[k], row(src.sigma_yy),
                         row(src.v), row(src.u));
    }
    writer.flush(static_cast<long>(src.t.size() / 2));
  }
  const QString partial = QString::fromStdString((dir / "cut.h5.partial").string());
  ASSERT_TRUE(fs::exists(partial.toStdString()));
  EXPECT_TRUE(w->openRun(partial)) << w->bannerText().toStdString();
  EXPECT_TRUE(w->replaying());
  EXPECT_GT(w->historySize(), 5u);
  // Damaged: cut in half.
  const fs::path damaged = dir / "damaged.h5.partial";
  {
    std::ifstream in(partial.toStdString(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(damaged, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  EXPECT_FALSE(w->openRun(QString::fromStdString(damaged.string())));
  EXPECT_NE(w->bannerText().indexOf(QString::fromStdString(damaged.string())), -1)
      << w->bannerText().toStdString();
  std::printf("  damaged partial: %s\n", w->bannerText().toStdString().c_str());
}
