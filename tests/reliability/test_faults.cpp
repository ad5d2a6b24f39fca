// The fault table: faults of the machine around a run, each one
// run through the real indentlab-batch binary as a child process. Every row
// checks what the user sees (exit code, exactly one line on stderr naming the
// file and the cause, never a crash or a hang) and what stays on disk (a
// partial file that reads back with complete = 0 and consistent rows, no
// file claiming complete = 1 after a failed write, targets that are not
// regular files left as they were). docs/engineering/reliability.md gives the table.
//
// Full disks: a small tmpfs mounted in this test process's own mount
// namespace (unshare(CLONE_NEWNS): nothing is mounted for the rest of the
// machine, and it goes away with the process) when that works (root with
// CAP_SYS_ADMIN); else the faultfs LD_PRELOAD shim (faultfs.c), which gives a
// directory a byte budget and fails writes past it with ENOSPC. Each test
// prints the mechanism it used; INDENTLAB_FAULTS_MECHANISM=shim forces the
// shim. Faults a tmpfs cannot produce (rename and fsync failing) always use
// the shim.

#include <gtest/gtest.h>

#include <sched.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "child.hpp"
#include "disk.hpp"
#include "indentlab/error.hpp"
#include "indentlab/files.hpp"
#include "indentlab/output.hpp"
#include "indentlab/scene.hpp"

using namespace reliability;
using namespace indentlab;

namespace {

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

/// The rows of a run file are consistent: one per stored step, t on the
/// step grid, every number finite.
void expect_consistent(const RunFile& f) {
  // The first row is at t = dt (read from the file, not from its scene).
  const double dt = f.t.empty() ? 0.0 : f.t[0];
  const std::size_t n = f.t.size();
  ASSERT_EQ(f.X.size(), n);
  ASSERT_EQ(f.sigma_yy.size(), n * static_cast<std::size_t>(f.nx));
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(f.t[k], static_cast<double>(k + 1) * dt, 1e-9 * (1 + f.t[k])) << "row " << k;
    ASSERT_TRUE(std::isfinite(f.X[k]) && std::isfinite(f.P[k])) << "row " << k;
  }
  for (double v : f.sigma_yy)
    ASSERT_TRUE(std::isfinite(v));
}

/// What a failed run must look like to the user: exit 1, one line, naming
/// `path_part` and `cause`, no HDF5 diagnostics, nothing on stdout.
void expect_one_line_failure(const Child& c, const std::string& path_part, const std::string& cause) {
  const std::string err = c.err();
  EXPECT_EQ(c.code(), 1) << err;
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_EQ(err.rfind("indentlab-batch: ", 0), 0u) << err;
  EXPECT_TRUE(contains(err, path_part)) << "message lacks '" << path_part << "': " << err;
  EXPECT_TRUE(contains(err, cause)) << "message lacks '" << cause << "': " << err;
  EXPECT_FALSE(contains(err, "HDF5-DIAG")) << err;
  std::printf("  user sees: %s", err.c_str());
}

/// The partial file reads back, claims complete = 0 and holds consistent rows.
RunFile expect_readable_partial(const fs::path& partial) {
  RunFile f;
  EXPECT_TRUE(fs::exists(partial)) << partial;
  if (!fs::exists(partial)) return f;
  try {
    f = read_run_file(partial.string());
  } catch (const IoError& e) {
    ADD_FAILURE() << "not readable: " << e.what();
    return f;
  }
  EXPECT_FALSE(f.complete);
  expect_consistent(f);
  std::printf("  on disk: %s, complete = 0, %zu rows, %zu snapshots\n", partial.filename().c_str(),
              f.t.size(), f.snapshot_t.size());
  return f;
}

/// The paper's Fig. 2 on its own grid (d/50, 100 steps): the byte budgets
/// below were measured on it, so the test pins it rather than following the
/// preset's default grid.
std::vector<std::string> fig2(const fs::path& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"--preset", "fig2",     "--set",     "grid.dx=0.02",
                             "--quiet",  "--output", out.string()};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

/// A run of several seconds on one thread even on an idle machine three times
/// faster than this one (60000 steps of 200 x 200 cells: 5.5 s of CPU here),
/// no snapshots; with a progress line on stderr (the first one after a
/// second: a shorter run would end before it, and the faults below must
/// reach a run that is still going). The punch ends at the depth 0.08.
std::vector<std::string> long_run(const fs::path& out) {
  return {"--preset", "fig2",
          "--set",    "grid.dx=0.01",
          "--set",    "time.t_end=300",
          "--set",    "motion.V=0.0002666666666666667",
          "--set",    "scheme.threads=1",
          "--set",    "output.snapshot_interval=0",
          "--output", out.string()};
}

/// Waits until the progress line shows `fraction` of the steps; false if the child ended first.
bool wait_for_progress(Child& c, double fraction, double timeout = 120) {
  const std::regex re(R"(step (\d+)/(\d+))");
  while (c.elapsed() < timeout) {
    if (!c.running()) return false;
    const std::string err = c.err();
    int done = -1, total = -1;
    for (auto it = std::sregex_iterator(err.begin(), err.end(), re); it != std::sregex_iterator(); ++it) {
      done = std::stoi((*it)[1]);
      total = std::stoi((*it)[2]);
    }
    if (total > 0 && done >= fraction * total) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// The last line of stderr (progress lines end with '\r', not '\n').
std::string last_line(const std::string& err) {
  std::string s = err;
  while (!s.empty() && s.back() == '\n')
    s.pop_back();
  const auto p = s.find_last_of("\n\r");
  return p == std::string::npos ? s : s.substr(p + 1);
}

} // namespace

// Two executables are built from this file: test_faults (quick rows) and
// test_faults_midrun (rows that wait for a run to get going: slow label).
// A row of the other group compiles to an unused function.
#define FAULTS_UNUSED_ROW(group, name) [[maybe_unused]] static void group##_##name()
#ifdef INDENTLAB_FAULTS_MIDRUN
#define FAULTS_ROW(group, name) TEST(group, name)
#define QUICK_ROW(group, name) FAULTS_UNUSED_ROW(group, name)
#else
#define FAULTS_ROW(group, name) FAULTS_UNUSED_ROW(group, name)
#define QUICK_ROW(group, name) TEST(group, name)
#endif

// ---------------------------------------------------------------------------
// File system full.

QUICK_ROW(Faults, DiskFullAtStartExitsOneAndLeavesNothing) {
  const fs::path dir = fresh_dir();
  Disk disk(dir / "disk", 0);
  std::printf("  mechanism: %s\n", disk.mechanism());
  const fs::path out = disk.dir() / "run.h5";
  Child c(fig2(out), dir, 0, disk.options());
  ASSERT_TRUE(c.wait(120));
  expect_one_line_failure(c, out.string(), "No space left on device");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

// Regression: "with the disk full, indentlab-batch --output prints a
// multi-line HDF5 error and segfaults (exit 139)". The same run on a 1 MiB
// file system (the case found: snapshots every 0.05 of four fields).
QUICK_ROW(Faults, DiskFullDuringSnapshotsNoSegfault) {
  const fs::path dir = fresh_dir();
  Disk disk(dir / "disk", 1u << 20);
  std::printf("  mechanism: %s\n", disk.mechanism());
  const fs::path out = disk.dir() / "run.h5";
  Child c(fig2(out, {"--set", "output.snapshot_interval=0.05", "--set",
                     "output.fields=[\"u\",\"v\",\"sigma_yy\",\"sigma_xx\"]"}),
          dir, 0, disk.options());
  ASSERT_TRUE(c.wait(120));
  EXPECT_NE(c.code(), -SIGSEGV) << "the disk-full segfault";
  expect_one_line_failure(c, out.string() + ".partial", "No space left on device");
  EXPECT_FALSE(fs::exists(out)) << "a failed run must not take the final name";
  const RunFile f = expect_readable_partial(out.string() + ".partial");
  EXPECT_GT(f.t.size(), 0u);
  EXPECT_GT(f.snapshot_t.size(), 0u);
  EXPECT_LT(f.snapshot_t.size(), 20u);
  // The next run works: the same scene without snapshots fits.
  fs::remove(out.string() + ".partial");
  Child again(fig2(out, {"--set", "output.snapshot_interval=0", "--set", "output.surface_every=10"}), dir, 0,
              disk.options());
  ASSERT_TRUE(again.wait(120));
  EXPECT_EQ(again.code(), 0) << again.err();
  EXPECT_TRUE(read_run_file(out.string()).complete);
}

// Every budget from nothing to enough, in steps: whatever the moment the
// disk fills, the run exits 0 with a complete file or 1 with a readable
// partial one, and no file under either name claims complete = 1 falsely.
QUICK_ROW(Faults, DiskFullAtEveryPointOfARun) {
  const fs::path dir = fresh_dir();
  int failed = 0, succeeded = 0;
  for (std::uint64_t kib : {16, 64, 160, 256, 400, 560, 720, 760, 800, 850, 900, 1000, 1200}) {
    SCOPED_TRACE(std::to_string(kib) + " KiB");
    Disk disk(dir / ("disk" + std::to_string(kib)), kib << 10);
    const fs::path out = disk.dir() / "run.h5";
    Child c(fig2(out, {"--set", "output.snapshot_interval=0.1"}), dir, 0, disk.options());
    ASSERT_TRUE(c.wait(120));
    if (c.code() == 0) {
      ++succeeded;
      EXPECT_TRUE(read_run_file(out.string()).complete);
      EXPECT_FALSE(fs::exists(out.string() + ".partial"));
      continue;
    }
    ++failed;
    expect_one_line_failure(c, out.string(), "No space left on device");
    EXPECT_FALSE(fs::exists(out));
    if (fs::exists(out.string() + ".partial")) expect_readable_partial(out.string() + ".partial");
  }
  std::printf("  mechanism: %s; %d budgets failed cleanly, %d fitted\n",
              Disk(dir / "probe", 4096).mechanism(), failed, succeeded);
  EXPECT_GT(failed, 3);
  EXPECT_GT(succeeded, 0);
}

QUICK_ROW(Faults, RenameFailingKeepsThePartialMarkedIncompleteAndTheOldFile) {
  const fs::path dir = fresh_dir();
  const fs::path out = dir / "run.h5";
  std::ofstream(out) << "old result";
  Child c(fig2(out), dir, 0, shim(dir, {"FAULTFS_RENAME=" + std::to_string(ENOSPC)}));
  ASSERT_TRUE(c.wait(120));
  std::printf("  mechanism: faultfs shim (rename fails with ENOSPC)\n");
  expect_one_line_failure(c, "rename", "No space left on device");
  EXPECT_EQ(slurp(out), "old result") << "the old file is left as it was";
  const RunFile f = expect_readable_partial(out.string() + ".partial");
  EXPECT_EQ(static_cast<long>(f.t.size()), f.steps_done) << "every step is in the partial file";
}

QUICK_ROW(Faults, FsyncFailingKeepsThePartialMarkedIncomplete) {
  const fs::path dir = fresh_dir();
  const fs::path out = dir / "run.h5";
  Child c(fig2(out), dir, 0, shim(dir, {"FAULTFS_FSYNC=" + std::to_string(EIO)}));
  ASSERT_TRUE(c.wait(120));
  std::printf("  mechanism: faultfs shim (fsync fails with EIO)\n");
  expect_one_line_failure(c, "fsync", "Input/output error");
  EXPECT_FALSE(fs::exists(out));
  expect_readable_partial(out.string() + ".partial");
}

QUICK_ROW(Faults, DiskFullDuringSummaryKeepsTheRunAndTheOldSummary) {
  const fs::path dir = fresh_dir();
  const fs::path out = dir / "run.h5";
  Disk disk(dir / "disk", 64u << 10);
  std::printf("  mechanism: %s\n", disk.mechanism());
  const fs::path summary = disk.dir() / "summary.json";
  {
    std::ofstream f(summary);
    f << "old";
  }
  disk.fill();
  Child c(fig2(out, {"--summary", summary.string()}), dir, 0, disk.options());
  ASSERT_TRUE(c.wait(120));
  expect_one_line_failure(c, summary.string(), "No space left on device");
  EXPECT_TRUE(contains(c.err(), "--summary"));
  EXPECT_EQ(slurp(summary), "old");
  EXPECT_FALSE(fs::exists(summary.string() + ".partial"));
  EXPECT_TRUE(read_run_file(out.string()).complete) << "the run file was written before the summary";
}

#ifdef INDENTLAB_HAVE_RENDER
FAULTS_ROW(FaultsMidRun, DiskFullDuringFrameExport) {
  const fs::path dir = fresh_dir();
  Disk disk(dir / "disk", 48u << 10);
  std::printf("  mechanism: %s\n", disk.mechanism());
  const fs::path out = dir / "run.h5", frames = disk.dir() / "frames";
  Child c(fig2(out, {"--frames", frames.string(), "--every", "5", "--size", "320x240"}), dir, 0,
          disk.options());
  ASSERT_TRUE(c.wait(180));
  expect_one_line_failure(c, frames.string(), "No space left on device");
  int pngs = 0;
  if (fs::exists(frames))
    for (const auto& e : fs::directory_iterator(frames)) {
      const std::string name = e.path().filename().string();
      EXPECT_EQ(e.path().extension(), ".png") << "left behind: " << name;
      // A whole PNG: the signature first and the IEND chunk last.
      const std::string bytes = slurp(e.path());
      ASSERT_GE(bytes.size(), 20u) << name;
      EXPECT_EQ(bytes.substr(1, 3), "PNG") << name;
      EXPECT_EQ(bytes.substr(bytes.size() - 8, 4), "IEND") << name << " is truncated";
      ++pngs;
    }
  std::printf("  on disk: %d whole PNG frames, no partial one\n", pngs);
  EXPECT_GT(pngs, 0);
  expect_readable_partial(out.string() + ".partial");
}
#endif

// ---------------------------------------------------------------------------
// The output directory changing under the run.

FAULTS_ROW(FaultsMidRun, OutputDirectoryRemovedMidRun) {
  const fs::path dir = fresh_dir();
  const fs::path sub = dir / "sub", out = sub / "run.h5";
  fs::create_directories(sub);
  Child c(long_run(out), dir);
  ASSERT_TRUE(wait_for_progress(c, 0.2)) << c.err();
  fs::remove_all(sub);
  ASSERT_TRUE(c.wait(120));
  const std::string line = last_line(c.err());
  EXPECT_EQ(c.code(), 1) << c.err();
  EXPECT_TRUE(contains(line, "No such file or directory") && contains(line, "is gone")) << line;
  std::printf("  user sees: %s\n", line.c_str());
  EXPECT_FALSE(fs::exists(sub)) << "nothing is recreated";
}

FAULTS_ROW(FaultsMidRun, OutputDirectoryMadeReadOnlyMidRun) {
  // Root ignores permission bits: the child runs as nobody when we are root.
  ChildOptions as;
  if (::geteuid() == 0) {
    as.uid = 65534;
    as.gid = 65534;
  }
  const fs::path dir = fresh_dir();
  const fs::path sub = dir / "sub", out = sub / "run.h5";
  fs::create_directories(sub);
  ::chmod(dir.c_str(), 0777);
  ::chmod(sub.c_str(), 0777);
  Child c(long_run(out), dir, 0, as);
  if (!wait_for_progress(c, 0.2)) {
    c.wait(10);
    if (c.code() == 126) GTEST_SKIP() << "cannot switch to user nobody";
    FAIL() << c.err();
  }
  ::chmod(sub.c_str(), 0555);
  ASSERT_TRUE(c.wait(120));
  const std::string line = last_line(c.err());
  EXPECT_EQ(c.code(), 1) << c.err();
  EXPECT_TRUE(contains(line, "rename") && contains(line, "Permission denied")) << line;
  std::printf("  user sees: %s\n", line.c_str());
  EXPECT_FALSE(fs::exists(out));
  expect_readable_partial(out.string() + ".partial");
  ::chmod(sub.c_str(), 0755);
}

QUICK_ROW(Faults, ReadOnlyMountAtStartIsBadInput) {
  if (!own_mount_namespace())
    GTEST_SKIP() << "needs a mount namespace (root); permission bits are covered above";
  const fs::path dir = fresh_dir();
  const fs::path ro = dir / "ro";
  ReadOnlyMount read_only(ro);
  ASSERT_TRUE(read_only.mounted());
  Child c(fig2(ro / "run.h5"), dir);
  ASSERT_TRUE(c.wait(60));
  read_only.unmount();
  EXPECT_EQ(c.code(), 2) << c.err();
  EXPECT_EQ(lines(c.err()), 1) << c.err();
  EXPECT_TRUE(contains(c.err(), "Read-only file system")) << c.err();
  std::printf("  user sees: %s", c.err().c_str());
  EXPECT_TRUE(fs::is_empty(ro));
}

// ---------------------------------------------------------------------------
// Output paths that are not regular files: refused before the run (exit 2),
// left exactly as they were.

QUICK_ROW(Faults, OutputThatIsNotARegularFileIsRefusedAndLeftAlone) {
  const fs::path dir = fresh_dir();
  fs::create_directories(dir / "adir");
  std::ofstream(dir / "target.h5") << "target";
  fs::create_symlink(dir / "target.h5", dir / "link.h5");
  ASSERT_EQ(::mkfifo((dir / "fifo.h5").c_str(), 0644), 0);
  const bool root = ::geteuid() == 0;
  if (root) {
    ASSERT_EQ(::mknod((dir / "null").c_str(), S_IFCHR | 0666, ::makedev(1, 3)), 0);
  }
  std::ofstream(dir / "victim") << "victim";
  fs::create_symlink(dir / "victim", dir / "run.h5.partial");

  struct Row {
    std::string name, path, expect;
  };
  std::vector<Row> rows{{"directory", (dir / "adir").string(), "a directory"},
                        {"symlink", (dir / "link.h5").string(), "symbolic link"},
                        {"fifo", (dir / "fifo.h5").string(), "a FIFO"},
                        {"partial_is_symlink", (dir / "run.h5").string(), "run.h5.partial"}};
  if (root) rows.push_back({"device", (dir / "null").string(), "a character device"});
  for (const Row& r : rows) {
    SCOPED_TRACE(r.name);
    Child c(fig2(r.path), dir);
    ASSERT_TRUE(c.wait(60)) << "hung";
    EXPECT_EQ(c.code(), 2) << c.err();
    EXPECT_EQ(lines(c.err()), 1) << c.err();
    EXPECT_TRUE(contains(c.err(), "--output") && contains(c.err(), r.expect)) << c.err();
    std::printf("  %s: %s", r.name.c_str(), c.err().c_str());
  }
  EXPECT_TRUE(fs::is_directory(dir / "adir") && fs::is_empty(dir / "adir"));
  EXPECT_TRUE(fs::is_symlink(dir / "link.h5"));
  EXPECT_EQ(slurp(dir / "target.h5"), "target");
  EXPECT_TRUE(fs::is_fifo(dir / "fifo.h5"));
  EXPECT_TRUE(fs::is_symlink(dir / "run.h5.partial"));
  EXPECT_EQ(slurp(dir / "victim"), "victim");
  if (root) {
    struct stat st {};
    ASSERT_EQ(::lstat((dir / "null").c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device node was replaced";
    EXPECT_EQ(st.st_rdev, ::makedev(1, 3));
  } else {
    std::printf("  device row skipped: mknod needs root\n");
  }
}

QUICK_ROW(Faults, SummaryToADeviceOrFifoIsWrittenDirectly) {
  const fs::path dir = fresh_dir();
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  {
    // Without a reader: an error, not a hang.
    Child c({"--preset", "fig2", "--quiet", "--summary", fifo.string()}, dir);
    ASSERT_TRUE(c.wait(60)) << "hung on a FIFO without a reader";
    expect_one_line_failure(c, fifo.string(), "No such device or address");
  }
  {
    std::string got;
    Child c({"--preset", "fig2", "--quiet", "--summary", fifo.string()}, dir);
    std::thread reader([&] { got = slurp(fifo); });
    ASSERT_TRUE(c.wait(60));
    reader.join();
    EXPECT_EQ(c.code(), 0) << c.err();
    EXPECT_TRUE(contains(got, "\"contact_speed\"")) << got;
    EXPECT_TRUE(fs::is_fifo(fifo));
  }
  if (::geteuid() == 0) {
    const fs::path null = dir / "null";
    ASSERT_EQ(::mknod(null.c_str(), S_IFCHR | 0666, ::makedev(1, 3)), 0);
    Child c({"--preset", "fig2", "--quiet", "--summary", null.string()}, dir);
    ASSERT_TRUE(c.wait(60));
    EXPECT_EQ(c.code(), 0) << c.err();
    struct stat st {};
    ASSERT_EQ(::lstat(null.c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode) && st.st_rdev == ::makedev(1, 3)) << "the device node was replaced";
  }
}

// ---------------------------------------------------------------------------
// Memory.

QUICK_ROW(Faults, OutOfMemoryAtStart) {
  if (kSanitized) GTEST_SKIP() << "address-space limits do not apply under sanitizers";
  const fs::path dir = fresh_dir();
  const fs::path out = dir / "run.h5";
  // About 1.2 GB of grid under a 600 MiB address space (the binary itself needs ~40 MiB).
  Child c(fig2(out, {"--set", "grid.dx=0.001", "--set", "grid.width=5", "--set", "grid.depth=5", "--set",
                     "time.t_end=0.01"}),
          dir, 600.0 * 1024 * 1024);
  ASSERT_TRUE(c.wait(120));
  if (c.code() == 2) GTEST_SKIP() << "this machine refuses the grid before the run: " << c.err();
  expect_one_line_failure(c, "out of memory", "no file written");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

// An address-space cap below what the program's shared libraries need
// (libstdc++, HDF5 and its libcurl/TLS, libgomp: about 27 MiB at start,
// measured with ulimit -v) fails in the dynamic loader, before main: exit
// 127 and the loader's one line, nothing written. The renderer is not among
// them: it is a plugin opened only for frames, films and paper figures.
QUICK_ROW(Faults, MemoryCapBelowTheLibrariesFailsInTheLoaderAndWritesNothing) {
  if (kSanitized) GTEST_SKIP() << "address-space limits do not apply under sanitizers";
  const fs::path dir = fresh_dir();
  const fs::path out = dir / "run.h5";
  Child c(fig2(out), dir, 16.0 * 1024 * 1024);
  ASSERT_TRUE(c.wait(60));
  const std::string err = c.err();
  std::printf("  user sees (exit %d): %s", c.code(), err.c_str());
  EXPECT_EQ(c.code(), 127) << err;
  EXPECT_TRUE(contains(err, "error while loading shared libraries")) << err;
  EXPECT_EQ(lines(err), 1) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

#ifdef INDENTLAB_HAVE_RENDER
// A run without frames never opens the renderer plugin: under a 64 MiB
// address space (the renderer's VTK, Mesa/LLVM and ICU alone are about
// 210 MiB; the batch runner linked with them needed 288 MiB) and with the
// plugin's path pointing nowhere, fig2 runs to a complete file.
QUICK_ROW(Faults, RunWithoutFramesNeverLoadsTheRenderer) {
  if (kSanitized) GTEST_SKIP() << "address-space limits do not apply under sanitizers";
  const fs::path dir = fresh_dir();
  const fs::path out = dir / "run.h5";
  ChildOptions o;
  o.env = {"INDENTLAB_RENDER_PLUGIN=" + (dir / "no-such-renderer.so").string()};
  Child c(fig2(out), dir, 64.0 * 1024 * 1024, o);
  ASSERT_TRUE(c.wait(120));
  EXPECT_EQ(c.code(), 0) << c.err();
  EXPECT_EQ(c.err(), "");
  ASSERT_TRUE(fs::exists(out));
  const RunFile f = read_run_file(out.string());
  EXPECT_TRUE(f.complete);
  EXPECT_EQ(f.t.size(), 100u);
}

// A missing or broken renderer, or one the address space cannot hold, when
// frames or a paper figure are asked for: one line naming the library and
// the cause, exit 1, nothing written (no frame directory, no run file).
QUICK_ROW(Faults, MissingOrBrokenRendererIsOneLineAndExitOne) {
  const fs::path dir = fresh_dir();
  const fs::path missing = dir / "no-such-renderer.so", text = dir / "text.so";
  std::ofstream(text) << "not a shared library\n";
  struct Case {
    std::string plugin, cause;
    double cap;
    std::vector<std::string> args;
  };
  const fs::path frames = dir / "frames", out = dir / "run.h5";
  const std::vector<std::string> with_frames = {"--frames", frames.string()};
  std::vector<Case> cases = {
      {missing.string(), "No such file or directory", 0, with_frames},
      {text.string(), "file too short", 0, with_frames},
      // A shared library that is not the renderer: the LD_PRELOAD shim.
      {INDENTLAB_FAULTFS_LIB, "no indentlab_render_api (not IndentLab's renderer)", 0, with_frames},
      {missing.string(), "No such file or directory", 0, {"--paper-figure", (dir / "fig").string()}},
  };
  // The real renderer under 128 MiB of address space: it cannot be mapped.
  // (With --frames the run is refused before the renderer is opened, exit 2:
  // FramesUnderAMemoryCapRunOrAreRefusedUpFront; a paper figure opens it.)
  if (!kSanitized)
    cases.push_back(
        {"", "failed to map segment", 128.0 * 1024 * 1024, {"--paper-figure", (dir / "fig").string()}});
  for (const Case& k : cases) {
    SCOPED_TRACE(k.plugin + " " + k.args.front());
    ChildOptions o;
    if (!k.plugin.empty()) o.env = {"INDENTLAB_RENDER_PLUGIN=" + k.plugin};
    std::vector<std::string> args =
        k.args.front() == "--paper-figure"
            ? std::vector<std::string>{"--preset", "fig4", "--quiet"}
            : std::vector<std::string>{"--preset", "fig2",     "--set",     "grid.dx=0.02",
                                       "--quiet",  "--output", out.string()};
    args.insert(args.end(), k.args.begin(), k.args.end());
    Child c(args, dir, k.cap, o);
    ASSERT_TRUE(c.wait(120));
    expect_one_line_failure(c, "cannot load the renderer '" + (k.plugin.empty() ? std::string() : k.plugin),
                            k.cause);
    EXPECT_FALSE(fs::exists(frames));
    EXPECT_FALSE(fs::exists(dir / "fig"));
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  }
}

// A run with frames under an address-space cap (ulimit -v) either runs to
// its frames and a complete run file, or is refused before anything is
// opened or written: exit 2, one line naming --frames, the limit and the
// address space it needs. Before, fig2 at d/50 with frames crashed inside
// Mesa's shader compiler at 400 MiB (exit 139, 3 runs in 3, a partial file
// left) and at 500 MiB ran in 1 of 4 (the others: "out of memory", exit 1,
// no frame): glibc's extra malloc arenas for the renderer's threads took
// 320 of the 738 MiB it mapped. The needed figure is the runner's own
// estimate, read from its message; the run must then work exactly at it.
QUICK_ROW(Faults, FramesUnderAMemoryCapRunOrAreRefusedUpFront) {
  if (kSanitized) GTEST_SKIP() << "address-space limits do not apply under sanitizers";
  const fs::path dir = fresh_dir();
  const fs::path frames = dir / "frames", out = dir / "run.h5";
  constexpr double MiB = 1024.0 * 1024.0;
  const std::vector<std::string> args = fig2(out, {"--frames", frames.string(), "--every", "40"});
  auto clean = [&] {
    fs::remove_all(frames);
    fs::remove(out);
    fs::remove(out.string() + ".partial");
  };
  // Refused: exit 2, one line, nothing on disk. Returns the MiB it says it needs.
  auto refused = [&](double cap_mib) {
    SCOPED_TRACE(cap_mib);
    clean();
    Child c(args, dir, cap_mib * MiB);
    EXPECT_TRUE(c.wait(120));
    const std::string err = c.err();
    std::printf("  %.0f MiB: exit %d: %s", cap_mib, c.code(), err.c_str());
    EXPECT_EQ(c.code(), 2) << err;
    EXPECT_EQ(lines(err), 1) << err;
    EXPECT_EQ(err.rfind("indentlab-batch: --frames: needs at least ", 0), 0u) << err;
    char limit[64];
    std::snprintf(limit, sizeof limit, "RLIMIT_AS) is %.0f MiB", cap_mib);
    EXPECT_TRUE(contains(err, limit)) << err;
    EXPECT_FALSE(fs::exists(frames));
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out.string() + ".partial"));
    std::smatch m;
    return std::regex_search(err, m, std::regex(R"(needs at least ([0-9]+) MiB)")) ? std::stod(m[1]) : 0.0;
  };
  // Runs: exit 0, no message, every frame, a complete readable file.
  auto runs = [&](double cap_mib) {
    SCOPED_TRACE(cap_mib);
    clean();
    Child c(args, dir, cap_mib * MiB);
    ASSERT_TRUE(c.wait(120));
    const std::string err = c.err();
    std::printf("  %.0f MiB: exit %d%s%s", cap_mib, c.code(), err.empty() ? "\n" : ": ", err.c_str());
    ASSERT_EQ(c.code(), 0) << err;
    EXPECT_EQ(err, "");
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(frames))
      n += e.path().extension() == ".png" && fs::file_size(e.path()) > 0 ? 1 : 0;
    EXPECT_EQ(n, 3u) << "steps 40, 80 and the last, 100";
    const RunFile f = read_run_file(out.string());
    EXPECT_TRUE(f.complete);
    EXPECT_EQ(f.t.size(), 100u);
    expect_consistent(f);
  };
  const double need = refused(400);
  ASSERT_GT(need, 400);
  std::printf("  the runner's estimate: %.0f MiB\n", need);
  EXPECT_EQ(refused(need - 1), need);
  for (int k = 0; k < 2; ++k)
    runs(need);
  // The cap of the report (500 MiB): it runs if the estimate fits in it.
  if (need <= 500)
    runs(500);
  else
    EXPECT_EQ(refused(500), need);
}

// --paper-figure under an address-space cap: refused before any run,
// directory or file (exit 2, one line naming --paper-figure, the limit and
// the estimate with its parts), or it runs to its figure; at the estimate
// itself it runs (twice). Before, the paper figure had no check: it took
// the one arena and ran into the cap wherever it fell. The estimate
// (batch_main.cpp, docs/engineering/reliability.md "Memory caps") is the larger of the
// runs' phase and the drawing's, measured: fig2 at d/100 peaked at 391 MiB
// under its 449 MiB estimate on this 2-core machine.
QUICK_ROW(Faults, PaperFigureUnderAMemoryCapRunsOrIsRefusedUpFront) {
  if (kSanitized) GTEST_SKIP() << "address-space limits do not apply under sanitizers";
  const fs::path dir = fresh_dir();
  const fs::path fig = dir / "fig";
  constexpr double MiB = 1024.0 * 1024.0;
  const std::vector<std::string> args = {"--preset", "fig2", "--quiet", "--paper-figure", fig.string()};
  auto refused = [&](double cap_mib) {
    SCOPED_TRACE(cap_mib);
    fs::remove_all(fig);
    Child c(args, dir, cap_mib * MiB);
    EXPECT_TRUE(c.wait(120));
    const std::string err = c.err();
    std::printf("  %.0f MiB: exit %d: %s", cap_mib, c.code(), err.c_str());
    EXPECT_EQ(c.code(), 2) << err;
    EXPECT_EQ(lines(err), 1) << err;
    EXPECT_EQ(err.rfind("indentlab-batch: --paper-figure: needs at least ", 0), 0u) << err;
    char limit[64];
    std::snprintf(limit, sizeof limit, "RLIMIT_AS) is %.0f MiB", cap_mib);
    EXPECT_TRUE(contains(err, limit)) << err;
    EXPECT_FALSE(fs::exists(fig)) << "nothing made before the check";
    std::smatch m;
    return std::regex_search(err, m, std::regex(R"(needs at least ([0-9]+) MiB)")) ? std::stod(m[1]) : 0.0;
  };
  auto runs = [&](double cap_mib) {
    SCOPED_TRACE(cap_mib);
    fs::remove_all(fig);
    Child c(args, dir, cap_mib * MiB);
    ASSERT_TRUE(c.wait(300));
    const std::string err = c.err();
    std::printf("  %.0f MiB: exit %d%s%s", cap_mib, c.code(), err.empty() ? "\n" : ": ", err.c_str());
    ASSERT_EQ(c.code(), 0) << err;
    EXPECT_EQ(err, "");
    for (const char* name : {"fig2.png", "fig2.svg", "fig2.csv"})
      EXPECT_GT(fs::file_size(fig / name), 100u) << name;
    EXPECT_TRUE(read_run_file((fig / "fig2.h5").string()).complete);
  };
  const double need = refused(400);
  ASSERT_GT(need, 400);
  std::printf("  the runner's estimate: %.0f MiB\n", need);
  EXPECT_EQ(refused(need - 1), need);
  for (int k = 0; k < 2; ++k)
    runs(need);
}

// A film that fails (ffmpeg exits non-zero after writing part of its
// output, is killed, or is missing from PATH) leaves no FILE.mp4 and no
// temporary: ffmpeg writes FILE.mp4.partial, renamed to FILE.mp4 only once
// it exited 0. The user sees exit 1 and one line naming the film and the
// reason (ffmpeg's own last line); the frames and the complete run file
// stay. Before, the failing ffmpeg's bytes were left as FILE.mp4 and its
// own stderr came on lines of their own. The fakes are shell scripts named
// ffmpeg first on PATH; the last case is the real ffmpeg, whose film must
// appear under its name.
QUICK_ROW(Faults, AFailedFilmLeavesNoFilmAndOneLine) {
  const fs::path dir = fresh_dir();
  const fs::path frames = dir / "frames", out = dir / "run.h5", film = dir / "film.mp4";
  const fs::path failing = dir / "failing", killed = dir / "killed", empty = dir / "empty";
  for (const fs::path& d : {failing, killed, empty})
    fs::create_directories(d);
  // The output is ffmpeg's last argument; write some bytes to it, then fail.
  const std::string write_last = "#!/bin/sh\nfor a; do last=$a; done\nprintf 'not a film' > \"$last\"\n";
  std::ofstream(failing / "ffmpeg") << write_last
                                    << "echo 'Error initializing output stream' >&2\n"
                                       "echo 'fake ffmpeg: cannot allocate memory' >&2\nexit 1\n";
  std::ofstream(killed / "ffmpeg") << write_last << "kill -KILL $$\n";
  for (const fs::path& d : {failing, killed})
    fs::permissions(d / "ffmpeg", fs::perms::owner_all);
  const std::string sys_path = "/usr/local/bin:/usr/bin:/bin";
  const std::vector<std::string> args = fig2(
      out, {"--frames", frames.string(), "--every", "50", "--size", "320x180", "--video", film.string()});
  auto leftovers = [&] {
    std::string names;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().rfind("film", 0) == 0) names += e.path().filename().string() + " ";
    return names;
  };
  struct Case {
    std::string name, path, cause;
  };
  const std::vector<Case> cases = {
      {"fails", failing.string() + ":" + sys_path, "exit 1: fake ffmpeg: cannot allocate memory"},
      {"killed", killed.string() + ":" + sys_path, "SIGKILL"},
      {"missing", empty.string(), "not on PATH"},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.name);
    fs::remove_all(frames);
    fs::remove(out);
    ChildOptions o;
    o.env = {"PATH=" + k.path};
    Child c(args, dir, 0, o);
    ASSERT_TRUE(c.wait(120));
    expect_one_line_failure(c, "cannot make '" + film.string() + "'", k.cause);
    EXPECT_EQ(leftovers(), "") << "no film, no temporary";
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(frames))
      n += e.path().extension() == ".png" ? 1 : 0;
    EXPECT_EQ(n, 2u) << "the frames of steps 50 and 100 stay";
    const RunFile f = read_run_file(out.string());
    EXPECT_TRUE(f.complete);
    EXPECT_EQ(f.t.size(), 100u);
    expect_consistent(f);
  }
  if (std::system("command -v ffmpeg > /dev/null") != 0) GTEST_SKIP() << "ffmpeg not installed";
  // The real ffmpeg under the address-space cap the runner asks for: its
  // estimate covers ffmpeg, a process of its own under the same cap, started
  // with one malloc arena and fixed threads under a cap. The film is made.
  // Before (the estimate without ffmpeg, ffmpeg with its defaults: 551 MiB
  // at 320x180), x264 failed to open its encoder at this cap (415 MiB here).
  if (!kSanitized) {
    constexpr double MiB = 1024.0 * 1024.0;
    Child probe(args, dir, 100 * MiB);
    ASSERT_TRUE(probe.wait(120));
    std::smatch m;
    const std::string said = probe.err();
    ASSERT_TRUE(std::regex_search(said, m, std::regex(R"(needs at least ([0-9]+) MiB)"))) << said;
    EXPECT_TRUE(contains(said, "ffmpeg for --video, a process of its own: ")) << said;
    fs::remove_all(frames);
    fs::remove(out);
    Child c(args, dir, std::stod(m[1]) * MiB);
    ASSERT_TRUE(c.wait(120));
    EXPECT_EQ(c.code(), 0) << c.err();
    EXPECT_EQ(c.err(), "video: wrote " + film.string() + "\n");
    EXPECT_EQ(leftovers(), "film.mp4 ");
    EXPECT_EQ(slurp(film).substr(4, 4), "ftyp") << "an MP4 file";
    fs::remove(film);
    EXPECT_TRUE(read_run_file(out.string()).complete);
  }
  // The real ffmpeg: the film appears under its name, nothing else.
  fs::remove_all(frames);
  fs::remove(out);
  Child c(args, dir);
  ASSERT_TRUE(c.wait(120));
  EXPECT_EQ(c.code(), 0) << c.err();
  EXPECT_EQ(c.err(), "video: wrote " + film.string() + "\n");
  EXPECT_EQ(leftovers(), "film.mp4 ");
  ASSERT_TRUE(fs::exists(film));
  EXPECT_GT(fs::file_size(film), 1000u);
  EXPECT_EQ(slurp(film).substr(4, 4), "ftyp") << "an MP4 file";
  EXPECT_TRUE(read_run_file(out.string()).complete);
}

namespace {

/// A fake ffmpeg first on PATH that starts its film (bytes in its last
/// argument, the temporary), writes its pid to `marker` and then hangs
/// (exec sleep: the pid stays the one written). The run's frames and film.
struct HangingFilm {
  fs::path dir, frames, out, film, marker, bin;
  std::vector<std::string> args;
  ChildOptions options;
  explicit HangingFilm(const fs::path& d)
      : dir(d), frames(d / "frames"), out(d / "run.h5"), film(d / "film.mp4"), marker(d / "ffmpeg.pid"),
        bin(d / "hang") {
    fs::create_directories(bin);
    std::ofstream(bin / "ffmpeg")
        << "#!/bin/sh\nfor a; do last=$a; done\nprintf 'part of a film' > \"$last\"\n"
        << "echo $$ > '" << marker.string() << ".tmp'\nmv '" << marker.string() << ".tmp' '"
        << marker.string() << "'\nexec sleep 600\n";
    fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
    args = fig2(
        out, {"--frames", frames.string(), "--every", "50", "--size", "320x180", "--video", film.string()});
    options.env = {"PATH=" + bin.string() + ":/usr/local/bin:/usr/bin:/bin"};
  }
  /// The fake's pid once it runs (the run and its frames are done by then); -1 if the child ended first.
  pid_t wait_for_ffmpeg(Child& c) const {
    while (c.elapsed() < 300) {
      if (fs::exists(marker)) return static_cast<pid_t>(std::atol(slurp(marker).c_str()));
      if (!c.running()) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }
  std::string leftovers() const {
    std::string names;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().rfind("film", 0) == 0) names += e.path().filename().string() + " ";
    return names;
  }
  std::size_t frame_count() const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(frames))
      n += e.path().extension() == ".png" ? 1 : 0;
    return n;
  }
};

/// True while `pid` is the fake's `sleep 600` (not reaped, or its pid not reused).
bool still_the_fake(pid_t pid) {
  const std::string cmd = slurp("/proc/" + std::to_string(pid) + "/cmdline");
  return cmd == std::string("sleep\0"
                            "600\0",
                            10);
}

} // namespace

// SIGTERM or SIGINT to indentlab-batch while ffmpeg makes the film (the
// run and its frames done): ffmpeg is stopped, its temporary removed, and
// the runner exits 128 + the signal at once with one line; the frames and
// the complete run file stay. Ctrl-C at a terminal reaches the whole
// process group, ffmpeg too: the same. Before, the signal was only noted
// and the runner waited for ffmpeg (here: for ever); a second signal killed
// the runner and left ffmpeg running, writing FILE.mp4.partial. No bound
// here depends on the machine's speed: the fake signals when it runs.
QUICK_ROW(Faults, ASignalDuringTheFilmStopsFfmpegAndLeavesNoTemporary) {
  struct Case {
    const char* name;
    int sig;
    bool group;
  };
  for (const Case& k : {Case{"SIGTERM", SIGTERM, false}, Case{"SIGINT", SIGINT, false},
                        Case{"SIGINT to the group (Ctrl-C)", SIGINT, true}}) {
    SCOPED_TRACE(k.name);
    const HangingFilm h(fresh_dir(k.group ? "_group" : std::string("_") + k.name));
    ChildOptions o = h.options;
    o.own_group = k.group;
    Child c(h.args, h.dir, 0, o);
    const pid_t ffmpeg = h.wait_for_ffmpeg(c);
    ASSERT_GT(ffmpeg, 0) << c.err();
    EXPECT_TRUE(fs::exists(h.film.string() + ".partial")) << "the fake began the temporary";
    if (k.group)
      ::kill(-c.pid(), k.sig);
    else
      c.signal(k.sig);
    const bool ended = c.wait(60);
    const bool left_running = still_the_fake(ffmpeg);
    if (left_running) ::kill(ffmpeg, SIGKILL);
    ASSERT_TRUE(ended) << "the runner waited for ffmpeg: " << c.err();
    EXPECT_FALSE(left_running) << "ffmpeg left running";
    const std::string err = c.err();
    EXPECT_EQ(c.code(), 128 + k.sig) << err;
    EXPECT_EQ(err, "indentlab-batch: --video: interrupted by " +
                       std::string(k.sig == SIGINT ? "SIGINT" : "SIGTERM") + " while making '" +
                       h.film.string() + "'; no film written, the frames are in " + h.frames.string() + "\n");
    EXPECT_EQ(h.leftovers(), "") << "no film, no temporary";
    EXPECT_EQ(h.frame_count(), 2u) << "the frames of steps 50 and 100 stay";
    EXPECT_TRUE(read_run_file(h.out.string()).complete);
    std::printf("  %s: exit %d: %s", k.name, c.code(), err.c_str());
  }
}

// SIGKILL to indentlab-batch while ffmpeg makes the film cannot be caught:
// ffmpeg goes with it (it is started with PR_SET_PDEATHSIG = SIGKILL), so
// nothing goes on writing; the temporary FILE.mp4.partial it had begun
// stays (as a killed run's RUN.h5.partial does), never a FILE.mp4. The next
// run to the same FILE writes the film over it and leaves no temporary.
// Before, ffmpeg ran on as an orphan and finished the temporary. The test
// process is the orphan's subreaper, so it can see how the fake ended.
QUICK_ROW(Faults, ARunnerKilledDuringTheFilmTakesFfmpegWithItAndTheNextRunReplacesTheTemporary) {
  const HangingFilm h(fresh_dir());
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  pid_t ffmpeg = -1;
  {
    Child c(h.args, h.dir, 0, h.options);
    ffmpeg = h.wait_for_ffmpeg(c);
    ASSERT_GT(ffmpeg, 0) << c.err();
    c.signal(SIGKILL);
    ASSERT_TRUE(c.wait(60));
    EXPECT_EQ(c.code(), -SIGKILL);
  }
  // The orphan is reparented to this process: reap it.
  int status = 0;
  bool reaped = false;
  for (int k = 0; k < 6000 && !reaped; ++k) {
    reaped = ::waitpid(ffmpeg, &status, WNOHANG) == ffmpeg;
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!reaped) {
    ::kill(ffmpeg, SIGKILL);
    ::waitpid(ffmpeg, &status, 0);
  }
  ::prctl(PR_SET_CHILD_SUBREAPER, 0);
  EXPECT_TRUE(reaped) << "ffmpeg still ran 60 s after the runner was killed";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
  EXPECT_EQ(h.leftovers(), "film.mp4.partial ") << "the temporary, never a film";
  EXPECT_EQ(slurp(h.film.string() + ".partial"), "part of a film");
  if (std::system("command -v ffmpeg > /dev/null") != 0) GTEST_SKIP() << "ffmpeg not installed";
  // The next run, with the real ffmpeg, over the stale temporary.
  fs::remove_all(h.frames);
  fs::remove(h.out);
  Child c(h.args, h.dir);
  ASSERT_TRUE(c.wait(120));
  EXPECT_EQ(c.code(), 0) << c.err();
  EXPECT_EQ(c.err(), "video: wrote " + h.film.string() + "\n");
  EXPECT_EQ(h.leftovers(), "film.mp4 ");
  EXPECT_EQ(slurp(h.film).substr(4, 4), "ftyp") << "an MP4 file";
}
#endif

#if defined(INDENTLAB_SWEEP_EXE) && defined(INDENTLAB_HAVE_RENDER)
// indentlab-sweep opens the renderer plugin only for its regime map, after
// the cases, as indentlab-batch does for frames: its cases run with no VTK,
// Mesa/LLVM or ICU in the process. Under a 100 MiB address space (the
// sweep linked with the renderer could not even be loaded there: exit 127,
// the dynamic loader's line) every case runs and the map fails on one line; with
// the plugin's path pointing nowhere the same; without a cap the map is
// drawn; --emit slurm draws nothing and opens nothing.
QUICK_ROW(Faults, SweepOpensTheRendererOnlyForItsRegimeMap) {
  const fs::path dir = fresh_dir();
  const fs::path spec = dir / "spec.json", missing = dir / "no-such-renderer.so";
  std::ofstream(spec) << R"({"name": "two", "base": {"preset": "fig2"},
    "set": {"grid.dx": 0.02, "output.snapshot_interval": 0}, "axes": {"motion.V": [0.02, 0.03]}})";
  struct Case {
    std::string name, plugin;
    double cap;
    std::vector<std::string> extra;
  };
  const std::vector<Case> cases = {
      {"capped", "", kSanitized ? 0.0 : 100.0 * 1024 * 1024, {}},
      {"missing", missing.string(), 0, {}},
      {"drawn", "", 0, {}},
      {"slurm", missing.string(), 0, {"--emit", "slurm"}},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.name);
    if (k.name == "capped" && kSanitized) continue;
    const fs::path out = dir / k.name;
    ChildOptions o;
    o.exe = INDENTLAB_SWEEP_EXE;
    if (!k.plugin.empty()) o.env = {"INDENTLAB_RENDER_PLUGIN=" + k.plugin};
    std::vector<std::string> args{spec.string(), "--out", out.string(), "--quiet"};
    args.insert(args.end(), k.extra.begin(), k.extra.end());
    Child c(args, dir, k.cap, o);
    ASSERT_TRUE(c.wait(120));
    const std::string err = c.err();
    std::printf("  %s: exit %d%s%s", k.name.c_str(), c.code(), err.empty() ? "\n" : ": ", err.c_str());
    EXPECT_EQ(c.code(), 0) << err;
    if (k.name == "slurm") {
      EXPECT_EQ(err, "");
      EXPECT_TRUE(fs::exists(out / "sweep.sbatch"));
      EXPECT_FALSE(fs::exists(out / "results.csv"));
      continue;
    }
    // Both cases ran, whatever became of the map.
    std::ifstream csv(out / "results.csv");
    std::string header, line;
    std::getline(csv, header);
    int rows = 0;
    while (std::getline(csv, line))
      rows += contains(line, ",ok,") ? 1 : 0;
    EXPECT_EQ(rows, 2) << slurp(out / "results.csv");
    if (k.name == "drawn") {
      EXPECT_EQ(err, "");
      const std::string png = slurp(out / "regime_map.png");
      EXPECT_GT(png.size(), 1000u);
      EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
      EXPECT_TRUE(fs::exists(out / "regime_map.svg"));
    } else {
      EXPECT_EQ(lines(err), 1) << err;
      EXPECT_EQ(err.rfind("indentlab-sweep: regime map: cannot load the renderer '", 0), 0u) << err;
      EXPECT_TRUE(contains(err, "(needed for the regime map)")) << err;
      EXPECT_TRUE(contains(err, k.name == "capped" ? "failed to map segment" : "No such file or directory"))
          << err;
      EXPECT_FALSE(fs::exists(out / "regime_map.png"));
    }
  }
}
#endif

// libgomp allocates a team for every OpenMP region it starts, even a region
// of one thread, and exits ("libgomp: Out of memory allocating ...") when
// that fails: a run with scheme.threads = 1 starts no region at all (counted
// by the gompcount shim around libgomp's GOMP_parallel), so only IndentLab's
// own, checked allocations can meet a memory cap. The same scene on two
// threads does start regions: the count is not zero by construction.
QUICK_ROW(Faults, OneThreadStartsNoOpenMPRegion) {
  const fs::path dir = fresh_dir();
  auto regions = [&](const std::vector<std::string>& args) {
    const fs::path count = dir / "regions";
    fs::remove(count);
    ChildOptions o;
    o.env = {std::string("LD_PRELOAD=") + INDENTLAB_GOMPCOUNT_LIB, "GOMPCOUNT_FILE=" + count.string(),
             "ASAN_OPTIONS=verify_asan_link_order=0"};
    Child c(args, dir, 0, o);
    EXPECT_TRUE(c.wait(120));
    EXPECT_EQ(c.code(), 0) << c.err();
    long n = -1;
    std::ifstream(count) >> n;
    return n;
  };
  // 250 x 250 cells, large enough for the threads to be used (1e5 active cells).
  const std::vector<std::string> big{"--preset", "fig2",           "--set", "grid.dx=0.004",
                                     "--set",    "time.t_end=1.5", "--set", "output.snapshot_interval=0",
                                     "--quiet"};
  for (const char* surface : {"sbp", "paper"}) {
    SCOPED_TRACE(surface);
    auto with = [&](const char* threads) {
      auto a = big;
      a.insert(a.end(), {"--set", std::string("scheme.surface=") + surface, "--set",
                         std::string("scheme.threads=") + threads});
      return a;
    };
    const long one = regions(with("1")), two = regions(with("2"));
    std::printf("  %s: %ld regions on one thread, %ld on two\n", surface, one, two);
    EXPECT_EQ(one, 0);
    EXPECT_GT(two, 0) << "the shim did not see the regions of a two-thread run";
  }
  const long axisym = regions({"--preset", "indent_cone", "--set", "scheme.threads=1", "--set",
                               "output.snapshot_interval=0", "--quiet"});
  std::printf("  indent_cone: %ld regions on one thread\n", axisym);
  EXPECT_EQ(axisym, 0);
}

// Memory runs out in the middle of a run that writes snapshots. The address
// space is capped, on the running child, at what it uses now plus 1 MiB:
// room for small allocations (the C++ run time, OpenMP), not for what the
// writer requires before it calls HDF5 (4 MiB plus the chunks, output.hpp),
// so the writer's check or IndentLab's own next allocation fails, whichever
// comes first, never HDF5's. The cap is set at a point of the run read from
// its progress line (not after a delay): every snapshot made by then must be
// in the file, which must read back with complete = 0 and consistent rows.
// Before the writer checked its memory, the same fault left the partial
// file unreadable (an H5Fflush half done: "memory allocation failed for
// pipeline"), aborted with a corrupted heap, or exited through libgomp's
// own message, depending on the moment.
FAULTS_ROW(FaultsMidRun, OutOfMemoryMidRun) {
  if (kSanitized) GTEST_SKIP() << "address-space limits do not apply under sanitizers";
  const fs::path dir = fresh_dir();
  const fs::path out = dir / "run.h5";
  // 250,000 cells, 8000 steps (V lowered so that the contact stays inside
  // the domain); a snapshot of ten fields (10 MB) every t = 1. Progress on
  // stderr (no --quiet). The cap comes at t = 2.4 (15 %) or at the first
  // progress line (1 s into the run), whichever is later, and the run ends at
  // the next snapshot, so its length costs nothing: at t_end = 8 it took 4.2 s
  // of CPU here (/usr/bin/time, 8.5 s wall at load 7), which a machine three
  // times faster ends 0.4 s after its first line and one four times faster
  // before any line; at t_end = 16 it has 1.7 s and 10 snapshots left there.
  Child c({"--preset", "fig2", "--set", "grid.dx=0.004", "--set", "time.t_end=16", "--set", "motion.V=0.006",
           "--set", "scheme.threads=1", "--set", "output.snapshot_interval=1", "--set",
           "output.fields=[\"u\",\"v\",\"displacement\",\"speed\",\"div\",\"curl\",\"sigma_xx\",\"sigma_yy\","
           "\"sigma_xy\",\"max_shear\"]",
           "--output", out.string()},
          dir);
  ASSERT_TRUE(wait_for_progress(c, 0.15)) << "no progress line at 15 %: " << c.err();
  long vm_kib = 0;
  {
    std::ifstream st("/proc/" + std::to_string(c.pid()) + "/status");
    std::string key;
    while (st >> key)
      if (key == "VmSize:") {
        st >> vm_kib;
        break;
      }
  }
  ASSERT_GT(vm_kib, 0);
  rlimit r{};
  r.rlim_cur = r.rlim_max = static_cast<rlim_t>(vm_kib + 1024) * 1024;
  ASSERT_EQ(::prlimit(c.pid(), RLIMIT_AS, &r, nullptr), 0);
  // The time the run has reached: a progress line is printed after its step was recorded.
  double t_capped = 0;
  {
    const std::string err = c.err();
    const std::regex re(R"(t = ([0-9.]+))");
    for (auto it = std::sregex_iterator(err.begin(), err.end(), re); it != std::sregex_iterator(); ++it)
      t_capped = std::stod((*it)[1]);
  }
  ASSERT_GE(t_capped, 0.15 * 16 - 0.01);
  ASSERT_TRUE(c.wait(120));
  const std::string err = c.err();
  ASSERT_EQ(c.code(), 1) << "the run did not run out of memory (or crashed): " << err;
  const std::string line = last_line(err);
  EXPECT_EQ(line.rfind("indentlab-batch: ", 0), 0u) << err;
  EXPECT_TRUE(contains(line, "out of memory")) << line;
  EXPECT_FALSE(contains(err, "HDF5-DIAG")) << err;
  EXPECT_FALSE(contains(err, "libgomp")) << err;
  std::printf("  capped at %ld KiB + 1 MiB, t >= %.3f; user sees: %s\n", vm_kib, t_capped, line.c_str());
  // What was computed is kept: under the final name or as .partial, complete = 0.
  const fs::path kept = fs::exists(out) ? out : fs::path(out.string() + ".partial");
  EXPECT_TRUE(contains(line, kept.filename().string()))
      << "the message does not say where the run is: " << line;
  const RunFile f = expect_readable_partial(kept);
  ASSERT_FALSE(f.t.empty());
  EXPECT_LT(f.t.back(), 16.0);
  // Every snapshot made before the cap (t = 1, 2, ... <= t_capped) is in the file, and reads back finite.
  const auto made = static_cast<std::size_t>(std::floor(t_capped + 1e-9));
  EXPECT_GE(f.snapshot_t.size(), made) << "snapshots made before the fault were lost";
  ASSERT_EQ(f.snapshot_fields.size(), 10u);
  for (std::size_t k = 0; k < f.snapshot_t.size(); ++k) {
    EXPECT_NEAR(f.snapshot_t[k], static_cast<double>(k + 1), 1e-9);
    const std::vector<float> sxy = f.read_snapshot(kept.string(), "sigma_xy", static_cast<int>(k));
    ASSERT_EQ(sxy.size(), f.x.size() * f.y.size());
    for (float v : sxy)
      ASSERT_TRUE(std::isfinite(v)) << "snapshot " << k;
  }
}

// ---------------------------------------------------------------------------
// Signals (SIGINT and SIGKILL: test_signals.cpp).

FAULTS_ROW(FaultsMidRun, SigtermAndSighupWriteWhatTheyHave) {
  for (int sig : {SIGTERM, SIGHUP}) {
    SCOPED_TRACE(sig);
    const fs::path dir = fresh_dir("_" + std::to_string(sig));
    const fs::path out = dir / "run.h5";
    Child c(long_run(out), dir);
    ASSERT_TRUE(wait_for_progress(c, 0.15)) << c.err();
    c.signal(sig);
    ASSERT_TRUE(c.wait(60));
    EXPECT_EQ(c.code(), 128 + sig) << c.err();
    const std::string line = last_line(c.err());
    EXPECT_TRUE(contains(line, sig == SIGTERM ? "interrupted by SIGTERM" : "interrupted by SIGHUP")) << line;
    std::printf("  user sees: %s (exit %d)\n", line.c_str(), c.code());
    const RunFile f = read_run_file(out.string());
    EXPECT_FALSE(f.complete);
    EXPECT_EQ(static_cast<long>(f.t.size()), f.steps_done);
    expect_consistent(f);
    EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  }
}

// ---------------------------------------------------------------------------
// A run file replaced under a reader (the GUI's replay reads snapshots from
// the file as the slider moves): at the RunFile API level, which is all the
// replay calls. A clear IoError, never a crash or data of the wrong shape.

QUICK_ROW(Faults, RunFileReplacedUnderAReplay) {
  const fs::path dir = fresh_dir();
  const fs::path run = dir / "run.h5", other = dir / "other.h5";
  auto make = [&](const fs::path& p, const std::string& dx) {
    Child c(fig2(p, {"--set", "grid.dx=" + dx, "--set", "boundary.layer_cells=10", "--set",
                     "output.snapshot_interval=0.25"}),
            dir);
    ASSERT_TRUE(c.wait(120));
    ASSERT_EQ(c.code(), 0) << c.err();
  };
  make(run, "0.02");
  const RunFile f = read_run_file(run.string());
  ASSERT_FALSE(f.snapshot_fields.empty());
  const std::string field = f.snapshot_fields.front();
  EXPECT_EQ(f.read_snapshot(run.string(), field, 0).size(), f.x.size() * f.y.size());
  auto message = [&] {
    try {
      (void)f.read_snapshot(run.string(), field, 1);
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  // Another run with another grid renamed over it.
  make(other, "0.04");
  fs::rename(other, run);
  std::string m = message();
  EXPECT_TRUE(contains(m, run.string()) && contains(m, "shape")) << m;
  std::printf("  replaced by another run: %s\n", m.c_str());
  // Truncated to half, overwritten with text, removed.
  const std::string bytes = slurp(run);
  std::ofstream(run, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  m = message();
  EXPECT_TRUE(contains(m, run.string())) << m;
  std::printf("  truncated: %s\n", m.c_str());
  std::ofstream(run, std::ios::binary | std::ios::trunc) << "not a run any more\n";
  m = message();
  EXPECT_TRUE(contains(m, "not an HDF5 file")) << m;
  fs::remove(run);
  m = message();
  EXPECT_TRUE(contains(m, "no such file")) << m;
}

// Opening the .partial of a run that is being written (another process):
// read_run_file either reads it (complete = 0, consistent rows) or says that
// it is being written (HDF5 1.10.7+ locks the file it writes); it never
// crashes. Counted over the whole run.
FAULTS_ROW(FaultsMidRun, PartialFileOpenedWhileBeingWritten) {
  const fs::path dir = fresh_dir();
  const fs::path out = dir / "run.h5";
  Child c(long_run(out), dir);
  ASSERT_TRUE(wait_for_progress(c, 0.05)) << c.err();
  int read_ok = 0, refused = 0;
  std::string example;
  const std::string partial = out.string() + ".partial";
  while (c.running() && fs::exists(partial) && read_ok + refused < 200) {
    try {
      // complete may read 1 only in the instant between the close and the
      // rename at the very end; the rows are consistent either way.
      const RunFile f = read_run_file(partial);
      expect_consistent(f);
      ++read_ok;
    } catch (const IoError& e) {
      ++refused;
      if (example.empty()) example = e.what();
      EXPECT_TRUE(contains(e.what(), "being written by another process") || !fs::exists(partial)) << e.what();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  c.signal(SIGKILL);
  c.wait(30);
  std::printf("  partial opened while written: %d read, %d refused with a message (%s)\n", read_ok, refused,
              example.c_str());
  EXPECT_GT(read_ok + refused, 0);
}
