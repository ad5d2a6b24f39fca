// Long unattended operation: random scenes, random kills
// and a nearly full disk, through the real indentlab-batch and
// indentlab-sweep binaries. Checks: no crash (no SIGSEGV/SIGABRT/SIGBUS, only
// the documented exit codes), one line on stderr for a failure, every
// finished result still complete and readable at the end (none lost), and
// the sweep's resident memory flat over hundreds of cases in one process.
//
// In the suite it runs 40 s (label slow). By hand, for as long as wanted:
//   INDENTLAB_SOAK_SECONDS=1800 nice -n 19 build/tests/reliability/test_soak
// (scripts/soak.sh does that). The disk is a 3 MiB tmpfs when this process
// may mount one, else the faultfs shim (disk.hpp); the mechanism is printed.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "child.hpp"
#include "disk.hpp"
#include "indentlab/error.hpp"
#include "indentlab/output.hpp"

using namespace reliability;
using namespace indentlab;

namespace {

double soak_seconds() {
  const char* s = std::getenv("INDENTLAB_SOAK_SECONDS");
  return s != nullptr ? std::max(5.0, std::atof(s)) : 40.0;
}

/// The binaries under test; INDENTLAB_SOAK_BATCH / INDENTLAB_SOAK_SWEEP
/// override them (a long soak from copies, while the build goes on).
ChildOptions exe(const char* env, const char* built, ChildOptions o = {}) {
  const char* e = std::getenv(env);
  o.exe = e != nullptr ? e : built;
  return o;
}

bool crashed(int code) {
  return code == -SIGSEGV || code == -SIGABRT || code == -SIGBUS || code == -SIGFPE;
}

long rss_kib(pid_t pid) {
  std::ifstream st("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  long v = 0;
  while (st >> key)
    if (key == "VmRSS:") {
      st >> v;
      return v;
    }
  return 0;
}

double median(std::vector<long> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return static_cast<double>(v[v.size() / 2]);
}

/// The case indices with status ok in a sweep's results.csv.
std::vector<int> ok_cases(const fs::path& csv) {
  std::vector<int> ok;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    if (line.find(",ok,") == std::string::npos) continue;
    ok.push_back(std::atoi(line.c_str()));
  }
  std::sort(ok.begin(), ok.end());
  ok.erase(std::unique(ok.begin(), ok.end()), ok.end());
  return ok;
}

} // namespace

TEST(Soak, BatchRunsWithRandomScenesKillsAndANearlyFullDisk) {
  const double seconds = 0.5 * soak_seconds();
  const fs::path dir = fresh_dir();
  Disk disk(dir / "disk", 3u << 20);
  std::printf("  disk: %s\n", disk.mechanism());
  const fs::path results = dir / "results";
  fs::create_directories(results);
  std::mt19937 rng(20261216);
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  const std::vector<std::string> presets{"fig2", "fig3", "fig4", "fig6", "fig7"};
  const std::vector<std::string> fields{"u", "v", "sigma_yy", "sigma_xx", "div", "curl"};

  struct Finished {
    fs::path path;
    long steps;
  };
  std::vector<Finished> finished;
  int before_main = 0, runs = 0, ok = 0, disk_full = 0, killed = 0, signalled = 0, other_fail = 0,
      unreadable_after_kill = 0;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  while (elapsed() < seconds) {
    ++runs;
    SCOPED_TRACE("run " + std::to_string(runs));
    const bool on_disk = pick(10) < 7;
    if (on_disk) disk.set_free(static_cast<std::uint64_t>(64 + pick(1500)) << 10); // 64 KiB to 1.5 MiB
    const fs::path out = (on_disk ? disk.dir() : dir) / ("run" + std::to_string(runs) + ".h5");
    std::vector<std::string> args{"--preset",
                                  presets[pick(static_cast<int>(presets.size()))],
                                  "--quiet",
                                  "--set",
                                  std::string("grid.dx=") + (pick(3) == 0 ? "0.02" : "0.04"),
                                  "--set",
                                  "boundary.layer_cells=10",
                                  "--set",
                                  "time.t_end=" + std::to_string(0.3 + 0.1 * pick(8)),
                                  "--output",
                                  out.string()};
    const double interval = std::vector<double>{0, 0.05, 0.1, 0.25}[static_cast<std::size_t>(pick(4))];
    args.insert(args.end(), {"--set", "output.snapshot_interval=" + std::to_string(interval)});
    if (interval > 0) {
      const int a = pick(6), b = (a + 1 + pick(5)) % 6; // two different fields
      std::string f = "[\"" + fields[static_cast<std::size_t>(a)] + "\"";
      if (pick(2) == 0) f += ",\"" + fields[static_cast<std::size_t>(b)] + "\"";
      args.insert(args.end(), {"--set", "output.fields=" + f + "]"});
    }
    const int action = pick(20); // 0-9 run out, 10-13 SIGKILL, 14-16 SIGTERM, 17-19 SIGINT
    Child c(args, dir, 0,
            exe("INDENTLAB_SOAK_BATCH", INDENTLAB_BATCH_EXE, on_disk ? disk.options() : ChildOptions{}));
    if (action >= 10) {
      std::this_thread::sleep_for(std::chrono::milliseconds(pick(400)));
      c.signal(action < 14 ? SIGKILL : action < 17 ? SIGTERM : SIGINT);
    }
    ASSERT_TRUE(c.wait(120)) << "hung";
    const int code = c.code();
    ASSERT_FALSE(crashed(code)) << "crashed with signal " << -code << ": " << c.err();
    const std::string err = c.err();
    const fs::path partial = out.string() + ".partial";
    if (code == 0) {
      RunFile f;
      ASSERT_NO_THROW(f = read_run_file(out.string()));
      ASSERT_TRUE(f.complete);
      const fs::path keep = results / out.filename();
      fs::copy_file(out, keep);
      fs::remove(out);
      fs::remove(fs::path(out).replace_extension(".xdmf"));
      finished.push_back({keep, f.steps_done});
      ++ok;
    } else if (code == -SIGKILL) {
      ++killed;
      if (fs::exists(partial)) {
        try {
          (void)read_run_file(partial.string());
        } catch (const IoError&) {
          ++unreadable_after_kill; // killed inside a flush: counted, see docs/engineering/reliability.md
        }
      }
    } else if ((code == -SIGINT || code == -SIGTERM) && !fs::exists(out) && !fs::exists(partial)) {
      ++before_main; // signalled before main() installed its handlers: nothing written
    } else if (code == 130 || code == 143) {
      ++signalled;
      EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
      if (fs::exists(out)) {
        RunFile f;
        EXPECT_NO_THROW(f = read_run_file(out.string())) << err;
        EXPECT_FALSE(f.complete);
      }
    } else if (code == 1) {
      EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
      if (err.find("No space left on device") != std::string::npos) {
        ++disk_full;
        if (fs::exists(partial)) {
          RunFile f;
          EXPECT_NO_THROW(f = read_run_file(partial.string())) << err;
          EXPECT_FALSE(f.complete);
        }
      } else {
        ++other_fail;
        ADD_FAILURE() << "unexpected failure: " << err;
      }
    } else {
      ADD_FAILURE() << "exit " << code << ": " << err;
    }
    // The user cleans up after a failure; the disk stays nearly full.
    for (const auto& p : {out, partial, fs::path(out).replace_extension(".xdmf")})
      fs::remove(p);
    if (runs % 10 == 0) {
      for (const auto& r : finished)
        ASSERT_TRUE(read_run_file(r.path.string()).complete) << r.path;
    }
  }
  for (const auto& r : finished) {
    RunFile f;
    ASSERT_NO_THROW(f = read_run_file(r.path.string())) << "a finished result was lost: " << r.path;
    EXPECT_TRUE(f.complete);
    EXPECT_EQ(f.steps_done, r.steps);
  }
  std::printf(
      "batch soak (%s, %.0f s): %d runs: %d finished (all %zu still complete at the end), %d disk full, "
      "%d SIGKILL (%d partial files unreadable), %d SIGTERM/SIGINT (%d before main), %d other failures, 0 "
      "crashes\n",
      disk.mechanism(), elapsed(), runs, ok, finished.size(), disk_full, killed, unreadable_after_kill,
      signalled, before_main, other_fail);
  // Each outcome the loop checks was reached (the seed and the 20 s give
  // dozens of runs; measured here: every branch several times).
  EXPECT_GT(ok, 0);
  EXPECT_GT(killed, 0);
  EXPECT_GT(signalled, 0);
  EXPECT_GT(disk_full, 0);
}

#ifdef INDENTLAB_SWEEP_EXE
namespace {

/// Data lines of a results.csv (0 when it does not exist yet).
long table_rows(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) return 0;
  long n = -1;
  std::string line;
  while (std::getline(in, line))
    ++n;
  return std::max(0L, n);
}

/// Median resident memory over the samples taken while the table held
/// `from` to `to` rows (cases finished), or 0 when fewer than 3 such samples.
double rss_between(const std::vector<std::pair<long, long>>& samples, long from, long to) {
  std::vector<long> v;
  for (const auto& [rows, rss] : samples)
    if (rows >= from && rows < to) v.push_back(rss);
  return v.size() >= 3 ? median(v) : 0.0;
}

} // namespace

// Killed at random (SIGKILL, to the sweep or to its whole process group) and
// continued with --resume until complete. The kill times are random, not
// calibrated: whatever moment they hit (a case running, a row being
// appended, the table being rewritten, results.h5 or the regime map being
// written), the checks are the same. Memory is compared between cases only
// (samples keyed by the rows finished, not by time): the regime map drawn
// after the last row loads the renderer (+70 MiB, measured), which is not a
// leak.
TEST(Soak, SweepKilledAndResumedKeepsFinishedRowsAndFlatMemory) {
  const double seconds = 0.5 * soak_seconds();
  const fs::path dir = fresh_dir();
  std::mt19937 rng(161226);
  // 40 cases in the suite; 200 (one process runs them all) in a long soak.
  const int v_steps = seconds >= 150 ? 40 : 8;
  const long total = 5L * v_steps;
  const fs::path spec = dir / "spec.json";
  std::ofstream(spec) << R"({"name": "soak", "base": {"preset": "fig2"},
    "set": {"grid.dx": 0.02, "boundary.layer_cells": 10, "time.t_end": 1, "output.snapshot_interval": 0},
    "axes": {"motion.V": {"from": 0.01, "to": 0.03, "steps": )"
                      << v_steps << R"(}, "material.kappa": [0.25, 0.3, 0.35, 0.4, 0.45]}})";
  ChildOptions sweep = exe("INDENTLAB_SOAK_SWEEP", INDENTLAB_SWEEP_EXE);
  int sweeps = 0, kills = 0, group_kills = 0, completed = 0, resumes = 0, memory_checked = 0;
  std::vector<double> growth;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  while (elapsed() < seconds) {
    ++sweeps;
    SCOPED_TRACE("sweep " + std::to_string(sweeps));
    const fs::path out = dir / ("sweep" + std::to_string(sweeps));
    const fs::path csv = out / "results.csv";
    std::vector<int> before;
    bool done = false;
    for (int attempt = 0; attempt < 20 && !done; ++attempt) {
      std::vector<std::string> args{spec.string(), "--out", out.string(), "--jobs", "1", "--quiet"};
      if (attempt > 0) {
        args.push_back("--resume");
        ++resumes;
      }
      // Half the kills go to the process group (the sweep in a group of its own).
      // The first sweep's first process is never killed: it runs every case,
      // so the memory of one process is compared at least once whatever the
      // machine's speed makes of the random kill times.
      const bool spared = sweeps == 1 && attempt == 0;
      const bool kill = attempt < 3 && rng() % 2 == 0 && !spared;
      const bool group = rng() % 2 == 0;
      const double kill_at = 0.001 * static_cast<double>(rng() % 1500);
      sweep.own_group = group;
      // Memory is sampled once this process has finished two cases of its own (past its start-up).
      const long from_before = table_rows(csv);
      Child c(args, dir, 0, sweep);
      std::vector<std::pair<long, long>> rss; // (rows finished, VmRSS KiB)
      while (c.running()) {
        const long r = rss_kib(c.pid());
        const long rows = table_rows(csv);
        if (r > 0 && rows >= from_before + 2 && rows < total) rss.emplace_back(rows, r);
        if (kill && c.elapsed() > kill_at) {
          if (group && ::kill(-c.pid(), SIGKILL) == 0)
            ++group_kills;
          else
            c.signal(SIGKILL);
          ++kills;
          break;
        }
        // The spared process is sampled every millisecond: a case can take as
        // little as 10 ms, and each quarter of the cases needs three samples.
        std::this_thread::sleep_for(std::chrono::milliseconds(spared ? 1 : 10));
      }
      ASSERT_TRUE(c.wait(300)) << "indentlab-sweep did not end within 300 s";
      ASSERT_FALSE(crashed(c.code())) << c.err();
      // No finished row is lost: every ok case before is still ok; no case twice.
      const std::vector<int> now = fs::exists(csv) ? ok_cases(csv) : std::vector<int>{};
      for (int k : before)
        EXPECT_TRUE(std::binary_search(now.begin(), now.end(), k)) << "lost case " << k;
      before = now;
      if (c.code() == 0) {
        EXPECT_EQ(static_cast<long>(now.size()), total);
        EXPECT_EQ(table_rows(csv), total) << "a case has more than one row";
        ++completed;
        done = true;
      } else {
        ASSERT_EQ(c.code(), -SIGKILL) << c.err();
      }
      // Memory between cases of one process: the second quarter of the cases against the last.
      const double early = rss_between(rss, total / 4, total / 2);
      const double late = rss_between(rss, 3 * total / 4, total);
      if (early > 0 && late > 0) {
        ++memory_checked;
        growth.push_back(late / early - 1);
        std::printf("  sweep %d attempt %d: RSS %.0f KiB (cases %ld-%ld) -> %.0f KiB (cases %ld-%ld)\n",
                    sweeps, attempt, early, total / 4, total / 2, late, 3 * total / 4, total);
      }
    }
    EXPECT_TRUE(done) << "not complete after 20 attempts";
    fs::remove_all(out);
  }
  std::printf("sweep soak (%.0f s): %d sweeps of %ld cases, %d completed after %d random SIGKILLs (%d to the "
              "process group) and %d --resume; memory compared in %d processes\n",
              elapsed(), sweeps, total, completed, kills, group_kills, resumes, memory_checked);
  EXPECT_GT(completed, 0);
  EXPECT_GT(kills, 0);
  EXPECT_GT(resumes, 0);
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer keeps freed blocks in its quarantine (256 MB by default)
  // and so grows the resident set by design (measured 10-25 % over 40 cases):
  // the figures are printed above, the memory check belongs to normal builds.
  std::printf("memory growth not checked under AddressSanitizer (its quarantine holds freed memory)\n");
#else
  EXPECT_GT(memory_checked, 0) << "no process ran long enough to compare its memory";
  for (double g : growth)
    EXPECT_LT(g, 0.10) << "resident memory grows over the cases of one sweep";
#endif
}
#endif
