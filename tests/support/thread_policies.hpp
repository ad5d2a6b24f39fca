#pragma once
// The scheduling policies of this process's threads, as the kernel reports
// them (/proc/self/task/<tid>/stat, field 41, proc(5)): an observation the
// code under test does not make itself.

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace indentlab::testing {

/// The policy in a /proc stat line (field 41), -1 if it cannot be read.
inline int policy_in_stat(const std::string& stat) {
  const auto close = stat.rfind(')'); // the name may hold spaces: fields 3.. follow the last ')'
  if (close == std::string::npos) return -1;
  std::istringstream rest(stat.substr(close + 1));
  std::string field;
  for (int k = 3; k <= 41 && rest >> field; ++k)
    if (k == 41) return std::stoi(field);
  return -1;
}

inline std::string read_whole(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The calling thread's policy as the kernel reports it.
inline int policy_of_this_thread() {
  return policy_in_stat(read_whole("/proc/thread-self/stat"));
}

/// The policy (SCHED_OTHER 0, SCHED_IDLE 5, ...) of every thread of this
/// process whose name (comm) is `name`, in no particular order.
inline std::vector<int> policies_of_threads_named(const std::string& name) {
  std::vector<int> out;
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream comm_file(task.path() / "comm");
    std::string comm;
    if (!std::getline(comm_file, comm) || comm != name) continue;
    if (const int policy = policy_in_stat(read_whole(task.path() / "stat")); policy >= 0)
      out.push_back(policy);
  }
  return out;
}

/// Waits (up to `seconds`) until at least `at_least` threads are named
/// `name` and every one so named has `policy` (a thread sets its name and
/// policy as it starts); returns the policies last seen.
inline std::vector<int> wait_for_threads_named(const std::string& name, int policy, std::size_t at_least = 1,
                                               double seconds = 20) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    std::vector<int> seen = policies_of_threads_named(name);
    bool all = seen.size() >= at_least;
    for (int p : seen)
      all = all && p == policy;
    if (all || std::chrono::steady_clock::now() > until) return seen;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

} // namespace indentlab::testing
