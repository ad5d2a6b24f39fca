// The headless runner's command-line contract, run as a
// real child process.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "indentlab/output.hpp"
#include "support/scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

fs::path temp_dir() {
  return indentlab::testing::scratch_dir_for_test("indentlab_batch");
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Result run(const std::string& args) {
  const fs::path d = temp_dir();
  const std::string cmd = std::string(INDENTLAB_BATCH_EXE) + " " + args + " > " + (d / "out").string() +
                          " 2> " + (d / "err").string();
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(d / "out");
  r.err = slurp(d / "err");
  return r;
}

} // namespace

TEST(Batch, HelpDocumentsTheInterface) {
  const Result r = run("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* s : {"--preset", "--set", "--output", "--summary", "--quiet", "fig2", "contact_speed"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(Batch, Fig2SummaryAgreesWithRelation19) {
  const Result r = run("--preset fig2 --summary - --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"contact_speed", "contact_speed_reference", "regime", "edge", "load", "t_end",
                          "steps", "nx", "ny", "dx", "dt", "wall_seconds", "cell_updates_per_second"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["regime"], "sub-Rayleigh");
  // The preset runs at its accuracy-first grid d/100 (the paper's is d/50).
  EXPECT_EQ(j["nx"], 201);
  EXPECT_EQ(j["steps"], 200);
  const double ref = j["contact_speed_reference"];
  EXPECT_NEAR(ref, 0.188391, 2e-6);
  // There the SBP closure with the sub-grid edge is within 0.1 % (measured 0.067 %).
  EXPECT_NEAR(j["contact_speed"].get<double>(), ref, 1e-3 * ref);
}

TEST(Batch, SetChangesTheSceneAndSupersonicHasReference) {
  const Result r = run("--preset fig2 --set motion.V=0.12 --set grid.width=2.5 --summary - --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["regime"], "supersonic");
  EXPECT_NEAR(j["contact_speed_reference"].get<double>(), 1.2, 1e-12);
}

TEST(Batch, TransonicHasNoReference) {
  const Result r = run("--preset fig3 --summary - --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["contact_speed_reference"].is_null());
  EXPECT_EQ(j["regime"], "transonic");
}

TEST(Batch, BadInputExitsTwoWithTheKey) {
  struct Case {
    const char* args;
    const char* expect;
  };
  for (const Case& c :
       {Case{"--set material.kappa=0.7", "material.kappa"}, Case{"--set grid.courant=0.9", "grid.courant"},
        Case{"--set punch.tan_thet=0.2", "punch.tan_thet"}, Case{"--preset nosuch", "fig2"},
        Case{"--bogus", "--bogus"}, Case{"/nonexistent/scene.json", "/nonexistent/scene.json"},
        Case{"--output /nonexistent/dir/run.h5", "/nonexistent/dir"}}) {
    const Result r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << ": " << r.err;
  }
}

TEST(Batch, OutputFileIsCompleteAndReadable) {
  const fs::path d = temp_dir();
  const fs::path h5 = d / "run.h5";
  const Result r = run("--preset fig2 --set grid.dx=0.02 --quiet --output " + h5.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(h5.string() + ".partial"));
  const auto f = indentlab::read_run_file(h5.string());
  EXPECT_TRUE(f.complete);
  EXPECT_EQ(f.steps_done, 100);
  EXPECT_EQ(f.t.size(), 100u);
  EXPECT_EQ(f.nx, 101);
  EXPECT_EQ(f.sigma_yy.size(), 100u * 101u);
  EXPECT_FALSE(f.snapshot_t.empty());
  EXPECT_TRUE(fs::exists(d / "run.xdmf"));
}
