// The fault table for the files IndentLab writes besides the run file:
// a sweep's folder, sweep.json, results.csv and results.h5
// (and, where the renderer is built, frames and paper figures). Every
// writer goes through the one output path of files.hpp, so each must fail as
// the run file does (test_faults.cpp): exit 1 (2 for a folder that cannot be
// made at all), exactly one line on stderr naming the file and the cause,
// no HDF5 diagnostics, nothing left half-written, and nothing already
// written lost: the rows a sweep finished stay in results.csv and the next
// run (--resume on a disk with room) completes the sweep.
//
// Full disks and read-only folders as in test_faults.cpp (disk.hpp): a small
// tmpfs or a read-only bind mount in this process's own mount namespace
// (root), else the faultfs shim; the read-only rows skip without a mount
// namespace.

#include <gtest/gtest.h>

#include <sys/mount.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "child.hpp"
#include "disk.hpp"
#include "indentlab/error.hpp"
#include "indentlab/files.hpp"
#include "indentlab/output.hpp"
#include "indentlab/sweep.hpp"

using namespace reliability;
using namespace indentlab;

namespace {

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

/// A sweep of two fig2 cases on a coarse grid (about a second).
fs::path two_case_spec(const fs::path& dir) {
  const fs::path spec = dir / "spec.json";
  std::ofstream(spec) << R"({"name": "two", "base": {"preset": "fig2"},
    "set": {"grid.dx": 0.02, "output.snapshot_interval": 0}, "axes": {"motion.V": [0.02, 0.03]}})";
  return spec;
}

ChildOptions sweep_options(ChildOptions o = {}) {
  o.exe = INDENTLAB_SWEEP_EXE;
  return o;
}

/// One line from indentlab-sweep naming `cause`, without HDF5's diagnostics.
void expect_one_line(const std::string& err, const std::string& cause) {
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_EQ(err.rfind("indentlab-sweep: ", 0), 0u) << err;
  EXPECT_TRUE(contains(err, cause)) << "message lacks '" << cause << "': " << err;
  EXPECT_FALSE(contains(err, "HDF5")) << err;
  std::printf("  user sees: %s", err.c_str());
}

/// No partial file (NAME.partial, NAME.new.PID) is left in the folder.
void expect_no_partials(const fs::path& dir) {
  if (!fs::exists(dir)) return;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_FALSE(contains(name, ".partial") || contains(name, ".new.")) << "left behind: " << name;
  }
}

/// The ok rows of a sweep's results.csv (none when it is missing).
int ok_rows(const fs::path& csv, const std::vector<std::string>& columns) {
  if (!fs::exists(csv)) return 0;
  bool torn = false;
  int n = 0;
  for (const auto& r : read_sweep_csv(csv.string(), columns, &torn))
    n += r.status == "ok" ? 1 : 0;
  EXPECT_FALSE(torn) << csv;
  return n;
}

} // namespace

// A disk that fills while the sweep writes its folder: at every size from
// the first file to the last (results.h5), one line naming the cause; the
// rows finished before stay in results.csv; a --resume with room completes.
TEST(FaultsWriters, SweepOnAFullDiskAtEverySize) {
  const fs::path dir = fresh_dir("writers");
  const fs::path spec = two_case_spec(dir);
  const SweepSpec parsed = sweep_spec_from_file(spec.string());
  const auto columns = sweep_columns(parsed);
  int failed = 0, fitted = 0;
  for (std::uint64_t kib : {0, 4, 8, 12, 16, 20, 24, 28, 64}) {
    SCOPED_TRACE(std::to_string(kib) + " KiB");
    Disk disk(dir / ("disk" + std::to_string(kib)), kib << 10);
    const fs::path out = disk.dir() / "sweep";
    Child c({spec.string(), "--out", out.string(), "--quiet"}, dir, 0, sweep_options(disk.options()));
    ASSERT_TRUE(c.wait(120));
    std::printf("  %s, %3llu KiB: exit %d\n", disk.mechanism(), static_cast<unsigned long long>(kib),
                c.code());
    expect_no_partials(out);
    if (c.code() == 0) {
      ++fitted;
      EXPECT_EQ(ok_rows(out / "results.csv", columns), 2);
      EXPECT_TRUE(fs::exists(out / "results.h5"));
      continue;
    }
    ++failed;
    EXPECT_TRUE(c.code() == 1 || c.code() == 2) << c.err();
    expect_one_line(c.err(), "No space left on device");
    const int before = ok_rows(out / "results.csv", columns);
    if (!fs::exists(out / "sweep.json")) continue; // nothing of it was written
    // The folder moved where there is room: the sweep continues from what
    // it kept, runs only the cases it lacks, and completes.
    const fs::path room = dir / ("room" + std::to_string(kib));
    fs::copy(out, room, fs::copy_options::recursive);
    Child again({spec.string(), "--out", room.string(), "--resume"}, dir, 0, sweep_options());
    ASSERT_TRUE(again.wait(120));
    EXPECT_EQ(again.code(), 0) << again.err();
    EXPECT_EQ(ok_rows(room / "results.csv", columns), 2);
    EXPECT_TRUE(fs::exists(room / "results.h5"));
    EXPECT_TRUE(contains(again.err(), " " + std::to_string(before) + " kept from before")) << again.err();
    expect_no_partials(room);
    std::printf("    kept %d finished rows; --resume with room: exit %d, %s", before, again.code(),
                again.err().c_str());
  }
  EXPECT_GE(failed, 5);
  EXPECT_GE(fitted, 1);
}

// A full disk while results.h5 is rewritten at the end of a --resume: the
// old results.h5 and results.csv are left as they were.
TEST(FaultsWriters, SweepTableRewriteOnAFullDiskKeepsTheOldTables) {
  const fs::path dir = fresh_dir("writers");
  const fs::path spec = two_case_spec(dir);
  Disk disk(dir / "disk", 1u << 20);
  const fs::path out = disk.dir() / "sweep";
  Child first({spec.string(), "--out", out.string(), "--quiet"}, dir, 0, sweep_options(disk.options()));
  ASSERT_TRUE(first.wait(120));
  ASSERT_EQ(first.code(), 0) << first.err();
  const std::string csv = slurp(out / "results.csv"), h5 = slurp(out / "results.h5");
  disk.set_free(0);
  Child again({spec.string(), "--out", out.string(), "--quiet", "--resume"}, dir, 0,
              sweep_options(disk.options()));
  ASSERT_TRUE(again.wait(120));
  std::printf("  %s, full: exit %d\n", disk.mechanism(), again.code());
  EXPECT_EQ(again.code(), 1) << again.err();
  expect_one_line(again.err(), "No space left on device");
  EXPECT_EQ(slurp(out / "results.csv"), csv);
  EXPECT_EQ(slurp(out / "results.h5"), h5);
  expect_no_partials(out);
}

// results.h5 as h5py and HDF5 read it: built in memory, written whole.
TEST(FaultsWriters, SweepResultsH5IsAnHdf5File) {
  const fs::path dir = fresh_dir("writers");
  const fs::path spec = two_case_spec(dir), out = dir / "sweep";
  Child c({spec.string(), "--out", out.string(), "--quiet"}, dir, 0, sweep_options());
  ASSERT_TRUE(c.wait(120));
  ASSERT_EQ(c.code(), 0) << c.err();
  const std::string h5 = slurp(out / "results.h5");
  ASSERT_GE(h5.size(), 8u);
  EXPECT_EQ(h5.substr(0, 8), "\x89HDF\r\n\x1a\n");
  if (std::system("/usr/bin/python3 -c 'import h5py' 2> /dev/null") != 0) GTEST_SKIP() << "no h5py";
  const std::string cmd = "/usr/bin/python3 -c \"import h5py, sys; f = h5py.File(sys.argv[1], 'r'); "
                          "assert f.attrs['format'] == b'indentlab-sweep' or f.attrs['format'] == "
                          "'indentlab-sweep'; assert list(f['results/case'][()]) == [0, 1]; "
                          "assert [s.decode() if isinstance(s, bytes) else s for s in "
                          "f['results/status'][()]] == ['ok', 'ok']\" " +
                          (out / "results.h5").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// A sweep folder on a read-only mount: refused before any case (exit 2),
// the cause named (not "No such file or directory"), nothing created.
TEST(FaultsWriters, SweepFolderOnAReadOnlyMountNamesTheCause) {
  if (!own_mount_namespace()) GTEST_SKIP() << "needs a mount namespace (root)";
  const fs::path dir = fresh_dir("writers");
  const fs::path spec = two_case_spec(dir), ro = dir / "ro";
  ReadOnlyMount read_only(ro);
  ASSERT_TRUE(read_only.mounted());
  for (const fs::path& out : {ro / "sweep", ro / "a" / "b", ro}) {
    SCOPED_TRACE(out.string());
    Child c({spec.string(), "--out", out.string(), "--quiet"}, dir, 0, sweep_options());
    ASSERT_TRUE(c.wait(60));
    EXPECT_EQ(c.code(), 2) << c.err();
    expect_one_line(c.err(), "Read-only file system");
    EXPECT_FALSE(contains(c.err(), "No such file or directory")) << c.err();
  }
  read_only.unmount();
  EXPECT_TRUE(fs::is_empty(ro));
}

// What the GUI's "Save run" (copy_file_atomically) and its PNG/CSV exports
// and sweep saves (write_file_atomically) go through, called here in
// process: on a full disk at several sizes and on a read-only mount, one
// line naming the file and the cause, the old file as it was, no partial.
TEST(FaultsWriters, SaveAndExportPathsOnAFullDiskAndAReadOnlyMount) {
  if (!own_mount_namespace())
    GTEST_SKIP() << "needs a mount namespace (root): the shim acts on children only";
  const fs::path dir = fresh_dir("writers");
  const std::string big(48u << 10, 'x');
  const fs::path source = dir / "run.h5";
  std::ofstream(source, std::ios::binary) << big;
  const auto expect_refused = [](const auto& write, const fs::path& target, const std::string& cause) {
    try {
      write();
      ADD_FAILURE() << "no error writing " << target;
    } catch (const IoError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(contains(what, target.string())) << what;
      EXPECT_TRUE(contains(what, cause)) << what;
      EXPECT_FALSE(contains(what, "\n")) << what;
      std::printf("  %s\n", what.c_str());
    }
    EXPECT_EQ(slurp(target), "old") << "the old file is kept";
    expect_no_partials(target.parent_path());
  };
  for (std::uint64_t kib : {0, 4, 16, 40}) {
    SCOPED_TRACE(std::to_string(kib) + " KiB");
    Disk disk(dir / ("disk" + std::to_string(kib)), 64u << 10);
    const fs::path csv = disk.dir() / "plots.csv", saved = disk.dir() / "saved.h5";
    std::ofstream(csv) << "old";
    std::ofstream(saved) << "old";
    disk.set_free(kib << 10);
    expect_refused([&] { write_file_atomically(csv.string(), big); }, csv, "No space left on device");
    expect_refused([&] { copy_file_atomically(source.string(), saved.string()); }, saved,
                   "No space left on device");
  }
  const fs::path ro = dir / "ro";
  fs::create_directories(ro);
  std::ofstream(ro / "plots.csv") << "old";
  ReadOnlyMount read_only(ro);
  ASSERT_TRUE(read_only.mounted());
  expect_refused([&] { write_file_atomically((ro / "plots.csv").string(), big); }, ro / "plots.csv",
                 "Read-only file system");
  try {
    make_directories((ro / "sweep").string());
    ADD_FAILURE() << "made a directory on a read-only mount";
  } catch (const IoError& e) {
    EXPECT_TRUE(contains(e.what(), "Read-only file system")) << e.what();
    std::printf("  %s\n", e.what());
  }
  read_only.unmount();
}

#ifdef INDENTLAB_HAVE_RENDER
namespace {

/// fig2 on a coarse grid with frames every 20 steps, the run file in `dir`.
std::vector<std::string> fig2_frames(const fs::path& run, const fs::path& frames) {
  return {"--preset", "fig2",          "--set",   "grid.dx=0.02", "--quiet", "--output", run.string(),
          "--frames", frames.string(), "--every", "20",           "--size",  "160x120"};
}

/// One line from indentlab-batch naming `cause`, without HDF5's diagnostics.
void expect_batch_line(const std::string& err, const std::string& cause) {
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_EQ(err.rfind("indentlab-batch: ", 0), 0u) << err;
  EXPECT_TRUE(contains(err, cause)) << "message lacks '" << cause << "': " << err;
  EXPECT_FALSE(contains(err, "HDF5")) << err;
  std::printf("  user sees: %s", err.c_str());
}

/// Every PNG in `dir` is whole (its signature first, IEND last); returns how many.
int whole_pngs(const fs::path& dir) {
  int n = 0;
  if (!fs::exists(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".png") continue;
    const std::string bytes = slurp(e.path());
    EXPECT_GE(bytes.size(), 20u) << e.path();
    if (bytes.size() < 20) continue;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << e.path();
    EXPECT_EQ(bytes.substr(bytes.size() - 8, 4), "IEND") << e.path() << " is truncated";
    ++n;
  }
  return n;
}

} // namespace

// The regime map drawn after a complete sweep, on a disk with room for the
// tables but not for the map: the sweep is complete (exit 0, as when the map
// cannot be drawn at all: test_faults), the map fails on one line naming the
// cause, and no half-written map is left.
TEST(FaultsWriters, RegimeMapOnAFullDisk) {
  const fs::path dir = fresh_dir("writers");
  const fs::path spec = two_case_spec(dir);
  const auto columns = sweep_columns(sweep_spec_from_file(spec.string()));
  for (std::uint64_t kib : {32, 48, 64, 128}) {
    SCOPED_TRACE(std::to_string(kib) + " KiB");
    Disk disk(dir / ("disk" + std::to_string(kib)), kib << 10);
    const fs::path out = disk.dir() / "sweep";
    Child c({spec.string(), "--out", out.string(), "--quiet"}, dir, 0, sweep_options(disk.options()));
    ASSERT_TRUE(c.wait(120));
    std::printf("  %s, %3llu KiB: exit %d\n", disk.mechanism(), static_cast<unsigned long long>(kib),
                c.code());
    EXPECT_EQ(c.code(), 0) << c.err();
    EXPECT_EQ(ok_rows(out / "results.csv", columns), 2);
    EXPECT_TRUE(fs::exists(out / "results.h5"));
    expect_no_partials(out);
    if (kib == 128) {
      EXPECT_EQ(c.err(), "");
      EXPECT_EQ(whole_pngs(out), 1);
      continue;
    }
    expect_one_line(c.err(), "No space left on device");
    EXPECT_EQ(c.err().rfind("indentlab-sweep: regime map: cannot write '", 0), 0u) << c.err();
    EXPECT_FALSE(fs::exists(out / "regime_map.png"));
  }
}

// Frames on a disk that fills: at every size, one line naming the cause,
// only whole frames on disk, the run file (on a disk with room) readable.
TEST(FaultsWriters, FramesOnAFullDiskAtEverySize) {
  const fs::path dir = fresh_dir("writers");
  int failed = 0;
  for (std::uint64_t kib : {0, 8, 24, 64}) {
    SCOPED_TRACE(std::to_string(kib) + " KiB");
    Disk disk(dir / ("disk" + std::to_string(kib)), kib << 10);
    const fs::path run = dir / ("run" + std::to_string(kib) + ".h5"), frames = disk.dir() / "frames";
    Child c(fig2_frames(run, frames), dir, 0, disk.options());
    ASSERT_TRUE(c.wait(180));
    const int pngs = whole_pngs(frames);
    std::printf("  %s, %3llu KiB: exit %d, %d whole frames\n", disk.mechanism(),
                static_cast<unsigned long long>(kib), c.code(), pngs);
    expect_no_partials(frames);
    if (c.code() == 0) continue;
    ++failed;
    EXPECT_EQ(c.code(), 1) << c.err();
    expect_batch_line(c.err(), "No space left on device");
    const fs::path kept = fs::exists(run) ? run : fs::path(run.string() + ".partial");
    EXPECT_NO_THROW(read_run_file(kept.string())) << kept;
  }
  EXPECT_GE(failed, 3);
}

// indentlab-batch writing into a folder on a read-only mount, below the mount
// (`sub`) and at the mount itself: refused (exit 1 or 2), one line naming the
// cause, nothing created. `args` gives the command line for a dir and a folder.
void expect_read_only_folder_refused(
    const std::string& sub,
    const std::function<std::vector<std::string>(const fs::path&, const fs::path&)>& args, int seconds) {
  const fs::path dir = fresh_dir("writers");
  const fs::path ro = dir / "ro";
  ReadOnlyMount read_only(ro);
  ASSERT_TRUE(read_only.mounted());
  for (const fs::path& out : {ro / sub, ro}) {
    SCOPED_TRACE(out.string());
    Child c(args(dir, out), dir);
    ASSERT_TRUE(c.wait(seconds));
    EXPECT_TRUE(c.code() == 1 || c.code() == 2) << c.err();
    expect_batch_line(c.err(), "Read-only file system");
  }
  read_only.unmount();
  EXPECT_TRUE(fs::is_empty(ro));
}

// A frames folder on a read-only mount: refused (exit 2), the cause named.
TEST(FaultsWriters, FramesFolderOnAReadOnlyMountNamesTheCause) {
  if (!own_mount_namespace()) GTEST_SKIP() << "needs a mount namespace (root)";
  expect_read_only_folder_refused(
      "frames",
      [](const fs::path& dir, const fs::path& frames) { return fig2_frames(dir / "run.h5", frames); }, 180);
}

// A paper figure (its run file, CSV, SVG and PNG) on a disk that fills:
// one line naming the cause at every size, nothing half-written.
TEST(FaultsWriters, PaperFigureOnAFullDiskAtEverySize) {
  const fs::path dir = fresh_dir("writers");
  int failed = 0;
  // fig2's figure: its run file 1.2 MB, then the CSV, the SVG and the PNG
  // (7, 29 and 73 kB). The run file's disk reserve needs more than the three
  // together (1355 KiB fails in it, 1360 KiB holds everything).
  for (std::uint64_t kib : {0, 64, 512, 1290, 1355, 1360, 2048}) {
    SCOPED_TRACE(std::to_string(kib) + " KiB");
    Disk disk(dir / ("disk" + std::to_string(kib)), kib << 10);
    const fs::path fig = disk.dir() / "fig";
    Child c({"--preset", "fig2", "--quiet", "--paper-figure", fig.string()}, dir, 0, disk.options());
    ASSERT_TRUE(c.wait(300));
    std::vector<std::string> names;
    if (fs::exists(fig))
      for (const auto& e : fs::directory_iterator(fig))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    std::string listing;
    for (const auto& n : names)
      listing += " " + n;
    std::printf("  %s, %4llu KiB: exit %d, on disk:%s\n", disk.mechanism(),
                static_cast<unsigned long long>(kib), c.code(), listing.c_str());
    // The run file keeps what it had as fig2.h5.partial (complete = 0), as
    // any run's does; no other file is left half-written.
    for (const auto& n : names) {
      if (n == "fig2.h5.partial") {
        EXPECT_FALSE(read_run_file((fig / n).string()).complete);
        continue;
      }
      EXPECT_FALSE(contains(n, ".partial") || contains(n, ".new.")) << "left behind: " << n;
    }
    whole_pngs(fig);
    if (c.code() == 0) continue;
    ++failed;
    EXPECT_EQ(c.code(), 1) << c.err();
    expect_batch_line(c.err(), "No space left on device");
  }
  EXPECT_GE(failed, 4);
}

// A paper figure's folder on a read-only mount: the cause named.
TEST(FaultsWriters, PaperFigureFolderOnAReadOnlyMountNamesTheCause) {
  if (!own_mount_namespace()) GTEST_SKIP() << "needs a mount namespace (root)";
  expect_read_only_folder_refused(
      "fig",
      [](const fs::path&, const fs::path& fig) {
        return std::vector<std::string>{"--preset", "fig2", "--quiet", "--paper-figure", fig.string()};
      },
      300);
}
#endif
