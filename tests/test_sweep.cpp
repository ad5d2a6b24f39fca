// Parameter sweeps: the SPEC's checks, the case product, the table's
// durability, and sweeps through the real indentlab-sweep binary, checked
// against relation (19), alpha0 = V/tan(theta) and the regime boundaries of
// docs/method.md section 6.1 (V_R, c1 tan(theta)), none of which the sweep computes
// itself from the run.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <hdf5.h>

#include <nlohmann/json.hpp>

#include "indentlab/accuracy.hpp"
#include "indentlab/analytic.hpp"
#include "indentlab/error.hpp"
#include "indentlab/sweep.hpp"
#include "support/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace indentlab;

namespace {

fs::path fresh_dir() {
  return indentlab::testing::fresh_scratch_dir_for_test("indentlab_sweep");
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

struct Result {
  int code = -1;
  std::string out, err;
};

Result run_sweep_exe(const fs::path& dir, const std::string& args) {
  const std::string cmd = std::string(INDENTLAB_SWEEP_EXE) + " " + args + " > " + (dir / "stdout").string() +
                          " 2> " + (dir / "stderr").string();
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "stdout");
  r.err = slurp(dir / "stderr");
  return r;
}

std::string error_of(const std::string& spec) {
  try {
    sweep_spec_from_json_text(spec);
  } catch (const InputError& e) {
    return e.key() + "|" + e.what();
  }
  return "(accepted)";
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);)
    out.push_back(l);
  return out;
}

} // namespace

TEST(SweepSpec, BadSpecsNameTheKey) {
  const std::map<std::string, std::string> cases = {
      {R"({"axes": {"motion.V": [0.01]}, "acuracy": 0.001})", "acuracy"},
      {R"({"name": "x"})", "axes"},
      {R"({"axes": {}})", "axes"},
      {R"({"axes": {"motion.V": []}})", "axes.motion.V"},
      {R"({"axes": {"motion.W": [0.01]}})", "axes.motion.W"},
      {R"({"axes": {"motion.V": ["fast"]}})", "axes.motion.V[0]"},
      {R"({"axes": {"motion.V": {"from": 0.01, "to": 0.02}}})", "axes.motion.V.steps"},
      {R"({"axes": {"motion.V": {"from": 0.01, "to": 0.02, "steps": 0}}})", "axes.motion.V.steps"},
      {R"({"axes": {"motion.V": {"from": 0.01, "to": 0.02, "steps": 2.5}}})", "axes.motion.V.steps"},
      {R"({"axes": {"motion.V": {"from": 0, "to": 0.02, "steps": 3, "scale": "log"}}})",
       "axes.motion.V.scale"},
      {R"({"axes": {"motion.V": {"from": 0.01, "to": 0.02, "steps": 3, "scale": "cubic"}}})",
       "axes.motion.V.scale"},
      {R"({"axes": {"motion.V": {"to": 0.02, "steps": 3}}})", "axes.motion.V.from"},
      {R"({"axes": {"motion.V": {"from": 0.01, "to": 0.02, "steps": 3, "step": 1}}})", "axes.motion.V.step"},
      {R"({"axes": {"motion.V": [0.01]}, "accuracy": 0.5})", "accuracy"},
      {R"({"axes": {"motion.V": [0.01]}, "accuracy": "high"})", "accuracy"},
      {R"({"axes": {"grid.dx": [0.01]}, "accuracy": 0.001})", "axes.grid.dx"},
      {R"({"axes": {"motion.V": [0.01]}, "set": {"motion.V": 0.02}})", "axes.motion.V"},
      {R"({"axes": {"motion.V": [0.01]}, "set": {"punch.tan": 0.2}})", "set.punch.tan"},
      {R"({"axes": {"motion.V": [0.01]}, "set": [1]})", "set"},
      {R"({"axes": {"motion.V": [0.01]}, "base": {"preset": "fig9"}})", "base.preset"},
      {R"({"axes": {"motion.V": [0.01]}, "base": {"preset": "fig2", "grid": {}}})", "base"},
      {R"({"axes": {"motion.V": [0.01]}, "base": {"material": {"kapa": 0.3}}})", "base.material.kapa"},
      {R"({"axes": {"a.b": {"from": 1, "to": 2, "steps": 1000}, "c.d": [1]}})", "axes.a.b"},
      {R"([1, 2])", "SPEC"},
      {R"({"axes": )", "SPEC"},
  };
  for (const auto& [spec, key] : cases) {
    const std::string e = error_of(spec);
    ASSERT_NE(e, "(accepted)") << spec;
    EXPECT_EQ(e.substr(0, e.find('|')), key) << spec << " -> " << e;
    // The message itself starts with the key and is one line.
    const std::string msg = e.substr(e.find('|') + 1);
    EXPECT_EQ(msg.rfind(key, 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(SweepSpec, BinaryExitsTwoWithOneLine) {
  const fs::path d = fresh_dir();
  write(d / "bad.json", R"({"axes": {"motion.V": {"from": 0.01, "to": 0.02, "steps": -3}}})");
  Result r = run_sweep_exe(d, (d / "bad.json").string() + " --out " + (d / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("axes.motion.V.steps"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "o" / "results.csv"));
  r = run_sweep_exe(d, (d / "missing.json").string() + " --out " + (d / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("SPEC"), std::string::npos) << r.err;
  write(d / "ok.json", R"({"axes": {"motion.V": [0.02, 0.03]}})");
  r = run_sweep_exe(d, (d / "ok.json").string() + " --out " + (d / "o").string() + " --jobs 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--jobs"), std::string::npos) << r.err;
  r = run_sweep_exe(d, (d / "ok.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

TEST(SweepSpec, CasesAreTheProductFirstAxisSlowest) {
  const SweepSpec spec = sweep_spec_from_json_text(R"({
    "set": {"punch.tan_theta": 0.2},
    "axes": {"material.kappa": [0.2, 0.3],
             "motion.V": {"from": 0.01, "to": 0.04, "steps": 3, "scale": "log"},
             "contact": ["smooth", "adhesive"]}})");
  ASSERT_EQ(spec.case_count(), 12);
  EXPECT_EQ(sweep_columns(spec)[1], "material.kappa");
  EXPECT_EQ(sweep_columns(spec)[2], "motion.V");
  EXPECT_EQ(sweep_columns(spec)[3], "contact");
  const SweepCase c = sweep_case(spec, 9); // kappa index 1, V index 1, contact index 1
  EXPECT_EQ(c.refusal, "");
  EXPECT_DOUBLE_EQ(c.scene.material.kappa, 0.3);
  EXPECT_NEAR(c.scene.motion.V, 0.02, 1e-15); // geometric middle of 0.01 and 0.04
  EXPECT_EQ(c.scene.contact, ContactKind::Adhesive);
  EXPECT_DOUBLE_EQ(c.scene.punch.tan_theta, 0.2);
  EXPECT_DOUBLE_EQ(sweep_case(spec, 4).scene.motion.V, 0.04); // end point exactly
}

TEST(SweepSpec, CaseOutsideTheRangesIsRefusedNotFatal) {
  const SweepSpec spec = sweep_spec_from_json_text(R"({"axes": {"material.kappa": [0.3, 0.7]}})");
  EXPECT_EQ(sweep_case(spec, 0).refusal, "");
  EXPECT_NE(sweep_case(spec, 1).refusal.find("material.kappa"), std::string::npos);
}

TEST(SweepTable, TornLastLineIsDropped) {
  const fs::path d = fresh_dir();
  const SweepSpec spec = sweep_spec_from_json_text(R"({"axes": {"motion.V": [0.01, 0.02, 0.03]}})");
  SweepRow a;
  a.case_index = 2;
  a.values = {"0.03"};
  a.contact_speed = 0.25;
  a.status = "ok";
  a.message = "a, \"quoted\" message";
  SweepRow b = a;
  b.case_index = 0;
  b.values = {"0.01"};
  b.message = "";
  write_sweep_csv((d / "t.csv").string(), sweep_columns(spec), {a, b});
  const std::string full = sweep_csv_line(b);
  { std::ofstream(d / "t.csv", std::ios::app) << full.substr(0, full.size() / 2); }
  bool torn = false;
  const auto rows = read_sweep_csv((d / "t.csv").string(), sweep_columns(spec), &torn);
  EXPECT_TRUE(torn);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].case_index, 0); // sorted by case
  EXPECT_EQ(rows[1].message, a.message);
  EXPECT_DOUBLE_EQ(*rows[1].contact_speed, 0.25);
  EXPECT_FALSE(rows[1].contact_speed_reference.has_value());
}

TEST(Accuracy, RuleFollowsTheGeometricEdgeNotTheAnswer) {
  Scene s = scene_from_preset("fig2");
  s.material.kappa = 0.22;
  s.punch.tan_theta = 0.13;
  s.motion.V = 0.04;
  const ResolutionPlan p = plan_resolution(s, 1e-3);
  EXPECT_EQ(p.regime, "sub-Rayleigh"); // V < V_R
  EXPECT_LT(s.motion.V, analytic::wedge_speed_limit(0.22, 0.13));
  EXPECT_NEAR(p.x0_end, 0.04 / 0.13, 1e-12);
  EXPECT_NEAR(p.dx, p.x0_end / 100, 1e-12);
  EXPECT_EQ(p.far, FarBoundary::Fixed);
  // No reflection returns to the contact region before t_end.
  EXPECT_GT(2 * p.depth, s.time.t_end);
  EXPECT_GT(2 * p.width - p.x0_end, s.time.t_end);
  EXPECT_NO_THROW(validate(apply_resolution(s, p)));
  s.motion.V = 0.2;
  EXPECT_EQ(plan_resolution(s, 1e-3).regime, "supersonic");
  s.motion.V = 0.09;
  EXPECT_EQ(plan_resolution(s, 1e-3).regime, "transonic");
  EXPECT_NEAR(plan_resolution(s, 1e-2).dx, (0.09 / 0.13) / 25, 1e-12); // at least 25 cells
  // Near the regime boundaries the rule says the target is not expected to hold.
  EXPECT_NE(plan_resolution(s, 1e-3).caveat.find("no reference"), std::string::npos); // transonic
  s.motion.V = 0.04;
  EXPECT_EQ(plan_resolution(s, 1e-3).caveat, "");
  s.motion.V = 0.95 * analytic::wedge_speed_limit(0.22, 0.13);
  EXPECT_NE(plan_resolution(s, 1e-3).caveat.find("below V_R"), std::string::npos);
  s.motion.V = 1.01 * 0.13;
  EXPECT_NE(plan_resolution(s, 1e-3).caveat.find("above c1 tan(theta)"), std::string::npos);
  EXPECT_THROW(plan_resolution(s, 0.0), InputError);
  EXPECT_THROW(plan_resolution(s, 0.2), InputError);
}

namespace {

/// kappa and tan(theta) no other test or calibration uses.
constexpr double kKappa = 0.27, kTan = 0.15;

const char* kTenCaseSpec = R"({"name": "wedge-V-k027",
  "base": {"preset": "fig2"},
  "set": {"material.kappa": 0.27, "punch.tan_theta": 0.15, "output.snapshot_interval": 0},
  "axes": {"motion.V": [0.033, 0.045, 0.055, 0.063, 0.09, 0.12, 0.135, 0.165, 0.195, 0.24]},
  "accuracy": 0.001})";

std::vector<double> read_h5_doubles(const fs::path& file, const std::string& name) {
  std::vector<double> v;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return v;
  const hid_t ds = H5Dopen2(f, ("/results/" + name).c_str(), H5P_DEFAULT);
  if (ds >= 0) {
    const hid_t sp = H5Dget_space(ds);
    v.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp)));
    H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(sp);
    H5Dclose(ds);
  }
  H5Fclose(f);
  return v;
}

} // namespace

TEST(SweepRun, TenCaseWedgeSweepAtAccuracy1e3MatchesTheReferences) {
  const fs::path d = fresh_dir();
  write(d / "spec.json", kTenCaseSpec);
  const Result r =
      run_sweep_exe(d, (d / "spec.json").string() + " --out " + (d / "out").string() + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("10/10 cases done"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("eta"), std::string::npos) << r.err;
  const SweepSpec spec = sweep_spec_from_json_text(kTenCaseSpec);
  const auto rows = read_sweep_csv((d / "out" / "results.csv").string(), sweep_columns(spec));
  ASSERT_EQ(rows.size(), 10u);
  const double VR = analytic::wedge_speed_limit(kKappa, kTan);
  std::set<std::string> regimes;
  int transonic_rows = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& row = rows[k];
    EXPECT_EQ(row.case_index, static_cast<long>(k));
    ASSERT_EQ(row.status, "ok") << row.message;
    const double V = std::stod(row.values[0]);
    ASSERT_TRUE(row.contact_speed);
    const double alpha = *row.contact_speed;
    if (V < VR) {
      const double ref = *analytic::wedge_alpha(kKappa, kTan, V);
      EXPECT_EQ(row.regime, "sub-Rayleigh") << V;
      EXPECT_NEAR(alpha, ref, 1e-3 * ref) << "V = " << V;
      EXPECT_NEAR(*row.contact_speed_reference, ref, 1e-9);
      EXPECT_NEAR(*row.contact_speed_error, (alpha - ref) / ref, 1e-8);
    } else if (V >= kTan) {
      EXPECT_EQ(row.regime, "supersonic") << V;
      EXPECT_NEAR(alpha, V / kTan, 1e-4 * V / kTan) << "V = " << V;
    } else {
      // No closed form: the independent bounds. Above V_R relation (19) has
      // no root below cR, so alpha >= cR; the surface ahead of the edge is
      // lifted towards the punch, alpha > alpha0 = V / tan(theta); below
      // c1 tan(theta) the edge is not supersonic, alpha < c1.
      EXPECT_EQ(row.regime, "transonic") << V;
      EXPECT_FALSE(row.contact_speed_reference.has_value());
      EXPECT_FALSE(row.contact_speed_error.has_value());
      EXPECT_GT(alpha, V / kTan) << "V = " << V;
      EXPECT_GT(alpha, analytic::rayleigh_speed(kKappa)) << "V = " << V;
      EXPECT_LT(alpha, 1.0) << "V = " << V;
      ++transonic_rows;
    }
    regimes.insert(row.regime);
  }
  EXPECT_EQ(regimes.size(), 3u);
  EXPECT_GT(transonic_rows, 0);
  // The HDF5 copy holds the same table.
  const auto h5 = read_h5_doubles(d / "out" / "results.h5", "contact_speed");
  ASSERT_EQ(h5.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k)
    EXPECT_NEAR(h5[k], *rows[k].contact_speed, 1e-9 * h5[k]);
  EXPECT_EQ(read_h5_doubles(d / "out" / "results.h5", "motion.V").size(), rows.size());
  // A second run into the same directory without --resume is refused.
  EXPECT_EQ(run_sweep_exe(d, (d / "spec.json").string() + " --out " + (d / "out").string()).code, 2);
}

TEST(SweepRun, RefusedCaseIsARowAndTheExitCodeIsOne) {
  const fs::path d = fresh_dir();
  write(d / "spec.json", R"({"set": {"output.snapshot_interval": 0, "grid.dx": 0.03},
                             "axes": {"material.kappa": [0.3, 0.75]}})");
  const Result r =
      run_sweep_exe(d, (d / "spec.json").string() + " --out " + (d / "out").string() + " --quiet");
  EXPECT_EQ(r.code, 1) << r.err;
  const SweepSpec spec = sweep_spec_from_file((d / "spec.json").string());
  const auto rows = read_sweep_csv((d / "out" / "results.csv").string(), sweep_columns(spec));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].status, "ok");
  EXPECT_EQ(rows[1].status, "refused");
  EXPECT_NE(rows[1].message.find("material.kappa"), std::string::npos) << rows[1].message;
  // A --resume with another SPEC into this directory is refused.
  write(d / "other.json", R"({"axes": {"material.kappa": [0.2, 0.25]}})");
  const Result o =
      run_sweep_exe(d, (d / "other.json").string() + " --out " + (d / "out").string() + " --resume");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.err.find("different sweep"), std::string::npos) << o.err;
}

TEST(SweepRun, KillNineThenResumeCompletesWithoutDuplicatesOrRecomputation) {
  const fs::path d = fresh_dir();
  // 12 cases of roughly 0.1-0.3 s each, one at a time.
  write(d / "spec.json", R"({"set": {"output.snapshot_interval": 0, "material.kappa": 0.27,
                                      "punch.tan_theta": 0.15},
                             "axes": {"motion.V": {"from": 0.04, "to": 0.06, "steps": 12}},
                             "accuracy": 0.002})");
  const fs::path out = d / "out";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string spec = (d / "spec.json").string(), dir = out.string();
    ::execl(INDENTLAB_SWEEP_EXE, INDENTLAB_SWEEP_EXE, spec.c_str(), "--out", dir.c_str(), "--jobs", "1",
            "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it once a few rows are in the table.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::size_t rows_seen = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    rows_seen = lines_of(slurp(out / "results.csv")).size();
    if (rows_seen >= 4) break; // header + 3 rows
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed";
  ASSERT_GE(rows_seen, 4u);

  const SweepSpec spec = sweep_spec_from_file((d / "spec.json").string());
  const auto before = read_sweep_csv((out / "results.csv").string(), sweep_columns(spec));
  ASSERT_LT(before.size(), 12u);
  std::map<long, std::string> finished;
  for (const auto& r : before) {
    EXPECT_EQ(r.status, "ok");
    finished[r.case_index] = sweep_csv_line(r);
  }
  // A torn line as a crash of the machine could leave it is dropped on resume.
  { std::ofstream(out / "results.csv", std::ios::app) << "11,0.06,0.3"; }
  // What a kill inside a write leaves in the folder: the resume
  // removes it; a symbolic link of such a name (and what it points to) and
  // other names are left alone.
  const std::vector<std::string> strays{"regime_map.png.partial", "regime_map.svg.partial",
                                        "results.h5.partial", "results.csv.new.12345"};
  for (const auto& name : strays)
    write(out / name, "half written");
  write(d / "elsewhere", "not the sweep's");
  fs::create_symlink(d / "elsewhere", out / "link.partial");
  write(out / "notes.partial.txt", "the user's");

  const Result r = run_sweep_exe(d, (d / "spec.json").string() + " --out " + out.string() + " --resume");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("from before"), std::string::npos) << r.err;
  for (const auto& name : strays)
    EXPECT_FALSE(fs::exists(fs::symlink_status(out / name))) << name << " left by the killed run";
  EXPECT_TRUE(fs::is_symlink(out / "link.partial"));
  EXPECT_EQ(slurp(d / "elsewhere"), "not the sweep's");
  EXPECT_EQ(slurp(out / "notes.partial.txt"), "the user's");
  const auto after = read_sweep_csv((out / "results.csv").string(), sweep_columns(spec));
  ASSERT_EQ(after.size(), 12u);
  std::set<long> seen;
  for (const auto& row : after) {
    EXPECT_TRUE(seen.insert(row.case_index).second) << "duplicate row for case " << row.case_index;
    EXPECT_EQ(row.status, "ok");
    // Rows finished before the kill are kept byte for byte (same wall_seconds).
    if (finished.count(row.case_index)) {
      EXPECT_EQ(sweep_csv_line(row), finished[row.case_index]);
    }
  }
  // started.log: every case started at least once, and a case finished before
  // the kill was never started again.
  std::map<long, int> starts;
  for (const auto& l : lines_of(slurp(out / "started.log")))
    ++starts[std::stol(l.substr(5))];
  for (long k = 0; k < 12; ++k) {
    EXPECT_GE(starts[k], 1) << k;
    if (finished.count(k)) {
      EXPECT_EQ(starts[k], 1) << "case " << k << " was recomputed";
    }
  }
}

TEST(Accuracy, BatchAccuracyOptionUsesTheRule) {
  const fs::path d = fresh_dir();
  const std::string base =
      std::string(INDENTLAB_BATCH_EXE) +
      " --preset fig2 --set material.kappa=0.27 --set punch.tan_theta=0.15 --set motion.V=0.05"
      " --set output.snapshot_interval=0 --quiet";
  int status = std::system((base + " --accuracy 0.001 --summary " + (d / "s.json").string()).c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const auto j = nlohmann::json::parse(slurp(d / "s.json"));
  EXPECT_NEAR(j["dx"].get<double>(), (0.05 / 0.15) / 100, 1e-12);
  const double ref = *analytic::wedge_alpha(kKappa, kTan, 0.05);
  EXPECT_NEAR(j["contact_speed"].get<double>(), ref, 1e-3 * ref);
  status = std::system((base + " --accuracy 0.5 2> " + (d / "err").string()).c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2);
  EXPECT_EQ(slurp(d / "err").find("indentlab-batch: --accuracy"), 0u) << slurp(d / "err");
}

TEST(SweepPresets, EveryPresetParsesAndEveryCaseIsValid) {
  const fs::path dir = fs::path(INDENTLAB_SCENES_DIR).parent_path() / "sweeps";
  int count = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    ++count;
    const SweepSpec spec = sweep_spec_from_file(e.path().string());
    ASSERT_TRUE(spec.accuracy.has_value()) << e.path();
    for (long k = 0; k < spec.case_count(); ++k)
      EXPECT_EQ(sweep_case(spec, k).refusal, "") << e.path() << " " << k;
  }
  EXPECT_GE(count, 3);
}

TEST(SweepSpec, RefusesAxesThatCannotVary) {
  // A key the base scene does not read: fig6 presses at constant
  // acceleration, so motion.V changes nothing (scene.hpp, unread_key_reason).
  std::string e = error_of(R"({"base": {"preset": "fig6"}, "axes": {"motion.V": [0.01, 0.2]}})");
  EXPECT_EQ(e.substr(0, e.find('|')), "axes.motion.V") << e;
  EXPECT_NE(e.find("does not read"), std::string::npos) << e;
  EXPECT_NE(e.find("motion.kind = acceleration (it reads motion.a)"), std::string::npos) << e;
  e = error_of(R"({"axes": {"punch.b": [0.2, 0.4]}})"); // fig2's wedge reads tan_theta
  EXPECT_EQ(e.substr(0, e.find('|')), "axes.punch.b") << e;
  EXPECT_NE(e.find("punch.shape = wedge (it reads punch.tan_theta)"), std::string::npos) << e;
  e = error_of(R"({"base": {"preset": "impact_wedge"}, "axes": {"boundary.layer_cells": [20, 40]}})");
  EXPECT_EQ(e.substr(0, e.find('|')), "axes.boundary.layer_cells") << e;
  // Read in some cases: another axis chooses a kind that reads it.
  EXPECT_EQ(error_of(R"({"base": {"preset": "fig6"}, "axes": {"motion.kind": ["velocity", "acceleration"],
      "motion.V": [0.01, 0.2]}})"),
            "(accepted)");
  EXPECT_EQ(error_of(R"({"base": {"preset": "fig6"}, "axes": {"motion.a": [0.04, 0.08]}})"), "(accepted)");
  // One value, as a list, a range of one step, or a range from = to.
  for (const char* spec : {R"({"axes": {"motion.V": [0.02]}})", R"({"axes": {"motion.V": [0.02, 0.02]}})",
                           R"({"axes": {"motion.V": {"from": 0.02, "to": 0.02, "steps": 1}}})",
                           R"({"axes": {"motion.V": {"from": 0.02, "to": 0.02, "steps": 4}}})"}) {
    e = error_of(spec);
    EXPECT_EQ(e.substr(0, e.find('|')), "axes.motion.V") << spec << " -> " << e;
    EXPECT_NE(e.find("has one value (0.02)"), std::string::npos) << e;
  }
}

TEST(SweepSpec, BinaryRefusesAnUnreadKeyBeforeAnyCase) {
  // The same message from indentlab-sweep, exit code 2, before any case ran.
  const fs::path d = fresh_dir();
  write(d / "v.json",
        R"({"base": {"preset": "fig6"}, "axes": {"motion.V": {"from": 0.01, "to": 0.2, "steps": 6}}})");
  Result r = run_sweep_exe(d, (d / "v.json").string() + " --out " + (d / "o").string());
  EXPECT_EQ(r.code, 2);
  ASSERT_EQ(lines_of(r.err).size(), 1u) << r.err;
  const std::string want = error_of(R"({"base": {"preset": "fig6"}, "axes": {"motion.V": [0.01, 0.2]}})");
  EXPECT_NE(r.err.find(want.substr(want.find('|') + 1)), std::string::npos) << r.err << "\nwant " << want;
  EXPECT_FALSE(fs::exists(d / "o" / "results.csv"));
  write(d / "one.json", R"({"axes": {"motion.V": [0.02]}})");
  r = run_sweep_exe(d, (d / "one.json").string() + " --out " + (d / "o").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("axes.motion.V has one value (0.02)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "o" / "results.csv"));
}
