// The visualiser ended by a signal mid-run (SIGTERM, as a session's end or
// `kill` sends; SIGINT, Ctrl+C in its terminal), in its window and in
// --screenshot mode: it closes its window, which removes the run's temporary
// file, and exits 128 + the signal, not killed by it. Its TMPDIR, its own
// here, must be left empty.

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

/// How the visualiser ended after `sig`, sent once its run file is in TMPDIR.
struct Ending {
  bool spawned = false; ///< posix_spawn started the program
  bool started = false; ///< the run file appeared before the program exited or 60 s passed
  bool early = false;   ///< the program exited before its run file appeared
  bool gone = false;    ///< it exited within 60 s of the signal
  int status = 0;       ///< waitpid's status
};

Ending run_until_signalled(std::vector<std::string> args, int sig, const fs::path& tmp,
                           const fs::path& home) {
  std::vector<std::string> env = environment(tmp, home);
  auto argv = pointers(args);
  auto envp = pointers(env);
  Ending e;
  pid_t pid = -1;
  e.spawned = posix_spawn(&pid, INDENTLAB_GUI_EXE, nullptr, nullptr, argv.data(), envp.data()) == 0;
  if (!e.spawned) return e;
  const auto exited = [&] { return ::waitpid(pid, &e.status, WNOHANG) == pid; };
  // The run has started when its file is in TMPDIR.
  e.started = wait_for([&] { return (e.early = exited()) || has_run_file(tmp); }, std::chrono::seconds(60)) &&
              !e.early;
  if (e.early) return e;
  if (::kill(pid, e.started ? sig : SIGKILL) != 0) return e;
  e.gone = wait_for(exited, std::chrono::seconds(60));
  if (!e.gone) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &e.status, 0);
  }
  return e;
}

void expect_a_clean_exit(const Ending& e, int sig, const fs::path& tmp) {
  ASSERT_TRUE(e.spawned) << "posix_spawn of " << INDENTLAB_GUI_EXE << " failed";
  ASSERT_TRUE(e.started) << "no indentlab-gui-* run file appeared in " << tmp << " before the visualiser "
                         << (e.early ? "exited" : "had run 60 s");
  ASSERT_TRUE(e.gone) << "the visualiser did not exit within 60 s of " << strsignal(sig);
  EXPECT_TRUE(WIFEXITED(e.status)) << "ended by signal " << (WIFSIGNALED(e.status) ? WTERMSIG(e.status) : 0);
  if (WIFEXITED(e.status)) {
    EXPECT_EQ(WEXITSTATUS(e.status), 128 + sig);
  }
  EXPECT_EQ(entries(tmp), std::vector<std::string>{}) << "left in TMPDIR after " << strsignal(sig);
}

// 801 x 801 until t = 5 (4000 steps): minutes of run, so the signal comes mid-run.
const std::vector<std::string> kLongRun = {INDENTLAB_GUI_EXE, "--preset", "fig2",        "--set",
                                           "grid.dx=0.0025",  "--set",    "time.t_end=5"};

class QuitSignal : public ::testing::TestWithParam<int> {};

TEST_P(QuitSignal, MidRunRemovesTheRunFileAndExits128PlusTheSignal) {
  const int sig = GetParam();
  const indentlab::testing::ScratchDir tmp("indentlab_quit_tmp"), home("indentlab_quit_home");
  expect_a_clean_exit(run_until_signalled(kLongRun, sig, tmp.path(), home.path()), sig, tmp.path());
}

// --screenshot runs its steps in a loop of its own, outside the event loop:
// the signal ends that loop too, and no picture of the closed window is written.
TEST_P(QuitSignal, MidScreenshotRemovesTheRunFileWritesNoPictureAndExits128PlusTheSignal) {
  const int sig = GetParam();
  const indentlab::testing::ScratchDir tmp("indentlab_quit_tmp"), home("indentlab_quit_home");
  const fs::path shot = home.path() / "shot.png";
  std::vector<std::string> args = kLongRun;
  args.insert(args.end(), {"--screenshot", shot.string(), "--steps", "4000", "--size", "800x600"});
  expect_a_clean_exit(run_until_signalled(args, sig, tmp.path(), home.path()), sig, tmp.path());
  EXPECT_FALSE(fs::exists(shot)) << shot << " written after " << strsignal(sig);
}

INSTANTIATE_TEST_SUITE_P(Signals, QuitSignal, ::testing::Values(SIGTERM, SIGINT),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return std::string(p.param == SIGTERM ? "SIGTERM" : "SIGINT");
                         });

} // namespace
