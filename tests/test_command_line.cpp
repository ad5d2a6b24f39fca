// The command line indentlab-batch and indentlab share (app/scene_args.hpp):
// the scene (SCENE.json | --preset NAME, default fig2), --set KEY=VALUE, the
// value reader and their messages. The module itself, then both real
// executables on the same bad command lines: each must refuse them with
// exit 2 and the same one line after its own name.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "indentlab/error.hpp"
#include "indentlab/scene.hpp"
#include "scene_args.hpp"
#include "support/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace indentlab;

namespace {

/// The message of the InputError `f` throws ("" if none), and its key.
template <class F> std::string error_of(F&& f, std::string* key = nullptr) {
  try {
    f();
  } catch (const InputError& e) {
    if (key != nullptr) *key = e.key();
    return e.what();
  }
  return "";
}

struct Argv {
  explicit Argv(std::vector<std::string> a) : args(std::move(a)) {
    for (auto& s : args)
      ptrs.push_back(s.c_str());
  }
  std::vector<std::string> args;
  std::vector<const char*> ptrs;
  app::ArgReader reader() const { return {static_cast<int>(ptrs.size()), ptrs.data()}; }
};

/// Runs the parse loop of a main over `args`: scene options through the
/// module, "--field V" as a program's own option, anything else unknown.
app::SceneArgs parse(const std::vector<std::string>& args, std::vector<std::string>* own = nullptr) {
  const Argv a([&] {
    std::vector<std::string> v{"prog"};
    v.insert(v.end(), args.begin(), args.end());
    return v;
  }());
  const app::ArgReader r = a.reader();
  app::SceneArgs s;
  for (int k = 1; k < r.size(); ++k) {
    if (app::take_scene_arg(r, k, s)) continue;
    if (r[k] == "--field") {
      const std::string v = r.value(k, r[k]);
      if (own != nullptr) own->push_back(v);
    } else
      app::unknown_option(r[k]);
  }
  app::check_scene_args(s);
  return s;
}

} // namespace

TEST(CommandLine, SceneOptionsAreTakenInOrderAndOthersLeft) {
  std::vector<std::string> own;
  const app::SceneArgs s =
      parse({"--set", "grid.dx=0.05", "--field", "u", "--preset", "fig3", "--set", "grid.dx=0.04"}, &own);
  EXPECT_EQ(s.preset, "fig3");
  EXPECT_EQ(s.scene_file, "");
  EXPECT_EQ(s.sets, (std::vector<std::string>{"grid.dx=0.05", "grid.dx=0.04"}));
  EXPECT_EQ(own, std::vector<std::string>{"u"});
  // A positional argument is the scene file; a second one is refused.
  EXPECT_EQ(parse({"a.json", "--set", "x=1"}).scene_file, "a.json");
  std::string key;
  EXPECT_EQ(error_of([] { parse({"a.json", "b.json"}); }, &key), "b.json: more than one scene file given");
  EXPECT_EQ(key, "b.json");
  EXPECT_EQ(error_of(
                [] {
                  parse({"a.json", "--preset", "fig3"});
                },
                &key),
            "--preset: give either a scene file or --preset, not both");
  EXPECT_EQ(key, "--preset");
  EXPECT_EQ(error_of([] { parse({"--bogus"}); }, &key), "--bogus: unknown option; see --help");
  EXPECT_EQ(key, "--bogus");
  EXPECT_EQ(error_of([] { parse({"-"}); }), "-: unknown option; see --help");
}

TEST(CommandLine, ValuesMissingOrEmpty) {
  for (const char* opt : {"--set", "--field"}) {
    SCOPED_TRACE(opt);
    EXPECT_EQ(error_of([&] { parse({opt}); }), std::string(opt) + ": needs a value");
    // Both programs refuse an empty value (the visualiser used to pass it on:
    // `indentlab --preset ""` opened fig2).
    EXPECT_EQ(error_of([&] { parse({opt, ""}); }), std::string(opt) + ": needs a non-empty value");
  }
  // --preset names what it takes, from the solver's own list.
  const std::string names = app::join_names(preset_names());
  std::string key;
  EXPECT_EQ(error_of([] { parse({"--preset"}); }, &key), "--preset: needs a value (one of " + names + ")");
  EXPECT_EQ(key, "--preset");
  EXPECT_EQ(error_of(
                [] {
                  parse({"--preset", ""});
                },
                &key),
            "--preset: needs a non-empty value (one of " + names + ")");
  EXPECT_EQ(key, "--preset");
  EXPECT_NE(names.find("fig2, fig3"), std::string::npos) << names;
}

TEST(CommandLine, LoadSceneFileOrPresetOrFig2ThenEverySet) {
  // Checked against the solver's own entry points, not the module.
  EXPECT_EQ(scene_to_json_text(app::load_scene({})), scene_to_json_text(scene_from_preset("fig2")));
  EXPECT_EQ(scene_to_json_text(app::load_scene({"", "fig4", {}})),
            scene_to_json_text(scene_from_preset("fig4")));
  const std::string file = std::string(INDENTLAB_SCENES_DIR) + "/fig3.json";
  EXPECT_EQ(scene_to_json_text(app::load_scene({file, "", {}})), scene_to_json_text(scene_from_file(file)));
  const Scene s = app::load_scene({"", "fig3", {"grid.dx=0.05", "punch.tan_theta=0.2", "grid.dx=0.04"}});
  EXPECT_DOUBLE_EQ(s.grid.dx, 0.04);
  EXPECT_DOUBLE_EQ(s.punch.tan_theta, 0.2);
  // The first bad --set stops the load with the solver's message.
  std::string key;
  EXPECT_NE(error_of(
                [] {
                  app::load_scene({"", "fig2", {"grid.dx=0.05", "punch.tan_thet=0.2"}});
                },
                &key),
            "");
  EXPECT_EQ(key, "punch.tan_thet");
  EXPECT_NE(error_of([] { app::load_scene({"", "nosuch", {}}); }), "");
}

TEST(CommandLine, HelpLinesNameEveryPreset) {
  const std::string h = app::scene_options_help();
  EXPECT_EQ(std::count(h.begin(), h.end(), '\n'), 2);
  EXPECT_EQ(h.rfind("  SCENE.json ", 0), 0u);
  for (const auto& n : preset_names())
    EXPECT_NE(h.find(n), std::string::npos) << n;
  EXPECT_EQ(app::join_names({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(app::join_names({}), "");
}

#ifdef INDENTLAB_GUI_EXE
namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `exe args` with stdout and stderr to files (a shell: `args` may quote).
Result run(const std::string& exe, const std::string& args, const fs::path& dir) {
  const std::string cmd = "cd " + dir.string() + " && " + exe + " " + args + " > out 2> err < /dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out"), slurp(dir / "err")};
}

} // namespace

// Both programs on the shared part of their command lines: the same exit
// code (2) and the same one line after "indentlab-batch: " / "indentlab: ".
// The visualiser exits before it opens a window, so no display is needed.
TEST(CommandLine, BatchAndVisualiserRefuseTheSameWayWithTheSameMessage) {
  const indentlab::testing::ScratchDir scratch("indentlab_cli");
  const fs::path& dir = scratch.path();
  std::ofstream(dir / "s.json") << R"({"name": "s", "grid": {"dx": 0.05}})";
  std::ofstream(dir / "bad.json") << "{bad";
  const std::vector<std::string> cases = {"--bogus",
                                          "--preset",
                                          "--preset ''",
                                          "--set ''",
                                          "--preset nosuch",
                                          "--set grid.dx=5",
                                          "--set grid.dx",
                                          "--set grid.dx=0.05 --set grid.dx=abc",
                                          "s.json s.json",
                                          "s.json --preset fig3",
                                          "/nonexistent/scene.json"};
  for (const std::string& args : cases) {
    SCOPED_TRACE(args);
    const Result b = run(INDENTLAB_BATCH_EXE, args, dir), g = run(INDENTLAB_GUI_EXE, args, dir);
    EXPECT_EQ(b.code, 2) << b.err;
    EXPECT_EQ(g.code, 2) << g.err;
    ASSERT_EQ(b.err.rfind("indentlab-batch: ", 0), 0u) << b.err;
    ASSERT_EQ(g.err.rfind("indentlab: ", 0), 0u) << g.err;
    EXPECT_EQ(b.err.substr(17), g.err.substr(11));
    EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
    EXPECT_EQ(b.out, "");
    EXPECT_EQ(g.out, "");
  }
  // The visualiser's own options: each bad value refused with exit 2 and
  // one line naming the option and what it takes, before any window opens
  // (no display is needed). Before, an empty value was passed on (--preset
  // '' opened fig2, --field '' the default field, --screenshot '' and
  // --sweep '' were ignored), --steps took -1 and 5x, --size took
  // 300x300junk and 100000x100000, and --steps or --size without the option
  // they belong to were ignored.
  struct Bad {
    std::string args, message;
  };
  const std::string fields = app::join_names(field_names());
  // The step counts from the solver's own scene, not from the program.
  Scene scene = scene_from_preset("fig2");
  apply_set(scene, "grid.dx=0.02");
  Scene ref = scene;
  apply_set(ref, "grid.dx=0.016");
  const std::string steps = std::to_string(scene.steps()), ref_steps = std::to_string(ref.steps());
  ASSERT_NE(steps, ref_steps);
  const std::vector<Bad> gui_cases = {
      {"--field ''", "--field: needs a non-empty value (one of " + fields + ")"},
      {"--field nosuch", "--field: 'nosuch' is not a field; allowed: " + fields},
      {"--screenshot ''", "--screenshot: needs a non-empty value (a PNG file to write)"},
      {"--sweep ''", "--sweep: needs a non-empty value (a sweep directory or its SPEC file)"},
      {"--reference-set ''", "--reference-set: needs a non-empty value (KEY=VALUE)"},
      {"--screenshot s.png --steps", "--steps: needs a value (a whole number of steps, 0 or more)"},
      {"--screenshot s.png --steps -1", "--steps: '-1': give a whole number of steps, 0 or more"},
      {"--screenshot s.png --steps 5x", "--steps: '5x': give a whole number of steps, 0 or more"},
      {"--screenshot s.png --steps 99999999999",
       "--steps: '99999999999': give a whole number of steps, 0 or more"},
      {"--screenshot s.png --steps 1000000",
       "--steps: 1000000: allowed 0.." + steps + " (the scene's steps)"},
      {"--reference-set grid.dx=0.016 --steps 1000000",
       "--steps: 1000000: allowed 0.." + ref_steps + " (the reference's steps)"},
      {"--steps 10", "--steps: only with --screenshot FILE or --reference-set KEY=VALUE"},
      {"--screenshot s.png --size 0x0", "--size: '0x0': give WxH, 200 to 8192 pixels each (e.g. 1500x950)"},
      {"--screenshot s.png --size 300x300junk",
       "--size: '300x300junk': give WxH, 200 to 8192 pixels each (e.g. 1500x950)"},
      {"--screenshot s.png --size 100000x100000",
       "--size: '100000x100000': give WxH, 200 to 8192 pixels each (e.g. 1500x950)"},
      {"--size 640x480", "--size: only with --screenshot FILE"},
  };
  for (const Bad& c : gui_cases) {
    SCOPED_TRACE(c.args);
    const Result g = run(INDENTLAB_GUI_EXE, "--set grid.dx=0.02 " + c.args, dir);
    EXPECT_EQ(g.code, 2) << g.err;
    EXPECT_EQ(g.err, "indentlab: " + c.message + "\n");
    EXPECT_EQ(g.out, "");
  }
  EXPECT_FALSE(fs::exists(dir / "s.png"));
  // Both help texts hold the shared lines as the module writes them.
  for (const char* exe : {INDENTLAB_BATCH_EXE, INDENTLAB_GUI_EXE}) {
    const Result h = run(exe, "--help", dir);
    EXPECT_EQ(h.code, 0);
    std::string shared = "\n";
    shared += app::scene_options_help();
    shared += "  --set KEY=VALUE ";
    EXPECT_NE(h.out.find(shared), std::string::npos) << h.out;
  }
  // --painter-view as it is (docs/gui.md, Field view): under a software
  // renderer the section is painted by default, so the option is not "the
  // fallback" but "no OpenGL at all". Its help lines up to the next option.
  const std::string help = run(INDENTLAB_GUI_EXE, "--help", dir).out;
  const auto from = help.find("  --painter-view"), to = help.find("\n  --", from + 1);
  ASSERT_NE(from, std::string::npos) << help;
  const std::string painter = help.substr(from, to - from);
  EXPECT_EQ(painter.find("fallback"), std::string::npos) << painter;
  for (const char* said : {"no OpenGL", "anyway on a", "software renderer", "llvmpipe", "INDENTLAB_FIELD_GL"})
    EXPECT_NE(painter.find(said), std::string::npos) << said << " in:\n" << painter;
}
#endif
