/// @file test_scratch_dir.cpp
/// The scratch-directory helper (scratch_dir.hpp): a passed test's directory
/// goes with its read-only parts, a failed test's stays with its marker, and
/// scratch_dir_for_test's lives to the end of its test. The failing and the
/// ending tests run in a child process (this program with
/// INDENTLAB_SCRATCH_CHILD set, which registers the ScratchDir*Child cases),
/// whose stderr and files are looked at from outside.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/scratch_dir.hpp"

namespace fs = std::filesystem;
using indentlab::testing::ScratchDir;

namespace {

/// This program running the child case `test` with TMPDIR=dir; its stderr.
std::string run_child(const std::string& test, const fs::path& dir, int* code) {
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const std::string cmd = "INDENTLAB_SCRATCH_CHILD=1 TMPDIR=" + dir.string() + " " + self.string() +
                          " --gtest_filter=" + test + " > " + (dir / "out").string() + " 2> " +
                          (dir / "err").string();
  const int status = std::system(cmd.c_str());
  *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(dir / "err");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The entries of dir other than the child's out and err.
std::vector<std::string> made_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != "out" && e.path().filename() != "err") names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

} // namespace

TEST(ScratchDir, APassedTestsDirectoryGoesWithItsReadOnlyParts) {
  fs::path made;
  {
    const ScratchDir dir("indentlab_scratch_test");
    made = dir.path();
    ASSERT_TRUE(fs::is_directory(made));
    EXPECT_TRUE(fs::equivalent(made.parent_path(), fs::temp_directory_path())) << made;
    EXPECT_NE(made.filename().string().find("ScratchDir_APassedTestsDirectoryGoesWithItsReadOnlyParts"),
              std::string::npos)
        << made;
    EXPECT_TRUE(fs::exists(made.string() + ".scratch-held"));
    fs::create_directories(dir / "locked" / "deeper");
    std::ofstream(dir / "locked" / "deeper" / "file") << "x";
    fs::permissions(dir / "locked" / "deeper", fs::perms::owner_read | fs::perms::owner_exec);
    fs::permissions(dir / "locked", fs::perms::none);
  }
  EXPECT_FALSE(fs::exists(made));
  EXPECT_FALSE(fs::exists(made.string() + ".scratch-held"));
}

TEST(ScratchDir, AFailedTestKeepsItsDirectoryAndSaysWhere) {
  const ScratchDir dir("indentlab_scratch_parent");
  int code = 0;
  const std::string err = run_child("ScratchDirFailingChild.KeepsItsDirectory", dir.path(), &code);
  EXPECT_EQ(code, 1) << err;
  const std::vector<std::string> left = made_in(dir.path());
  ASSERT_EQ(left.size(), 2u) << err;
  EXPECT_EQ(left[1], left[0] + ".scratch-held");
  EXPECT_TRUE(fs::exists(dir / left[0] / "kept"));
  EXPECT_NE(err.find("its scratch directory is kept: " + (dir / left[0]).string()), std::string::npos) << err;
}

TEST(ScratchDir, ScratchDirForTestLivesToTheEndOfTheTest) {
  const ScratchDir dir("indentlab_scratch_parent");
  int code = 0;
  const std::string err = run_child("ScratchDirEndingChild.UsesScratchDirForTest", dir.path(), &code);
  EXPECT_EQ(code, 0) << err;
  EXPECT_EQ(made_in(dir.path()), std::vector<std::string>{}) << err;
}

namespace {

class FailsWithAScratchDir : public ::testing::Test {
  void TestBody() override {
    const ScratchDir dir("child");
    std::ofstream(dir / "kept") << "x";
    ADD_FAILURE() << "the failure the parent test asks for";
  }
};

class UsesScratchDirForTest : public ::testing::Test {
  void TestBody() override {
    const fs::path a = indentlab::testing::scratch_dir_for_test("child");
    std::ofstream(a / "file") << "x";
    EXPECT_EQ(indentlab::testing::scratch_dir_for_test("child"), a) << "the same tag: the same directory";
    EXPECT_TRUE(fs::exists(a / "file")) << "alive after the call that made it";
    EXPECT_TRUE(fs::is_empty(indentlab::testing::fresh_scratch_dir_for_test("child"))) << "fresh: emptied";
  }
};

// Only in the child: the suite's own run (and ctest's listing) has no such cases.
const bool child_cases_registered = [] {
  if (std::getenv("INDENTLAB_SCRATCH_CHILD") == nullptr) return false;
  ::testing::RegisterTest("ScratchDirFailingChild", "KeepsItsDirectory", nullptr, nullptr, __FILE__, __LINE__,
                          [] { return new FailsWithAScratchDir; });
  ::testing::RegisterTest("ScratchDirEndingChild", "UsesScratchDirForTest", nullptr, nullptr, __FILE__,
                          __LINE__, [] { return new UsesScratchDirForTest; });
  return true;
}();

} // namespace
