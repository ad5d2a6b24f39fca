// Crash and interrupt safety with a real indentlab-batch child process
//: SIGKILL mid-run leaves no file or a readable partial
// one whose steps are consistent; SIGINT finishes the current step, writes
// what it has (complete = 0) and exits 130. About 20 s: label slow.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include "child.hpp"
#include "indentlab/output.hpp"
#include "indentlab/scene.hpp"

using namespace reliability;
using namespace indentlab;

namespace {

void expect_consistent(const RunFile& f, double dt) {
  const std::size_t n = f.t.size();
  ASSERT_EQ(f.X.size(), n);
  ASSERT_EQ(f.P.size(), n);
  ASSERT_EQ(f.sigma_yy.size(), n * static_cast<std::size_t>(f.nx));
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_NEAR(f.t[k], static_cast<double>(k + 1) * dt, 1e-9 * (1 + f.t[k])) << "row " << k;
    ASSERT_TRUE(std::isfinite(f.X[k]) && std::isfinite(f.P[k]) && std::isfinite(f.p[k])) << "row " << k;
  }
  for (const auto* a : {&f.sigma_yy, &f.v, &f.u})
    for (double x : *a)
      ASSERT_TRUE(std::isfinite(x));
}

double scene_dt(const RunFile& f) {
  return scene_from_json_text(f.scene_json).dt();
}

} // namespace

namespace {

/// A batch run of 400 t_end steps, surface history every step: at t_end =
/// 400 (160000 steps) about 40 s of CPU on one thread here (t_end = 80 took
/// 7.9 s of CPU, 16.8 s wall at load 7, /usr/bin/time). The tests below kill
/// or interrupt it at most 6 s of wall time after it started, so it is still
/// running then on a machine six times faster than this one, and a longer run
/// costs nothing: the steps done by the signal depend on the wall time, not
/// on t_end. The punch reaches the same depth (0.16) at any t_end, so the
/// scene fits the same domain.
std::vector<std::string> long_run_args(const fs::path& out, int t_end = 400) {
  char speed[64];
  std::snprintf(speed, sizeof speed, "motion.V=%.17g", 0.16 / t_end);
  return {
      "--preset", "fig2",      "--set", "grid.dx=0.005",    "--set", "time.t_end=" + std::to_string(t_end),
      "--set",    speed,       "--set", "scheme.threads=1", "--set", "output.snapshot_interval=0",
      "--output", out.string()};
}

/// The (done, total) of every progress line the child has printed so far.
std::vector<std::pair<int, int>> progress_lines(const Child& c) {
  static const std::regex re(R"(step (\d+)/(\d+))");
  const std::string err = c.err();
  std::vector<std::pair<int, int>> lines;
  for (auto it = std::sregex_iterator(err.begin(), err.end(), re); it != std::sregex_iterator(); ++it)
    lines.emplace_back(std::stoi((*it)[1]), std::stoi((*it)[2]));
  return lines;
}

/// Waits until the child's progress line shows at least `fraction` of the
/// steps done; returns (done, total), or (-1, -1) if the child ended first.
std::pair<int, int> wait_for_progress(Child& c, double fraction, double timeout) {
  while (c.elapsed() < timeout) {
    if (!c.running()) return {-1, -1};
    const auto lines = progress_lines(c);
    if (!lines.empty() && lines.back().second > 0 && lines.back().first >= fraction * lines.back().second)
      return lines.back();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return {-1, -1};
}

/// Waits for a progress line newer than the newest one printed so far and
/// returns the steps of (the line before it, the new line), or (-1, -1) if
/// the child ended or `timeout` passed. The lines come every 0.5 s, so the
/// difference is the steps of one such interval at the child's own rate.
std::pair<int, int> wait_for_next_line(Child& c, double timeout) {
  const std::size_t seen = progress_lines(c).size();
  while (c.elapsed() < timeout && c.running()) {
    const auto lines = progress_lines(c);
    if (lines.size() > seen && lines.size() >= 2) return {lines[lines.size() - 2].first, lines.back().first};
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return {-1, -1};
}

} // namespace

TEST(Signals, SigkillMidRunLeavesNoFileOrAReadablePartial) {
  int partial_files = 0, no_file = 0;
  // The writer flushes every 2 s of the child's wall time (RunRecorder::record)
  // and the child prints its first progress line 1 s into the run, then one
  // every 0.5 s. The kills come 2.5, 3.5 and 4.5 s after the first line (at
  // least one flush made), each right after a fresh progress line: the steps
  // done at the kill are then known to within about one line interval at
  // whatever rate this machine runs. The last kill comes about 6 s of wall
  // time into the run; the run (long_run_args: 40 s of CPU here) is still
  // going then on a machine six times faster. The 32000 steps it had (7.9 s
  // of CPU here) would have ended before the last kill on a machine 1.5
  // times faster than this one's CPU figure.
  for (double after_first_line : {2.5, 3.5, 4.5}) {
    SCOPED_TRACE("killed " + std::to_string(after_first_line) + " s after the first progress line");
    const fs::path dir = fresh_dir("_" + std::to_string(static_cast<int>(after_first_line * 10)));
    const fs::path out = dir / "run.h5";
    Child child(long_run_args(out), dir);
    const int total = wait_for_progress(child, 0.0, 120).second;
    ASSERT_GT(total, 0) << "no progress line: " << child.err();
    const double first_line_at = child.elapsed();
    while (child.elapsed() < first_line_at + after_first_line && child.running())
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const auto [before, at_kill] = wait_for_next_line(child, first_line_at + after_first_line + 60);
    ASSERT_GT(at_kill, 0) << "the run ended or stalled before the kill: " << child.err();
    child.signal(SIGKILL);
    ASSERT_TRUE(child.wait(30));
    EXPECT_EQ(child.code(), -SIGKILL);
    EXPECT_FALSE(fs::exists(out)) << "a killed run must not leave a file under the final name";
    const std::string partial = out.string() + ".partial";
    if (!fs::exists(partial)) {
      ++no_file;
      continue;
    }
    RunFile f;
    ASSERT_NO_THROW(f = read_run_file(partial)) << "killed at step " << at_kill << " of " << total;
    ++partial_files;
    EXPECT_FALSE(f.complete);
    EXPECT_GT(f.steps_done, 0);
    EXPECT_LT(f.steps_done, total);
    EXPECT_GE(static_cast<long>(f.t.size()), f.steps_done) << "rows lost before the last flush";
    // No more rows than steps done by the kill: the last line's step plus two
    // line intervals (1 s) of steps for the time between that line and the kill.
    const long steps_per_line = at_kill - before;
    EXPECT_LE(static_cast<long>(f.t.size()), at_kill + 2 * steps_per_line + 100)
        << "last line at step " << at_kill << ", " << steps_per_line << " steps per line";
    expect_consistent(f, scene_dt(f));
    std::printf(
        "SIGKILL at step %d of %d (%ld steps per 0.5 s): partial file readable, steps_done %ld, %zu rows\n",
        at_kill, total, steps_per_line, f.steps_done, f.t.size());
    fs::remove_all(dir);
  }
  std::printf("SIGKILL: %d readable partial files, %d without a file\n", partial_files, no_file);
  // Every kill comes after the first flush (above): each leaves a readable partial file.
  EXPECT_EQ(partial_files, 3);
  EXPECT_EQ(no_file, 0);
}

TEST(Signals, SigintWritesWhatItHasAndExits130) {
  const fs::path dir = fresh_dir();
  const fs::path out = dir / "run.h5";
  auto args = long_run_args(out);
  args.insert(args.end(), {"--summary", (dir / "summary.json").string()});
  Child child(args, dir);
  // At the first progress line (1 s into the run), whatever the machine: the
  // run has 40 s of CPU here. It waited for 30 % of a 16000-step run (3.9 s of
  // CPU here): a machine three times faster reached that only at its first
  // line, 0.3 s before the run's end, and one four times faster never showed
  // a line; a machine three times slower took 4 s to get there.
  const auto [done, total] = wait_for_progress(child, 0.0, 120);
  ASSERT_GT(done, 0) << child.err();
  child.signal(SIGINT);
  ASSERT_TRUE(child.wait(60));
  EXPECT_EQ(child.code(), 130) << child.err();
  EXPECT_NE(child.err().find("interrupted by SIGINT at step"), std::string::npos) << child.err();
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  const RunFile f = read_run_file(out.string());
  EXPECT_FALSE(f.complete);
  EXPECT_GE(f.steps_done, done);
  EXPECT_LT(f.steps_done, total);
  EXPECT_EQ(static_cast<long>(f.t.size()), f.steps_done) << "every step done is in the file";
  expect_consistent(f, scene_dt(f));
  const auto summary = nlohmann::json::parse(slurp(dir / "summary.json"));
  EXPECT_FALSE(summary["complete"].get<bool>());
  EXPECT_EQ(summary["steps"].get<long>(), f.steps_done);
  std::printf("SIGINT at step %d of %d: exit 130, file with %ld steps, complete = 0\n", done, total,
              f.steps_done);
  fs::remove_all(dir);
}
