// SIGKILL at any point of a run file's life: the real
// indentlab-batch is killed at its N-th write() to the partial run file (the
// killwrite LD_PRELOAD shim), inside HDF5 flushes included, and optionally
// after half of that write (whole pages, as a kill between the pages of a
// large write() leaves it). Every partial file must then open with our
// reader (read_run_file) and with h5py, hold consistent rows, and hold at
// least the rows and snapshots of the last flush that completed before the
// kill (the shim logs each completed H5Fflush with the file's extents); an
// object whose metadata block a torn write broke is named by our reader
// (RunFile::lost, only inside a flush, never series/t) and skipped by h5py.
//
// test_kill_points (quick): 24 kill points drawn with a fixed seed over all
// the writes of a small run, half of them torn, and the three torn writes
// found by hand that tear a metadata block (kTornBlockPoints). By hand, every write:
//   INDENTLAB_KILL_POINTS=all build/tests/reliability/test_kill_points
// (INDENTLAB_KILL_POINTS=N: N random points; INDENTLAB_KILL_SEED: the seed;
// INDENTLAB_KILL_BATCH: the binary, e.g. a copy; INDENTLAB_KILL_FIRST=W:
// with all, the writes from W on only).

#include <gtest/gtest.h>

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "child.hpp"
#include "indentlab/error.hpp"
#include "indentlab/output.hpp"

using namespace reliability;
using namespace indentlab;

namespace {

/// A small run with a flush after every snapshot: fig2 at d/50 (100 steps),
/// two fields every t = 0.1 (10 snapshots), one thread (the same writes in
/// every run).
std::vector<std::string> run_args(const fs::path& out) {
  return {"--preset",  "fig2",
          "--set",     "grid.dx=0.02",
          "--set",     "output.snapshot_interval=0.1",
          "--set",     "output.fields=[\"sigma_yy\",\"div\"]",
          "--set",     "scheme.threads=1",
          "--quiet",   "--output",
          out.string()};
}

struct Flushed {
  long writes = 0, rows = 0, snapshots = 0, before = 0; ///< writes after / before the flush
};

/// The shim's log: the completed flushes (in order) and the total writes.
std::vector<Flushed> read_log(const fs::path& log, long* total) {
  std::vector<Flushed> out;
  std::ifstream in(log);
  std::string word;
  while (in >> word) {
    if (word == "flush") {
      Flushed f;
      in >> f.writes >> f.rows >> f.snapshots >> f.before;
      out.push_back(f);
    } else if (word == "total") {
      long t = 0;
      in >> t;
      if (total) *total = t;
    }
  }
  return out;
}

ChildOptions shim(const fs::path& log, long n, bool torn) {
  ChildOptions o;
  // INDENTLAB_KILL_BATCH: another binary (a copy, for a long run while the build goes on).
  if (const char* exe = std::getenv("INDENTLAB_KILL_BATCH")) o.exe = exe;
  o.env = {std::string("LD_PRELOAD=") + INDENTLAB_KILLWRITE_LIB, "KILLWRITE_LOG=" + log.string(),
           "KILLWRITE_N=" + std::to_string(n), std::string("KILLWRITE_TORN=") + (torn ? "1" : "0"),
           "ASAN_OPTIONS=verify_asan_link_order=0"};
  return o;
}

/// Kill points that tear a metadata block between two pages (torn mode),
/// reproduced with every write by hand (writes 330 to 397 of the 397 of
/// this run): surface/v's chunk index (write 332) and snapshots/sigma_yy's
/// object header (writes 343, 376) fail their checksum. Our reader refused
/// the whole file; it now reads the rest and names the object in
/// RunFile::lost. h5py does not read that object either: it retries the
/// block without end (HDF5's 100 attempts, the sleep doubling each time).
constexpr long kTornBlockPoints[] = {332, 343, 376};

/// h5py's check of each file: opens it read-only (as an SWMR reader when
/// the file is still marked "open for write", as a killed writer leaves it),
/// reads every dataset and attribute whole, but the objects our reader
/// reported lost (the lines of PATH.lost, see above; h5py would retry
/// their block for ever) and, in a file with complete = 0, /summary (see
/// io/run_reader.cpp), and prints "rows snapshots mode" (series/t and
/// snapshots/t extents; plain or swmr).
constexpr const char* kH5pyCheck = R"PY(
import os, sys, h5py
def check(path, swmr):
    lost = set()
    if os.path.exists(path + ".lost"):
        lost = set(open(path + ".lost").read().split())
    with h5py.File(path, "r", swmr=swmr) as f:
        # /summary's attributes are added by the last flush of finish(): in a
        # file killed inside it (complete = 0) they may be half written.
        incomplete = int(f.attrs["complete"]) == 0
        def visit(group, prefix):
            for key in group:
                name = prefix + key
                if name in lost or (incomplete and name == "summary"):
                    continue
                obj = group[key]
                if isinstance(obj, h5py.Dataset):
                    obj[()]
                for a in obj.attrs:
                    obj.attrs[a]
                if isinstance(obj, h5py.Group):
                    visit(obj, name + "/")
        visit(f, "")
        for key in f.attrs:
            f.attrs[key]
        return f["series/t"].shape[0], f["snapshots/t"].shape[0] if "snapshots/t" in f else 0
for path in sys.argv[1:]:
    try:
        try:
            rows, snaps = check(path, False)
            mode = "plain"
        except OSError:
            rows, snaps = check(path, True)
            mode = "swmr"
        print(path, rows, snaps, mode)
    except Exception as e:
        print(path, "ERROR", str(e).replace("\n", " "))
    sys.stdout.flush()
)PY";

} // namespace

TEST(KillPoints, EveryPartialReadsBackWithWhatWasFlushed) {
  const fs::path dir = fresh_dir();
  // Calibration: the run without a kill, its writes and flushes.
  long total = 0;
  std::vector<Flushed> all;
  {
    const fs::path log = dir / "calibration.log";
    Child c(run_args(dir / "run.h5"), dir, 0, shim(log, 0, false));
    ASSERT_TRUE(c.wait(120));
    ASSERT_EQ(c.code(), 0) << c.err();
    all = read_log(log, &total);
    ASSERT_GT(total, 50);
    ASSERT_GE(all.size(), 10u);
    ASSERT_EQ(all.back().snapshots, 10);
  }
  std::vector<std::pair<long, bool>> points; // (write, torn)
  const char* env = std::getenv("INDENTLAB_KILL_POINTS");
  const std::string how = env ? env : "24";
  if (how == "all") {
    const char* first_env = std::getenv("INDENTLAB_KILL_FIRST"); // from this write on only
    for (long n = first_env ? std::max(1L, std::atol(first_env)) : 1; n <= total; ++n)
      for (bool torn : {false, true})
        points.emplace_back(n, torn);
  } else {
    const long count = std::max(1L, std::atol(how.c_str()));
    const char* seed_env = std::getenv("INDENTLAB_KILL_SEED");
    std::mt19937 rng(seed_env ? static_cast<unsigned>(std::atol(seed_env)) : 20261216u);
    std::uniform_int_distribution<long> pick(1, total);
    for (long k = 0; k < count; ++k)
      points.emplace_back(pick(rng), k % 2 == 1);
    for (long n : kTornBlockPoints)
      if (n <= total) points.emplace_back(n, true);
  }
  std::printf("  %ld writes to the partial file in a whole run, %zu flushes; %zu kill points\n", total,
              all.size(), points.size());

  struct Killed {
    fs::path file;
    Flushed flushed;
    long n;
    bool torn;
  };
  std::vector<Killed> killed;
  long in_flush = 0, unreadable = 0, no_flush_yet = 0, lost_objects = 0,
       complete_partials = 0;                       // no_flush_yet: before the first row was flushed
  long no_flush_readable = 0, no_flush_refused = 0; // of those, a partial file read empty or refused
  long refused_by_reader = 0;                       // after a stored row, not readable (a failure)
  for (const auto& [n, torn] : points) {
    const fs::path sub = dir / ("k" + std::to_string(n) + (torn ? "t" : ""));
    fs::create_directories(sub);
    const fs::path log = sub / "log";
    Child c(run_args(sub / "run.h5"), sub, 0, shim(log, n, torn));
    ASSERT_TRUE(c.wait(120));
    ASSERT_EQ(c.code(), -SIGKILL) << "write " << n << ": " << c.err();
    const auto done = read_log(log, nullptr);
    // What was stored: the last completed flush that held rows (the flushes
    // before the first row hold the empty structure only).
    Flushed last;
    bool stored = false;
    for (const Flushed& f : done)
      if (f.rows > 0 || f.snapshots > 0) {
        last = f;
        stored = true;
      }
    // A kill inside a flush: at one of the writes H5Fflush made.
    for (const Flushed& f : all)
      if (n > f.before && n <= f.writes) ++in_flush;
    const fs::path partial = sub / "run.h5.partial";
    if (!stored) {
      // No row stored yet: a clear error, or a readable empty run.
      ++no_flush_yet;
      if (fs::exists(partial)) {
        try {
          const RunFile empty = read_run_file(partial.string());
          EXPECT_FALSE(empty.complete) << "write " << n;
          EXPECT_TRUE(empty.t.empty()) << "write " << n << ": rows read that no flush stored";
          ++no_flush_readable;
        } catch (const IoError& e) {
          EXPECT_NE(std::string(e.what()).find(partial.filename().string()), std::string::npos)
              << "write " << n << ": the error names no file: " << e.what();
          ++no_flush_refused;
        }
      }
      continue;
    }
    SCOPED_TRACE("killed at write " + std::to_string(n) + (torn ? " (torn)" : ""));
    ASSERT_TRUE(fs::exists(partial));
    RunFile f;
    try {
      f = read_run_file(partial.string());
    } catch (const IoError& e) {
      ++unreadable;
      ++refused_by_reader;
      ADD_FAILURE() << "our reader: " << e.what();
      continue;
    }
    // complete = 1 is set after the last data flush, before the close and
    // the rename: a kill in between leaves a partial file that is complete.
    if (f.complete) {
      EXPECT_EQ(static_cast<long>(f.t.size()), all.back().rows);
      EXPECT_EQ(static_cast<long>(f.snapshot_t.size()), all.back().snapshots);
      EXPECT_FALSE(f.summary_json.empty());
      ++complete_partials;
    }
    EXPECT_GE(static_cast<long>(f.t.size()), last.rows);
    EXPECT_GE(static_cast<long>(f.snapshot_t.size()), last.snapshots);
    for (std::size_t k = 0; k < f.t.size(); ++k)
      ASSERT_NEAR(f.t[k], static_cast<double>(k + 1) * f.t[0], 1e-9) << "row " << k;
    bool snapshots_ok = true;
    for (std::size_t k = 0; k < f.snapshot_t.size() && snapshots_ok; ++k)
      for (const auto& field : f.snapshot_fields) {
        try {
          const auto values = f.read_snapshot(partial.string(), field, static_cast<int>(k));
          EXPECT_TRUE(std::all_of(values.begin(), values.end(), [](float v) { return std::isfinite(v); }))
              << field << " " << k;
        } catch (const IoError& e) {
          ADD_FAILURE() << "our reader, snapshot " << k << ": " << e.what();
          snapshots_ok = false;
          break;
        }
      }
    if (!snapshots_ok) ++unreadable;
    // What the reader lost: only in a file killed inside a flush, and never
    // the rows or snapshots of the last completed flush of what it kept.
    if (!f.lost.empty()) {
      ++lost_objects;
      std::printf("  killed at write %ld%s: %zu object(s) lost: %s\n", n, torn ? " (torn)" : "",
                  f.lost.size(), f.lost.front().c_str());
      EXPECT_FALSE(f.complete);
      // n by value: clang 14 cannot capture a structured binding.
      EXPECT_TRUE(std::any_of(all.begin(), all.end(), [killed_at = n](const Flushed& fl) {
        return killed_at > fl.before && killed_at <= fl.writes;
      })) << "an object lost outside a flush";
      std::ofstream names(partial.string() + ".lost");
      for (const std::string& l : f.lost)
        names << l.substr(0, l.find(':')) << "\n";
      const auto t_lost = std::find_if(f.lost.begin(), f.lost.end(),
                                       [](const std::string& l) { return l.rfind("series/t:", 0) == 0; });
      EXPECT_TRUE(t_lost == f.lost.end());
    }
    killed.push_back({partial, last, n, torn});
  }
  std::printf("  %ld kills after complete = 1 was written (before the rename)\n", complete_partials);
  std::printf(
      "  %ld kills inside a flush, %ld before the first row was flushed, %ld unreadable by our reader, "
      "%ld read with an object lost\n",
      in_flush, no_flush_yet, unreadable, lost_objects);

  std::printf("  before the first row: %ld partial files read empty, %ld refused with an error\n",
              no_flush_readable, no_flush_refused);
  // Every kill point is accounted for, and most come after the first row was
  // flushed (the flushes before it are few of the writes): h5py has files to check.
  EXPECT_EQ(static_cast<long>(killed.size()) + no_flush_yet + refused_by_reader,
            static_cast<long>(points.size()));
  ASSERT_FALSE(killed.empty()) << "no kill point after the first stored row: nothing for h5py";
  // h5py, once over all files.
  const fs::path script = dir / "check.py";
  std::ofstream(script) << kH5pyCheck;
  std::string cmd = "timeout 600 /usr/bin/python3 " + script.string();
  for (const auto& k : killed)
    cmd += " " + k.file.string();
  cmd += " > " + (dir / "h5py.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(dir / "h5py.txt");
  std::istringstream lines(slurp(dir / "h5py.txt"));
  std::size_t seen = 0;
  long h5py_bad = 0, h5py_swmr = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream ls(line);
    std::string path, a, b, mode;
    ls >> path >> a >> b >> mode;
    if (mode == "swmr") ++h5py_swmr;
    const auto it =
        std::find_if(killed.begin(), killed.end(), [&](const Killed& k) { return k.file == path; });
    if (it == killed.end()) continue;
    ++seen;
    if (a == "ERROR") {
      ++h5py_bad;
      ADD_FAILURE() << "h5py, killed at write " << it->n << (it->torn ? " (torn)" : "") << ": " << line;
      continue;
    }
    EXPECT_GE(std::atol(a.c_str()), it->flushed.rows) << line;
    EXPECT_GE(std::atol(b.c_str()), it->flushed.snapshots) << line;
  }
  EXPECT_EQ(seen, killed.size()) << slurp(dir / "h5py.txt");
  std::printf("  h5py: %zu files opened (%ld of them as an SWMR reader), %ld unreadable\n", seen, h5py_swmr,
              h5py_bad);
}

// The shim itself, loaded with dlopen into a forked child and called
// directly: a file opened through its open() and through its open64() (the
// name glibc's headers redirect open() to under _FILE_OFFSET_BITS=64) is
// counted when its name ends in KILLWRITE_SUFFIX, the child being killed at
// its KILLWRITE_N-th write with the writes before it on disk; a file with
// another name is not counted; the mode of O_CREAT reaches the file.
TEST(KillPoints, TheShimCountsWritesThroughOpenAndOpen64) {
  const fs::path dir = fresh_dir();
  using open_fn = int (*)(const char*, int, ...);
  using write_fn = ssize_t (*)(int, const void*, size_t);
  // Returns the child's end: exit code, or -signal.
  auto run = [&](const char* symbol, const fs::path& file) {
    const std::string path = file.string();
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::setenv("KILLWRITE_N", "3", 1);
      ::setenv("KILLWRITE_SUFFIX", ".partial", 1);
      ::unsetenv("KILLWRITE_LOG");
      void* h = ::dlopen(INDENTLAB_KILLWRITE_LIB, RTLD_NOW | RTLD_LOCAL);
      if (h == nullptr) ::_exit(100);
      const auto op = reinterpret_cast<open_fn>(::dlsym(h, symbol));
      const auto wr = reinterpret_cast<write_fn>(::dlsym(h, "write"));
      if (op == nullptr || wr == nullptr) ::_exit(101);
      ::umask(0);
      const int fd = op(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0640);
      if (fd < 0) ::_exit(102);
      for (int k = 0; k < 5; ++k)
        if (wr(fd, "ab", 2) != 2) ::_exit(103);
      ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? -WTERMSIG(status) : -1000;
  };
  for (const char* symbol : {"open", "open64"}) {
    SCOPED_TRACE(symbol);
    const fs::path counted = dir / (std::string(symbol) + ".partial"),
                   other = dir / (std::string(symbol) + ".h5");
    EXPECT_EQ(run(symbol, counted), -SIGKILL) << "killed at the third write";
    EXPECT_EQ(slurp(counted), "abab") << "the two writes before it";
    EXPECT_EQ(fs::status(counted).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    EXPECT_EQ(run(symbol, other), 0) << "another name is not counted";
    EXPECT_EQ(slurp(other), "ababababab");
  }
}
