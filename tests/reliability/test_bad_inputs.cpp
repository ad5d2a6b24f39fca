// The table of bad inputs, each run through the real
// indentlab-batch binary as a child process: exit code 2, exactly one line
// on stderr naming the offending key (or path), nothing on stdout, no run
// file, partial file, sidecar or summary left behind, and no allocation
// attempted for grids that do not fit (the child runs under an address-space
// limit of 2 GiB outside sanitizer builds).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "child.hpp"
#include "indentlab/scene.hpp"

using namespace reliability;

namespace {

struct Case {
  std::string name;
  std::vector<std::string> args;   ///< "@SCENE" is replaced by the scene file, "@DIR" by the directory
  std::string file;                ///< scene file contents (written when args use @SCENE)
  std::vector<std::string> expect; ///< substrings of the message
};

std::string num17(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string preset_text(const std::string& name) {
  return slurp(fs::path(INDENTLAB_SCENES_DIR) / (name + ".json"));
}

std::vector<Case> bad_inputs() {
  std::vector<Case> c;
  auto set = [&](const std::string& name, std::vector<std::string> sets, std::vector<std::string> expect) {
    Case k{name, {}, "", std::move(expect)};
    for (auto& s : sets) {
      k.args.push_back("--set");
      k.args.push_back(s);
    }
    c.push_back(std::move(k));
  };
  auto file = [&](const std::string& name, const std::string& text, std::vector<std::string> expect) {
    c.push_back(Case{name, {"@SCENE"}, text, std::move(expect)});
  };

  // Wrong types.
  set("kappa_string", {"material.kappa=abc"}, {"material.kappa", "number"});
  set("dx_array", {"grid.dx=[0.02]"}, {"grid.dx", "number"});
  set("threads_fraction", {"scheme.threads=1.5"}, {"scheme.threads", "integer"});
  set("threads_too_large", {"scheme.threads=4294967296"}, {"scheme.threads"});
  set("active_region_number", {"scheme.active_region=1"}, {"scheme.active_region", "boolean"});
  set("shape_unknown", {"punch.shape=cube"}, {"punch.shape", "wedge"});
  set("contact_number", {"contact=3"}, {"contact"});
  set("fields_not_array", {"output.fields=u"}, {"output.fields", "array"});
  set("fields_unknown", {"output.fields=[\"pressure\"]"}, {"output.fields[0]", "sigma_yy"});
  set("fields_twice", {"output.fields=[\"u\",\"u\"]"}, {"output.fields[1]", "twice"});
  set("section_replaced_by_value", {"grid=5"}, {"grid", "object"});
  file("file_kappa_string", R"({"material": {"kappa": "0.3"}})", {"material.kappa", "number"});
  file("file_section_not_object", R"({"grid": [0.02, 0.5]})", {"grid", "object"});
  file("file_top_level_array", R"([1, 2, 3])", {"scene", "object"});
  file("file_table_pair_malformed", R"({"motion": {"kind": "table", "points": [[0, 0], [1]]}})",
       {"motion.points[1]", "pair"});
  file("file_table_pair_string", R"({"punch": {"shape": "profile", "points": [[0, 0], ["a", 1]]}})",
       {"punch.points[1]"});
  file("file_name_number", R"({"name": 7})", {"name", "string"});
  file("file_duplicate_key", R"({"grid": {"dx": 0.02, "dx": 0.01}})", {"grid.dx", "duplicate"});

  // Missing keys and values.
  set("set_without_value", {"grid.dx"}, {"--set", "key=value"});
  set("set_empty_key", {"=0.1"}, {"--set", "empty key"});
  set("set_empty_component", {"grid..dx=0.1"}, {"grid..dx", "empty component"});
  c.push_back(Case{"option_without_value", {"--preset"}, "", {"--preset", "needs a value"}});
  c.push_back(Case{"output_without_value", {"--output"}, "", {"--output", "needs a value"}});
  set("profile_without_points", {"punch.shape=profile"}, {"punch.points", "at least 2 points"});
  set("table_without_points", {"motion.kind=table"}, {"motion.points", "at least 2 points"});

  // Unknown keys and options.
  set("unknown_section", {"materials.kappa=0.3"}, {"materials", "allowed"});
  set("unknown_key", {"grid.dxx=0.01"}, {"grid.dxx", "allowed"});
  set("value_is_not_section", {"grid.dx.x=1"}, {"grid.dx.x", "not a section"});
  file("file_unknown_top", R"({"materials": {"kappa": 0.3}})", {"materials", "allowed"});
  file("file_unknown_nested", R"({"punch": {"tan_thetaa": 0.1}})", {"punch.tan_thetaa", "allowed"});
  file("file_key_with_newline", "{\"grid\": {\"d\\nx\": 0.1}}", {"grid.d\\x0ax", "allowed"});
  c.push_back(Case{"unknown_option", {"--frobnicate"}, "", {"--frobnicate", "unknown option"}});
  c.push_back(Case{"two_scene_files", {"@SCENE", "@SCENE"}, "{}", {"more than one scene file"}});
  c.push_back(Case{"preset_and_file", {"@SCENE", "--preset", "fig3"}, "{}", {"--preset", "not both"}});
  c.push_back(Case{"unknown_preset", {"--preset", "fig99"}, "", {"preset", "fig99", "fig2"}});

  // NaN and infinities (JSON has no NaN: 1e999 reads as infinity, NaN is a syntax error).
  set("dx_inf", {"grid.dx=1e999"}, {"grid.dx", "number"});
  set("kappa_minus_inf", {"material.kappa=-1e999"}, {"material.kappa", "number"});
  set("V_nan_text", {"motion.V=nan"}, {"motion.V", "number"});
  file("file_nan_literal", R"({"material": {"kappa": NaN}})", {"scene", "not valid JSON"});
  file("file_inf_in_table", R"({"motion": {"kind": "table", "points": [[0, 0], [1e999, 1]]}})",
       {"motion.points", "overflow"});
  file("file_t_end_inf", R"({"time": {"t_end": 1e400}})", {"time.t_end", "overflow"});

  // Negative and zero sizes.
  set("dx_zero", {"grid.dx=0"}, {"grid.dx", "allowed range"});
  set("dx_negative", {"grid.dx=-0.02"}, {"grid.dx", "allowed range"});
  set("width_zero", {"grid.width=0"}, {"grid.width", "allowed range"});
  set("depth_negative", {"grid.depth=-2"}, {"grid.depth", "allowed range"});
  set("width_below_four_cells", {"grid.dx=0.02", "grid.width=0.07"}, {"grid.width", "4 grid.dx"});
  set("t_end_zero", {"time.t_end=0"}, {"time.t_end", "allowed range"});
  set("t_end_negative", {"time.t_end=-1"}, {"time.t_end", "allowed range"});
  set("courant_zero", {"grid.courant=0"}, {"grid.courant", "allowed range"});
  set("courant_negative", {"grid.courant=-0.5"}, {"grid.courant", "allowed range"});
  set("layer_zero", {"boundary.layer_cells=0"}, {"boundary.layer_cells", "allowed range"});
  set("layer_too_thick", {"grid.dx=0.02", "boundary.layer_cells=60"}, {"boundary.layer_cells", "thinner"});
  set("surface_every_zero", {"output.surface_every=0"}, {"output.surface_every", ">= 1"});
  set("snapshot_interval_negative", {"output.snapshot_interval=-0.1"}, {"output.snapshot_interval", ">= 0"});
  set("threads_negative", {"scheme.threads=-1"}, {"scheme.threads", "allowed range"});
  set("tan_theta_zero", {"punch.tan_theta=0"}, {"punch.tan_theta", "allowed range"});
  set("b_negative", {"punch.shape=parabola", "punch.b=-0.4"}, {"punch.b", "allowed range"});
  set("power_k_zero", {"punch.shape=power", "punch.k=0"}, {"punch.k", "k > 0"});
  set("power_n_below_one", {"punch.shape=power", "punch.n=0.5"}, {"punch.n", "allowed range"});
  set("V_zero", {"motion.V=0"}, {"motion.V", "allowed range"});
  set("a_negative", {"motion.kind=acceleration", "motion.a=-0.08"}, {"motion.a", "allowed range"});

  // kappa at and beyond its bounds (0 < kappa <= 1/2).
  set("kappa_zero", {"material.kappa=0"}, {"material.kappa", "(0, 0.5]"});
  set("kappa_negative", {"material.kappa=-0.1"}, {"material.kappa", "(0, 0.5]"});
  set("kappa_just_over_half", {"material.kappa=0.5000000001"}, {"material.kappa", "(0, 0.5]"});
  set("kappa_thermodynamic", {"material.kappa=0.75"}, {"material.kappa", "(0, 0.5]"});
  set("kappa_one", {"material.kappa=1"}, {"material.kappa", "(0, 0.5]"});

  // A Courant number just over the bound (7) (paper) and over the sbp bound.
  for (auto scheme : {indentlab::SurfaceScheme::Paper, indentlab::SurfaceScheme::Sbp})
    for (double kappa : {0.05, 0.3, 0.5}) {
      indentlab::Scene s;
      s.scheme.surface = scheme;
      s.material.kappa = kappa;
      const double over = s.courant_limit() * (1.0 + 1e-9);
      set(std::string("courant_just_over_") + indentlab::to_string(scheme) + "_" + num17(kappa),
          {std::string("scheme.surface=") + indentlab::to_string(scheme), "material.kappa=" + num17(kappa),
           "grid.courant=" + num17(over)},
          {"grid.courant", "stability bound"});
    }

  // Grids that need more memory than the machine has, or than the solver supports.
  {
    // Between half the machine's memory and the solver's grid-point limit
    // (2^28 points, 12 GiB in double) when the machine has less than 24 GiB;
    // else the grid-point limit applies first and the next case covers it.
    const double phys =
        static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
    const double max_points = 2147483648.0 / 8.0, bytes_per_point = 6 * 8.0;
    if (0.5 * phys < 0.98 * max_points * bytes_per_point) {
      const double points = 0.5 * (0.5 * phys / bytes_per_point + 0.98 * max_points);
      const double side = (std::floor(std::sqrt(points)) - 1.0) * 0.001;
      set("grid_more_than_memory",
          {"grid.dx=0.001", "grid.width=" + num17(side), "grid.depth=" + num17(side)},
          {"grid.dx", "GiB", "this machine's"});
    }
  }
  set("grid_more_than_supported", {"grid.dx=0.0001", "grid.width=10000", "grid.depth=10000"},
      {"grid.dx", "GiB", "grid points"});
  set("too_many_steps",
      {"grid.dx=0.0001", "grid.width=0.1", "grid.depth=0.1", "boundary.far=fixed", "time.t_end=10000"},
      {"time.t_end", "time steps"});

  // Empty and non-monotone profile and motion tables.
  set("profile_empty", {"punch.shape=profile", "punch.points=[]"}, {"punch.points", "0 points"});
  set("profile_one_point", {"punch.shape=profile", "punch.points=[[0,0]]"}, {"punch.points", "1 points"});
  set("profile_not_at_origin", {"punch.shape=profile", "punch.points=[[0,0.1],[1,0.2]]"},
      {"punch.points[0]", "[0, 0]"});
  set("profile_x_not_increasing", {"punch.shape=profile", "punch.points=[[0,0],[0.5,0.1],[0.4,0.2]]"},
      {"punch.points[2]", "increase strictly"});
  set("profile_x_repeated", {"punch.shape=profile", "punch.points=[[0,0],[0.5,0.1],[0.5,0.2]]"},
      {"punch.points[2]", "increase strictly"});
  set("profile_h_decreasing", {"punch.shape=profile", "punch.points=[[0,0],[0.5,0.1],[1,0.05]]"},
      {"punch.points[2]", "must not decrease"});
  set("motion_empty", {"motion.kind=table", "motion.points=[]"}, {"motion.points", "0 points"});
  set("motion_t_not_increasing", {"motion.kind=table", "motion.points=[[0,0],[1,0.1],[0.5,0.2],[2,0.3]]"},
      {"motion.points[2]", "increase strictly"});
  set("motion_p_table_not_starting_at_zero",
      {"motion.kind=table", "motion.points=[[0,0.01],[0.5,0.1],[2,0.05]]"},
      {"motion.points[0]", "must start at [0, 0]"});
  set("motion_ends_before_t_end", {"motion.kind=table", "motion.points=[[0,0],[0.5,0.1]]"},
      {"motion.points", "before time.t_end"});

  // Truncated, empty, binary and non-UTF-8 files.
  const std::string fig2 = preset_text("fig2");
  file("file_truncated_half", fig2.substr(0, fig2.size() / 2), {"scene", "not valid JSON"});
  file("file_truncated_one_byte", fig2.substr(0, fig2.size() - 2), {"scene", "not valid JSON"});
  file("file_empty", "", {"scene", "not valid JSON"});
  file("file_binary", std::string("\x89HDF\r\n\x1a\n\0\0\0\0", 12), {"scene", "not valid JSON"});
  file("file_latin1_string", "{\"name\": \"caf\xe9\"}", {"scene", "not valid JSON"});
  file("file_invalid_utf8_key", "{\"gr\xff\xfeid\": {}}", {"scene", "not valid JSON"});
  file("file_utf16", std::string("\xff\xfe{\0}\0", 6), {"scene", "not valid JSON"});
  file("file_trailing_garbage", "{} x", {"scene", "not valid JSON"});
  set("set_value_latin1", {"name=caf\xe9"}, {"name", "UTF-8"});
  set("set_key_latin1", {"gr\xe9id.dx=0.1"}, {"gr\\xe9id", "allowed"});
  c.push_back(Case{"scene_file_missing", {"@DIR/nosuch.json"}, "", {"scene", "nosuch.json", "No such file"}});
  c.push_back(Case{"scene_file_is_directory", {"@DIR"}, "", {"scene"}});

  // An output path that cannot be written.
  c.push_back(Case{"output_dir_missing", {"--output", "@DIR/no/such/dir/run.h5"}, "", {"@DIR/no/such/dir"}});
  c.push_back(Case{
      "output_under_a_file", {"--output", "@DIR/scene.json/run.h5", "@SCENE"}, "{}", {"@DIR/scene.json"}});
  c.push_back(Case{"output_is_directory", {"--output", "@DIR/adir"}, "", {"@DIR/adir", "directory"}});
  c.push_back(Case{"output_in_proc", {"--output", "/proc/version/run.h5"}, "", {"/proc/version"}});
  c.push_back(Case{"output_empty", {"--output", ""}, "", {"--output", "non-empty"}});
  c.push_back(Case{"summary_dir_missing",
                   {"--summary", "@DIR/no/such/dir/summary.json"},
                   "",
                   {"@DIR/no/such/dir", "--summary"}});
  c.push_back(Case{"summary_is_directory", {"--summary", "@DIR/adir"}, "", {"@DIR/adir", "--summary"}});
  return c;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

} // namespace

TEST(BadInput, EveryCaseExitsTwoWithOneLineNamingTheKeyAndLeavesNoFile) {
  const auto cases = bad_inputs();
  int tried = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path dir = fresh_dir("_" + c.name);
    fs::create_directories(dir / "adir");
    const fs::path scene = dir / "scene.json";
    bool uses_scene = false;
    std::vector<std::string> args;
    for (const auto& a : c.args) {
      uses_scene = uses_scene || a.find("@SCENE") != std::string::npos;
      args.push_back(replace_all(replace_all(a, "@SCENE", scene.string()), "@DIR", dir.string()));
    }
    if (uses_scene) {
      std::ofstream(scene, std::ios::binary) << c.file;
    }
    const bool own_output = std::find(c.args.begin(), c.args.end(), "--output") != c.args.end();
    const bool own_summary = std::find(c.args.begin(), c.args.end(), "--summary") != c.args.end();
    // In front, so that the cases testing a missing last value stay last.
    if (!own_summary) args.insert(args.begin(), {"--summary", (dir / "summary.json").string()});
    if (!own_output) args.insert(args.begin(), {"--output", (dir / "run.h5").string()});

    Child child(args, dir, 2.0 * 1024 * 1024 * 1024);
    ASSERT_TRUE(child.wait(60)) << "timed out";
    ++tried;
    const std::string err = child.err();
    EXPECT_EQ(child.code(), 2) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.rfind("indentlab-batch: ", 0), 0u) << err;
    EXPECT_TRUE(child.out().empty()) << child.out();
    for (const auto& e : c.expect) {
      const std::string want = replace_all(e, "@DIR", dir.string());
      EXPECT_NE(err.find(want), std::string::npos) << "message lacks '" << want << "': " << err;
    }
    // Nothing written: only what the test created is left in the directory.
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      const std::string n = entry.path().filename().string();
      const bool ours = n == "out" || n == "err" || n == "adir" || (uses_scene && entry.path() == scene);
      EXPECT_TRUE(ours) << "left behind: " << entry.path();
    }
    EXPECT_TRUE(fs::is_empty(dir / "adir"));
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
  }
  std::printf("bad inputs tried: %d\n", tried);
  EXPECT_GE(tried, 100);
}

// The edges of the allowed ranges are accepted (the table above is not
// refusing everything): kappa = 1/2, the Courant number exactly at the bound.
TEST(BadInput, BoundsThemselvesAreAccepted) {
  for (auto scheme : {indentlab::SurfaceScheme::Paper, indentlab::SurfaceScheme::Sbp})
    for (double kappa : {0.05, 0.3, 0.5}) {
      indentlab::Scene s;
      s.scheme.surface = scheme;
      s.material.kappa = kappa;
      const fs::path dir = fresh_dir(std::string("_") + indentlab::to_string(scheme) + num17(kappa));
      Child child({"--set", std::string("scheme.surface=") + indentlab::to_string(scheme), "--set",
                   "material.kappa=" + num17(kappa), "--set", "grid.courant=" + num17(s.courant_limit()),
                   "--print-scene"},
                  dir);
      ASSERT_TRUE(child.wait(60));
      EXPECT_EQ(child.code(), 0) << child.err();
      fs::remove_all(dir);
    }
}
