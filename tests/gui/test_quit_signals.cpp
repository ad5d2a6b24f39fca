// The visualiser ended by a signal mid-run (SIGTERM, as a session's end or
// `kill` sends; SIGINT, Ctrl+C in its terminal): it closes its window, which
// removes the run's temporary file, and exits 128 + the signal, not killed
// by it. Its TMPDIR, its own here, must be left empty.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// The names of dir's entries, sorted.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool has_run_file(const fs::path& dir) {
  for (const auto& name : entries(dir))
    if (name.rfind("indentlab-gui-", 0) == 0) return true;
  return false;
}

/// Polls `done` every 20 ms until it holds or `limit` passes (the bound of a
/// failure, not a timing): whether it held.
bool wait_for(const std::function<bool()>& done, std::chrono::seconds limit) {
  const auto end = Clock::now() + limit;
  while (!done()) {
    if (Clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

/// The environment with TMPDIR, HOME and XDG_CONFIG_HOME replaced (the
/// window's settings go to `home`, its run file to `tmp`).
std::vector<std::string> environment(const fs::path& tmp, const fs::path& home) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    if (entry.rfind("TMPDIR=", 0) && entry.rfind("HOME=", 0) && entry.rfind("XDG_CONFIG_HOME=", 0))
      env.push_back(entry);
  }
  env.push_back("TMPDIR=" + tmp.string());
  env.push_back("HOME=" + home.string());
  env.push_back("XDG_CONFIG_HOME=" + (home / "config").string());
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& words) {
  std::vector<char*> p;
  for (auto& w : words)
    p.push_back(w.data());
  p.push_back(nullptr);
  return p;
}

class QuitSignal : public ::testing::TestWithParam<int> {};

TEST_P(QuitSignal, MidRunRemovesTheRunFileAndExits128PlusTheSignal) {
  const int sig = GetParam();
  const indentlab::testing::ScratchDir tmp("indentlab_quit_tmp"), home("indentlab_quit_home");
  // 801 x 801 until t = 5 (4000 steps): minutes of run, so the signal comes mid-run.
  std::vector<std::string> args = {INDENTLAB_GUI_EXE, "--preset", "fig2",        "--set",
                                   "grid.dx=0.0025",  "--set",    "time.t_end=5"};
  std::vector<std::string> env = environment(tmp.path(), home.path());
  auto argv = pointers(args);
  auto envp = pointers(env);
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, INDENTLAB_GUI_EXE, nullptr, nullptr, argv.data(), envp.data()), 0);
  int status = 0;
  const auto exited = [&] { return ::waitpid(pid, &status, WNOHANG) == pid; };
  // The run has started when its file is in TMPDIR.
  bool early = false, gone = false;
  const bool started =
      wait_for([&] { return (early = exited()) || has_run_file(tmp.path()); }, std::chrono::seconds(60)) &&
      !early;
  if (!early) {
    ASSERT_EQ(::kill(pid, started ? sig : SIGKILL), 0);
    gone = wait_for(exited, std::chrono::seconds(60));
    if (!gone) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
  }
  ASSERT_TRUE(started) << "no indentlab-gui-* run file appeared in " << tmp.path()
                       << " before the visualiser " << (early ? "exited" : "had run 60 s");
  ASSERT_TRUE(gone) << "the visualiser did not exit within 60 s of " << strsignal(sig);
  EXPECT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  if (WIFEXITED(status)) {
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
  }
  EXPECT_EQ(entries(tmp.path()), std::vector<std::string>{}) << "left in TMPDIR after " << strsignal(sig);
}

INSTANTIATE_TEST_SUITE_P(Signals, QuitSignal, ::testing::Values(SIGTERM, SIGINT),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return std::string(p.param == SIGTERM ? "SIGTERM" : "SIGINT");
                         });

} // namespace
