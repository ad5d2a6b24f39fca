#pragma once
// A real child process for the reliability tests: indentlab-batch started
// with fork/exec (no shell), stdout and stderr to files, optional address
// space limit, wait with a deadline, signals.

#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

namespace reliability {

namespace fs = std::filesystem;

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A fresh, empty directory per test and tag, alive until the test ends (so
/// past every child the test starts) and removed then unless the test failed
/// (tests/support/scratch_dir.hpp).
inline fs::path fresh_dir(const std::string& tag = "") {
  return indentlab::testing::fresh_scratch_dir_for_test("indentlab_rel" + tag);
}

/// Extra settings of a child (the fault table, test_faults.cpp).
struct ChildOptions {
  std::vector<std::string> env; ///< "NAME=value" added to the environment (replacing NAME)
  uid_t uid = 0;                ///< > 0: setgid/setuid to this user (and gid) before exec
  gid_t gid = 0;
  std::string exe;        ///< the program; empty: INDENTLAB_BATCH_EXE
  bool own_group = false; ///< the child leads a process group of its own (kill(-pid) reaches it)
};

class Child {
public:
  /// Starts INDENTLAB_BATCH_EXE with args; stdout/stderr go to dir/out, dir/err.
  /// as_limit_bytes > 0 caps the address space (not under sanitizers, which
  /// reserve terabytes of shadow memory).
  Child(const std::vector<std::string>& args, const fs::path& dir, double as_limit_bytes = 0,
        const ChildOptions& opt = {})
      : out_(dir / "out"), err_(dir / "err") {
    std::vector<std::string> argv_s{opt.exe.empty() ? std::string(INDENTLAB_BATCH_EXE) : opt.exe};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    // Everything allocated before fork(): the child only calls async-signal-safe functions.
    std::vector<char*> argv;
    for (auto& s : argv_s)
      argv.push_back(s.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_s;
    for (char** e = environ; *e != nullptr; ++e) {
      // A variable of opt.env replaces the inherited one (getenv and the
      // shell would otherwise each take a different copy of PATH).
      const std::string entry = *e, name = entry.substr(0, entry.find('=') + 1);
      bool replaced = false;
      for (const std::string& s : opt.env)
        replaced = replaced || s.rfind(name, 0) == 0;
      if (!replaced) env_s.push_back(entry);
    }
    env_s.insert(env_s.end(), opt.env.begin(), opt.env.end());
    std::vector<char*> envp;
    for (auto& s : env_s)
      envp.push_back(s.data());
    envp.push_back(nullptr);
    const std::string out_s = out_.string(), err_s = err_.string();
    pid_ = ::fork();
    if (pid_ == 0) {
      const int o = ::open(out_s.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err_s.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (o < 0 || e < 0) ::_exit(127);
      ::dup2(o, 1);
      ::dup2(e, 2);
      if (opt.own_group) ::setpgid(0, 0);
      if (as_limit_bytes > 0 && !kSanitized) {
        rlimit r{};
        r.rlim_cur = r.rlim_max = static_cast<rlim_t>(as_limit_bytes);
        ::setrlimit(RLIMIT_AS, &r);
      }
      if (opt.uid > 0 && (::setgroups(0, nullptr) != 0 || ::setgid(opt.gid) != 0 || ::setuid(opt.uid) != 0))
        ::_exit(126);
      ::execve(argv[0], argv.data(), envp.data());
      ::_exit(127);
    }
    start_ = std::chrono::steady_clock::now();
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      int st = 0;
      ::waitpid(pid_, &st, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  /// Sends `sig`, unless the child was reaped already (its pid may be reused).
  void signal(int sig) const {
    if (!reaped_) ::kill(pid_, sig);
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  /// Waits up to `seconds`; on timeout kills the child and returns false.
  /// True at once if running() has reaped it already: waitpid() would then
  /// fail with ECHILD until the deadline (the "sweep did not finish in 300 s"
  /// of the sweep soak was this, not the sweep).
  bool wait(double seconds) {
    if (reaped_) return true;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (true) {
      const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
      if (r == pid_) {
        reaped_ = true;
        return true;
      }
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status_, 0);
        reaped_ = true;
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  bool running() {
    if (reaped_) return false;
    const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
    if (r == pid_) reaped_ = true;
    return !reaped_;
  }
  /// Exit code, or -signal if killed by a signal.
  int code() const {
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : WIFSIGNALED(status_) ? -WTERMSIG(status_) : -1000;
  }
  std::string out() const { return slurp(out_); }
  std::string err() const { return slurp(err_); }

private:
  fs::path out_, err_;
  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
  std::chrono::steady_clock::time_point start_;
};

} // namespace reliability
