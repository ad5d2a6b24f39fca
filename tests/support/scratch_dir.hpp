#pragma once
// Scratch directories for the tests, removed when they are done with.
//
// A ScratchDir is a fresh directory under std::filesystem::temp_directory_path()
// ($TMPDIR, else /tmp; ctest gives every test a TMPDIR of its own,
// tests/CMakeLists.txt), named <tag>_<pid>_<suite>_<test>[_<n>]. Its destructor
// makes every entry writable again (some tests make parts read-only on
// purpose) and removes it. If the current test has failed it keeps the
// directory instead and prints its path to stderr. Removal errors go to
// stderr; nothing is thrown from the destructor.
//
// Beside the directory, from its creation until its removal, lies the file
// <directory>.scratch-held. tests/support/check_test_tmp.py excuses a
// directory with that file: its test failed (kept on purpose) or died before
// the destructor ran. Every other entry left in a passed test's TMPDIR is a leak.

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace indentlab::testing {

namespace scratch_detail {

namespace fs = std::filesystem;

/// "<suite>_<test>" of the running test ("<suite>" outside a test body,
/// "program" outside a suite), '/' of parameterised names made '_'.
inline std::string running_test_name() {
  const ::testing::UnitTest* unit = ::testing::UnitTest::GetInstance();
  std::string name = "program";
  if (const ::testing::TestInfo* info = unit->current_test_info())
    name = std::string(info->test_suite_name()) + "_" + info->name();
  else if (const ::testing::TestSuite* suite = unit->current_test_suite())
    name = suite->name();
  for (char& c : name)
    if (c == '/') c = '_';
  return name;
}

/// Whether what is running has failed: the test, else its suite, else the program.
inline bool running_test_failed() {
  const ::testing::UnitTest* unit = ::testing::UnitTest::GetInstance();
  if (const ::testing::TestInfo* info = unit->current_test_info()) return info->result()->Failed();
  if (const ::testing::TestSuite* suite = unit->current_test_suite()) return suite->Failed();
  return unit->Failed();
}

inline fs::path held_marker(const fs::path& dir) {
  return fs::path(dir.string() + ".scratch-held");
}

/// Adds the owner's write (and search) permission to `root` and everything
/// below it, as far as it can, so that remove_all can empty read-only
/// directories; what it cannot change, remove_all reports.
inline void make_writable(const fs::path& root) {
  const auto add = fs::perm_options::add;
  std::error_code ec;
  fs::permissions(root, fs::perms::owner_all, add, ec);
  for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    std::error_code entry_ec;
    if (it->is_symlink(entry_ec)) continue;
    const auto perms =
        it->is_directory(entry_ec) ? fs::perms::owner_all : fs::perms::owner_read | fs::perms::owner_write;
    fs::permissions(it->path(), perms, add, entry_ec);
  }
}

} // namespace scratch_detail

class ScratchDir {
public:
  /// Creates <temp_directory_path>/<tag>_<pid>_<suite>_<test>, with _2, _3,
  /// ... appended if that exists. Throws std::filesystem::filesystem_error if
  /// it cannot be created.
  explicit ScratchDir(const std::string& tag) {
    namespace fs = std::filesystem;
    const fs::path base = fs::temp_directory_path() / (tag + "_" + std::to_string(::getpid()) + "_" +
                                                       scratch_detail::running_test_name());
    path_ = base;
    for (int n = 2; !fs::create_directories(path_); ++n)
      path_ = base.string() + "_" + std::to_string(n);
    std::ofstream(scratch_detail::held_marker(path_)) << "held by a running test's ScratchDir\n";
  }

  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  ~ScratchDir() {
    if (scratch_detail::running_test_failed()) {
      std::fprintf(stderr, "ScratchDir: the test failed; its scratch directory is kept: %s\n", path_.c_str());
      return;
    }
    std::error_code ec;
    if (std::filesystem::exists(path_, ec)) scratch_detail::make_writable(path_);
    std::filesystem::remove_all(path_, ec);
    if (ec) std::fprintf(stderr, "ScratchDir: cannot remove %s: %s\n", path_.c_str(), ec.message().c_str());
    std::error_code marker_ec;
    std::filesystem::remove(scratch_detail::held_marker(path_), marker_ec);
  }

  const std::filesystem::path& path() const noexcept { return path_; }
  std::string string() const { return path_.string(); }
  std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

namespace scratch_detail {

/// The ScratchDirs of scratch_dir_for_test, released when what made them
/// ends: a test (OnTestEnd), else its suite, else the program.
class Registry : public ::testing::EmptyTestEventListener {
public:
  static Registry& instance() {
    // Owned by gtest's listener list once appended (which never deletes it before exit).
    static Registry* const registry = [] {
      auto* r = new Registry;
      ::testing::UnitTest::GetInstance()->listeners().Append(r);
      return r;
    }();
    return *registry;
  }

  const fs::path& dir(const std::string& tag, bool empty_first) {
    const std::string scope = running_test_name();
    for (auto& held : held_)
      if (held.scope == scope && held.tag == tag) {
        if (empty_first) empty(held.dir->path());
        return held.dir->path();
      }
    held_.push_back({scope, tag, std::make_unique<ScratchDir>(tag)});
    return held_.back().dir->path();
  }

  void OnTestEnd(const ::testing::TestInfo&) override { release(); }
  void OnTestSuiteEnd(const ::testing::TestSuite&) override { release(); }
  void OnTestProgramEnd(const ::testing::UnitTest&) override { release(); }

private:
  struct Held {
    std::string scope, tag;
    std::unique_ptr<ScratchDir> dir;
  };

  void release() {
    const std::string scope = running_test_name();
    std::erase_if(held_, [&](const Held& h) { return h.scope == scope; });
  }

  static void empty(const fs::path& dir) {
    make_writable(dir);
    for (const auto& entry : fs::directory_iterator(dir))
      fs::remove_all(entry.path());
  }

  std::vector<Held> held_;
};

} // namespace scratch_detail

/// A ScratchDir that lives until the running test ends (made outside a test
/// body: until its suite, or the program, ends), for helpers that return a
/// path. The same tag in the same test gives the same directory.
inline std::filesystem::path scratch_dir_for_test(const std::string& tag) {
  return scratch_detail::Registry::instance().dir(tag, false);
}

/// scratch_dir_for_test, emptied if this test made it already.
inline std::filesystem::path fresh_scratch_dir_for_test(const std::string& tag) {
  return scratch_detail::Registry::instance().dir(tag, true);
}

} // namespace indentlab::testing
