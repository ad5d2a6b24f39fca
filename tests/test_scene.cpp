// Tests of the scene module: JSON reading/writing, presets, --set, validation.

#include "indentlab/scene.hpp"

#include "indentlab/error.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include "support/scratch_dir.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

using indentlab::InputError;
using indentlab::Scene;
using nlohmann::json;

namespace {

/// Runs f, which must throw InputError with key() == key and a what()
/// containing every string of `contains`.
void expect_input_error(const std::function<void()>& f, const std::string& key,
                        const std::vector<std::string>& contains, const std::string& label) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << label << ": " << e.what();
    // Messages are valid UTF-8 even when the input is not (dump() would throw).
    EXPECT_NO_THROW(static_cast<void>(json(std::string(e.what())).dump())) << label;
    for (const auto& c : contains)
      EXPECT_NE(std::string(e.what()).find(c), std::string::npos)
          << label << ": '" << e.what() << "' lacks '" << c << "'";
    return;
  } catch (const std::exception& e) {
    ADD_FAILURE() << label << ": threw a non-InputError: " << e.what();
    return;
  }
  ADD_FAILURE() << label << ": did not throw";
}

Scene valid_scene() {
  Scene s;
  s.name = "test";
  return s;
}

} // namespace

// ---------------------------------------------------------------------------
// Defaults, derived quantities, enums.

TEST(Scene, DefaultsAreValidFig2) {
  Scene s;
  EXPECT_NO_THROW(indentlab::validate(s));
  EXPECT_EQ(s.nx(), 101);
  EXPECT_EQ(s.ny(), 101);
  EXPECT_EQ(s.steps(), 100);
  EXPECT_DOUBLE_EQ(s.dt(), 0.01);
  EXPECT_NEAR(s.courant_limit(), 1.0 / std::sqrt(1.3), 1e-15);
  EXPECT_DOUBLE_EQ(s.memory_bytes(), 101.0 * 101.0 * 8.0 * 6.0);
  s.scheme.precision = indentlab::Precision::Float;
  EXPECT_DOUBLE_EQ(s.memory_bytes(), 101.0 * 101.0 * 4.0 * 6.0);
}

TEST(Scene, StepsRoundUpAndDtDoesNotExceedCourant) {
  Scene s;
  s.time.t_end = 1.003;
  EXPECT_EQ(s.steps(), 101);
  EXPECT_LE(s.dt() / s.grid.dx, s.grid.courant);
  s.time.t_end = 1.0;
  s.grid.dx = 0.03;
  s.grid.width = 2.0;
  EXPECT_EQ(s.nx(), 68); // round(66.67) + 1
}

TEST(Scene, EnumNames) {
  using namespace indentlab;
  EXPECT_STREQ(to_string(PunchShape::Wedge), "wedge");
  EXPECT_STREQ(to_string(PunchShape::Parabola), "parabola");
  EXPECT_STREQ(to_string(PunchShape::Profile), "profile");
  EXPECT_STREQ(to_string(PunchShape::Power), "power");
  EXPECT_STREQ(to_string(MotionKind::Velocity), "velocity");
  EXPECT_STREQ(to_string(MotionKind::Acceleration), "acceleration");
  EXPECT_STREQ(to_string(MotionKind::Table), "table");
  EXPECT_STREQ(to_string(ContactKind::Smooth), "smooth");
  EXPECT_STREQ(to_string(ContactKind::Adhesive), "adhesive");
  EXPECT_STREQ(to_string(SurfaceScheme::Sbp), "sbp");
  EXPECT_STREQ(to_string(SurfaceScheme::Paper), "paper");
  EXPECT_STREQ(to_string(Precision::Double), "double");
  EXPECT_STREQ(to_string(Precision::Float), "float");
  EXPECT_STREQ(to_string(FarBoundary::Fixed), "fixed");
  EXPECT_STREQ(to_string(FarBoundary::Absorbing), "absorbing");
}

TEST(Scene, FieldNames) {
  const std::vector<std::string> expected = {"u",        "v",         "speed",    "displacement",
                                             "div",      "curl",      "sigma_xx", "sigma_yy",
                                             "sigma_xy", "max_shear", "sigma_tt"};
  EXPECT_EQ(indentlab::field_names(), expected);
}

// ---------------------------------------------------------------------------
// JSON.

TEST(SceneJson, EmptyObjectGivesDefaults) {
  const Scene s = indentlab::scene_from_json_text("{}");
  EXPECT_EQ(indentlab::scene_to_json(s), indentlab::scene_to_json(Scene{}));
}

TEST(SceneJson, RoundTrip) {
  Scene s;
  s.material.kappa = 0.25;
  s.punch.shape = indentlab::PunchShape::Profile;
  s.punch.points = {{0.0, 0.0}, {0.5, 0.1}, {1.0, 0.4}};
  s.punch.k = 0.7;
  s.punch.n = 2.5;
  s.motion.kind = indentlab::MotionKind::Table;
  s.motion.points = {{0.0, 0.0}, {0.5, 0.01}, {2.0, 0.05}};
  s.contact = indentlab::ContactKind::Adhesive;
  s.grid = {0.01, 0.8, 3.0, 2.5};
  s.time.t_end = 1.5;
  s.scheme = {indentlab::SurfaceScheme::Paper, indentlab::Precision::Float, 4, false};
  s.boundary = {indentlab::FarBoundary::Fixed, 12};
  s.output.snapshot_interval = 0.05;
  s.output.fields = {"u", "max_shear"};
  s.output.surface_every = 3;
  s.name = "round trip \xc3\xa9";

  const json j = indentlab::scene_to_json(s);
  const Scene back = indentlab::scene_from_json(j);
  EXPECT_EQ(indentlab::scene_to_json(back), j);
  EXPECT_EQ(back.punch.points, s.punch.points);
  EXPECT_EQ(back.motion.points, s.motion.points);
  EXPECT_EQ(back.output.fields, s.output.fields);
  EXPECT_EQ(back.name, s.name);

  // Through text, at full precision.
  const Scene back2 = indentlab::scene_from_json_text(indentlab::scene_to_json_text(s));
  EXPECT_EQ(indentlab::scene_to_json(back2), j);
  EXPECT_EQ(indentlab::scene_from_json_text(indentlab::scene_to_json_text(s, -1)).grid.courant, 0.8);
}

TEST(SceneJson, EveryKeyIsSerialised) {
  const json j = indentlab::scene_to_json(Scene{});
  for (const char* k : {"geometry", "material", "punch", "motion", "contact", "grid", "time", "scheme",
                        "boundary", "output", "units", "receivers", "name", "lesson", "claims"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["punch"].size(), 7u);
  EXPECT_EQ(j["motion"].size(), 7u);
  EXPECT_EQ(j["grid"].size(), 4u);
  EXPECT_EQ(j["scheme"].size(), 4u);
  EXPECT_EQ(j["boundary"].size(), 2u);
  EXPECT_EQ(j["output"].size(), 4u);
  EXPECT_EQ(j["units"].size(), 2u);
}

TEST(SceneJson, KeysOfOtherShapesAreAccepted) {
  const Scene s = indentlab::scene_from_json_text(
      R"({"punch": {"shape": "wedge", "tan_theta": 0.2, "b": 3.0, "k": 1, "n": 2},
          "motion": {"kind": "velocity", "V": 0.05, "a": 1.0}})");
  EXPECT_EQ(s.punch.shape, indentlab::PunchShape::Wedge);
  EXPECT_DOUBLE_EQ(s.punch.tan_theta, 0.2);
  EXPECT_DOUBLE_EQ(s.punch.b, 3.0);
  EXPECT_DOUBLE_EQ(s.motion.a, 1.0);
  EXPECT_NO_THROW(indentlab::validate(s));
}

TEST(SceneJson, IntegralFloatAcceptedForIntegers) {
  const Scene s = indentlab::scene_from_json_text(R"({"scheme": {"threads": 4.0}})");
  EXPECT_EQ(s.scheme.threads, 4);
}

TEST(SceneJson, FileAndNameFromStem) {
  const indentlab::testing::ScratchDir dir("indentlab_test_scene");
  const auto path = dir / "my_case.json";
  {
    std::ofstream f(path);
    f << R"({"grid": {"dx": 0.04}})";
  }
  const Scene s = indentlab::scene_from_file(path.string());
  EXPECT_EQ(s.name, "my_case");
  EXPECT_DOUBLE_EQ(s.grid.dx, 0.04);
  {
    std::ofstream f(path);
    f << R"({"name": "explicit"})";
  }
  EXPECT_EQ(indentlab::scene_from_file(path.string()).name, "explicit");

  expect_input_error([&] { indentlab::scene_from_file((dir / "missing.json").string()); }, "scene",
                     {"cannot read", "missing.json", "No such file"}, "missing file");
  expect_input_error([&] { indentlab::scene_from_file(dir.string()); }, "scene", {"cannot read"},
                     "directory");
  {
    std::ofstream f(path);
    f << R"({"grid": {"dx": )";
  }
  expect_input_error([&] { indentlab::scene_from_file(path.string()); }, "scene",
                     {"my_case.json", "not valid JSON at byte"}, "truncated file");
}

// ---------------------------------------------------------------------------
// Presets.

TEST(ScenePresets, AllLoadAndValidate) {
  const std::vector<std::string> paper = {"fig2", "fig3", "fig4", "fig5", "fig5_smooth", "fig6", "fig7"};
  for (const auto& name : paper)
    EXPECT_NE(std::find(indentlab::preset_names().begin(), indentlab::preset_names().end(), name),
              indentlab::preset_names().end())
        << name;
  for (const auto& name : indentlab::preset_names()) {
    SCOPED_TRACE(name);
    Scene s;
    ASSERT_NO_THROW(s = indentlab::scene_from_preset(name));
    EXPECT_EQ(s.name, name);
    EXPECT_NO_THROW(indentlab::validate(s));
    // The paper's figures at the paper's resolution (docs/method.md section 4).
    if (std::find(paper.begin(), paper.end(), name) == paper.end()) continue;
    EXPECT_DOUBLE_EQ(s.grid.courant, 0.5);
    EXPECT_DOUBLE_EQ(s.time.t_end, 1.0);
    EXPECT_DOUBLE_EQ(s.grid.depth, 2.0);
    EXPECT_EQ(s.steps(), static_cast<int>(std::lround(1.0 / (0.5 * s.grid.dx))));
  }
  // Accuracy first: the coarsest grid reaching 0.1 % on the
  // preset's reference, never coarser than the paper's d/50 (docs/lessons.md).
  const std::vector<std::pair<std::string, double>> dx = {
      {"fig2", 0.01},         {"fig3", 0.02}, {"fig4", 0.02}, {"fig5", 0.008},
      {"fig5_smooth", 0.008}, {"fig6", 0.01}, {"fig7", 0.01}};
  for (const auto& [name, h] : dx)
    EXPECT_DOUBLE_EQ(indentlab::scene_from_preset(name).grid.dx, h) << name;
}

TEST(ScenePresets, ValuesOfSection4) {
  using namespace indentlab;
  const Scene f2 = scene_from_preset("fig2");
  EXPECT_EQ(f2.punch.shape, PunchShape::Wedge);
  EXPECT_DOUBLE_EQ(f2.punch.tan_theta, 0.1);
  EXPECT_EQ(f2.motion.kind, MotionKind::Velocity);
  EXPECT_DOUBLE_EQ(f2.motion.V, 0.0273861);
  EXPECT_DOUBLE_EQ(f2.material.kappa, 0.3);
  EXPECT_EQ(f2.contact, ContactKind::Smooth);
  EXPECT_DOUBLE_EQ(f2.grid.width, 2.0);

  EXPECT_DOUBLE_EQ(scene_from_preset("fig3").motion.V, 0.0712);
  const Scene f4 = scene_from_preset("fig4");
  EXPECT_DOUBLE_EQ(f4.motion.V, 0.12);
  EXPECT_DOUBLE_EQ(f4.grid.width, 2.5);

  const Scene f5 = scene_from_preset("fig5");
  EXPECT_DOUBLE_EQ(f5.material.kappa, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(f5.motion.V, 0.0346410);
  EXPECT_EQ(f5.contact, ContactKind::Adhesive);
  const Scene f5s = scene_from_preset("fig5_smooth");
  EXPECT_EQ(f5s.contact, ContactKind::Smooth);
  EXPECT_DOUBLE_EQ(f5s.motion.V, f5.motion.V);
  EXPECT_DOUBLE_EQ(f5s.material.kappa, f5.material.kappa);

  const Scene f6 = scene_from_preset("fig6");
  EXPECT_EQ(f6.punch.shape, PunchShape::Wedge);
  EXPECT_EQ(f6.motion.kind, MotionKind::Acceleration);
  EXPECT_DOUBLE_EQ(f6.motion.a, 0.08);
  EXPECT_DOUBLE_EQ(f6.grid.width, 2.5);

  const Scene f7 = scene_from_preset("fig7");
  EXPECT_EQ(f7.punch.shape, PunchShape::Parabola);
  EXPECT_DOUBLE_EQ(f7.punch.b, 0.4);
  EXPECT_EQ(f7.motion.kind, MotionKind::Acceleration);
  EXPECT_DOUBLE_EQ(f7.motion.a, 0.05);
}

TEST(ScenePresets, UnknownPreset) {
  expect_input_error([] { indentlab::scene_from_preset("fig9"); }, "preset", {"fig9", "fig2"},
                     "unknown preset");
}

// ---------------------------------------------------------------------------
// --set.

TEST(SceneSet, Assignments) {
  Scene s;
  indentlab::apply_set(s, "punch.tan_theta=0.2");
  EXPECT_DOUBLE_EQ(s.punch.tan_theta, 0.2);
  indentlab::apply_set(s, "punch.shape=parabola");
  EXPECT_EQ(s.punch.shape, indentlab::PunchShape::Parabola);
  indentlab::apply_set(s, "punch.b=1.5"); // a key of the active shape
  EXPECT_DOUBLE_EQ(s.punch.b, 1.5);
  indentlab::apply_set(s, "punch.shape=\"wedge\"");
  indentlab::apply_set(s, "punch.b=2"); // key of another shape: accepted
  EXPECT_DOUBLE_EQ(s.punch.b, 2.0);
  indentlab::apply_set(s, "contact=adhesive");
  EXPECT_EQ(s.contact, indentlab::ContactKind::Adhesive);
  indentlab::apply_set(s, "scheme.active_region=false");
  EXPECT_FALSE(s.scheme.active_region);
  indentlab::apply_set(s, "scheme.threads=8");
  EXPECT_EQ(s.scheme.threads, 8);
  indentlab::apply_set(s, "output.fields=[\"u\",\"sigma_yy\"]");
  EXPECT_EQ(s.output.fields, (std::vector<std::string>{"u", "sigma_yy"}));
  indentlab::apply_set(s, "motion.points=[[0,0],[1,0.1],[2,0.3]]");
  ASSERT_EQ(s.motion.points.size(), 3u);
  EXPECT_DOUBLE_EQ(s.motion.points[2].second, 0.3);
  indentlab::apply_set(s, "name=my run");
  EXPECT_EQ(s.name, "my run");
}

TEST(SceneSet, NameThatParsesAsNumberIsATypeError) {
  Scene s;
  expect_input_error([&] { indentlab::apply_set(s, "name=12"); }, "name", {"string", "12"}, "name=12");
  indentlab::apply_set(s, "name=\"12\"");
  EXPECT_EQ(s.name, "12");
}

TEST(SceneSet, ValueMayContainEquals) {
  Scene s;
  indentlab::apply_set(s, "name=a=b");
  EXPECT_EQ(s.name, "a=b");
}

TEST(SceneSet, WholeSection) {
  Scene s;
  indentlab::apply_set(s, R"(grid={"dx": 0.01})");
  EXPECT_DOUBLE_EQ(s.grid.dx, 0.01);
  EXPECT_DOUBLE_EQ(s.grid.width, 2.0);
}

TEST(SceneSet, FailureLeavesSceneUnchanged) {
  Scene s;
  const json before = indentlab::scene_to_json(s);
  EXPECT_THROW(indentlab::apply_set(s, "grid.dx=\"big\""), InputError);
  EXPECT_EQ(indentlab::scene_to_json(s), before);
}

TEST(SceneSet, Errors) {
  struct Case {
    const char* assignment;
    const char* key;
    std::vector<std::string> contains;
  };
  const std::vector<Case> cases = {
      {"punch.tan_theta", "--set", {"punch.tan_theta", "key=value"}},
      {"=0.2", "--set", {"empty key"}},
      {"  =0.2", "--set", {"empty key"}},
      {"punch.tan_thet=0.2", "punch.tan_thet", {"unknown key", "tan_theta"}},
      {"foo=1", "foo", {"unknown key", "material"}},
      {"foo.bar=1", "foo", {"unknown key"}},
      {"punch..b=1", "punch..b", {"empty component"}},
      {"grid.dx.x=1", "grid.dx.x", {"not a section"}},
      {"punch.points.0=1", "punch.points.0", {"not a section"}},
      {"grid.dx=NaN", "grid.dx", {"NaN", "number", "string"}},
      {"grid.dx=inf", "grid.dx", {"inf", "number"}},
      {"grid.dx=", "grid.dx", {"number", "string"}},
      {"punch.shape=wdge", "punch.shape", {"wdge", "wedge, parabola, profile, power"}},
      {"scheme.threads=1.5", "scheme.threads", {"1.5", "integer"}},
      {"scheme.threads=99999999999", "scheme.threads", {"99999999999"}},
      {"scheme.active_region=1", "scheme.active_region", {"boolean", "1"}},
      {"motion.points=[[0,0],[1]]", "motion.points[1]", {"[1]", "pair"}},
      {"output.fields=u", "output.fields", {"array", "\"u\""}},
      {"name=\xff\xfe", "name", {"UTF-8"}},
  };
  for (const auto& c : cases) {
    Scene s;
    expect_input_error([&] { indentlab::apply_set(s, c.assignment); }, c.key, c.contains, c.assignment);
  }
}

// ---------------------------------------------------------------------------
// Parse errors.

TEST(SceneJson, Errors) {
  struct Case {
    std::string text;
    const char* key;
    std::vector<std::string> contains;
  };
  const std::vector<Case> cases = {
      // Unknown keys at every level.
      {R"({"materail": {}})", "materail", {"unknown key", "material, punch"}},
      {R"({"material": {"kapa": 0.3}})", "material.kapa", {"unknown key; allowed: kappa"}},
      {R"({"punch": {"tan_thet": 0.1}})",
       "punch.tan_thet",
       {"unknown key; allowed: shape, tan_theta, b, points, k, n"}},
      {R"({"motion": {"v": 0.1}})", "motion.v", {"allowed: kind, V, a, points"}},
      {R"({"grid": {"h": 0.1}})", "grid.h", {"allowed: dx, courant, width, depth"}},
      {R"({"time": {"tend": 1}})", "time.tend", {"allowed: t_end"}},
      {R"({"scheme": {"omp": 1}})", "scheme.omp", {"allowed: surface, precision"}},
      {R"({"boundary": {"layer": 1}})", "boundary.layer", {"allowed: far, layer_cells"}},
      {R"({"output": {"every": 1}})", "output.every", {"snapshot_interval, fields"}},
      // Wrong types.
      {R"([1, 2])", "scene", {"object", "array"}},
      {R"("fig2")", "scene", {"object", "fig2"}},
      {R"({"material": 0.3})", "material", {"object", "0.3"}},
      {R"({"material": {"kappa": "0.3"}})", "material.kappa", {"number", "\"0.3\""}},
      {R"({"material": {"kappa": null}})", "material.kappa", {"number", "null"}},
      {R"({"punch": {"shape": 1}})", "punch.shape", {"string", "1"}},
      {R"({"punch": {"points": [[0, 0], [1, "a"]]}})", "punch.points[1]", {"[1,\"a\"]"}},
      {R"({"punch": {"points": [[0, 0, 1]]}})", "punch.points[0]", {"[0,0,1]"}},
      {R"({"punch": {"points": {"x": 1}}})", "punch.points", {"array"}},
      {R"({"motion": {"kind": "jerk"}})", "motion.kind", {"jerk", "velocity, acceleration, table"}},
      {R"({"contact": "sticky"})", "contact", {"sticky", "smooth, adhesive"}},
      {R"({"contact": {"kind": "smooth"}})", "contact", {"string"}},
      {R"({"grid": {"dx": true}})", "grid.dx", {"number", "true"}},
      {R"({"scheme": {"threads": "all"}})", "scheme.threads", {"integer", "all"}},
      {R"({"scheme": {"threads": -5000000000}})", "scheme.threads", {"-5000000000"}},
      {R"({"scheme": {"surface": "SBP"}})", "scheme.surface", {"SBP", "sbp, paper"}},
      {R"({"scheme": {"precision": "half"}})", "scheme.precision", {"half", "double, float"}},
      {R"({"scheme": {"active_region": "yes"}})", "scheme.active_region", {"boolean", "yes"}},
      {R"({"boundary": {"far": "open"}})", "boundary.far", {"open", "absorbing, fixed"}},
      {R"({"output": {"fields": ["u", 3]}})", "output.fields[1]", {"string", "3"}},
      {R"({"output": {"fields": "u"}})", "output.fields", {"array"}},
      {R"({"name": 7})", "name", {"string", "7"}},
      // Malformed documents.
      {"", "scene", {"not valid JSON at byte 1"}},
      {"   ", "scene", {"not valid JSON at byte"}},
      {R"({"grid": {"dx": 0.02)", "scene", {"not valid JSON at byte 21"}},
      {R"({"grid": {"dx": 0.02},})", "scene", {"not valid JSON at byte"}},
      {"{\"name\": \"\xff\xfe\"}", "scene", {"not valid JSON at byte", "UTF-8"}},
      {R"({"grid": {"dx": NaN}})", "scene", {"not valid JSON"}},
      {R"({"grid": {"dx": 0.02, "dx": 0.04}})", "grid.dx", {"duplicate key"}},
      {R"({"grid": {}, "grid": {}})", "grid", {"duplicate key"}},
  };
  for (const auto& c : cases) {
    expect_input_error([&] { indentlab::scene_from_json_text(c.text, "test.json"); }, c.key, c.contains,
                       c.text);
  }
  expect_input_error([] { indentlab::scene_from_json_text("{", "my.json"); }, "scene",
                     {"my.json: not valid JSON at byte"}, "source in message");
}

TEST(SceneJson, ProgrammaticJsonWithBadUtf8) {
  json j = json::object();
  j["name"] = "\xff\xfe";
  expect_input_error([&] { indentlab::scene_from_json(j); }, "name", {"UTF-8"}, "bad utf8 name");
  j = json::object();
  j["punch"] = json::object();
  j["punch"]["\xff"] = 1;
  EXPECT_THROW(indentlab::scene_from_json(j), InputError);
}

TEST(SceneJson, SerialisingNeverThrows) {
  Scene s;
  s.name = "\xff\xfe";
  EXPECT_NO_THROW(indentlab::scene_to_json_text(s));
}

// ---------------------------------------------------------------------------
// Validation.

TEST(SceneValidate, Errors) {
  struct Case {
    const char* label;
    std::function<void(Scene&)> edit;
    const char* key;
    std::vector<std::string> contains;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Case> cases = {
      {"kappa 0", [](Scene& s) { s.material.kappa = 0.0; }, "material.kappa", {"= 0", "(0, 0.5]"}},
      {"kappa 0.5000001",
       [](Scene& s) { s.material.kappa = 0.5000001; },
       "material.kappa",
       {"0.5000001", "(0, 0.5]"}},
      {"kappa -1", [](Scene& s) { s.material.kappa = -1.0; }, "material.kappa", {"-1", "(0, 0.5]"}},
      {"kappa nan", [=](Scene& s) { s.material.kappa = nan; }, "material.kappa", {"nan", "finite"}},
      {"dx nan", [=](Scene& s) { s.grid.dx = nan; }, "grid.dx", {"nan", "finite"}},
      {"dx inf", [=](Scene& s) { s.grid.dx = inf; }, "grid.dx", {"inf", "finite"}},
      {"width -inf", [=](Scene& s) { s.grid.width = -inf; }, "grid.width", {"-inf"}},
      {"inactive b nan", [=](Scene& s) { s.punch.b = nan; }, "punch.b", {"nan"}},
      {"t_end nan", [=](Scene& s) { s.time.t_end = nan; }, "time.t_end", {"nan"}},
      {"table nan",
       [=](Scene& s) {
         s.motion.points = {{0, 0}, {1, nan}};
       },
       "motion.points[1]",
       {"nan"}},
      {"tan 0", [](Scene& s) { s.punch.tan_theta = 0.0; }, "punch.tan_theta", {"= 0", "(0, 10]"}},
      {"tan 11", [](Scene& s) { s.punch.tan_theta = 11.0; }, "punch.tan_theta", {"11", "(0, 10]"}},
      {"b negative",
       [](Scene& s) {
         s.punch.shape = indentlab::PunchShape::Parabola;
         s.punch.b = -0.4;
       },
       "punch.b",
       {"-0.4", "(0, 1000]"}},
      {"power k 0",
       [](Scene& s) {
         s.punch.shape = indentlab::PunchShape::Power;
         s.punch.k = 0.0;
       },
       "punch.k",
       {"= 0", "> 0"}},
      {"power n 9",
       [](Scene& s) {
         s.punch.shape = indentlab::PunchShape::Power;
         s.punch.n = 9.0;
       },
       "punch.n",
       {"9", "[1, 8]"}},
      {"profile empty",
       [](Scene& s) { s.punch.shape = indentlab::PunchShape::Profile; },
       "punch.points",
       {"0 points", "at least 2"}},
      {"profile one point",
       [](Scene& s) {
         s.punch.shape = indentlab::PunchShape::Profile;
         s.punch.points = {{0, 0}};
       },
       "punch.points",
       {"1 points", "at least 2"}},
      {"profile not at origin",
       [](Scene& s) {
         s.punch.shape = indentlab::PunchShape::Profile;
         s.punch.points = {{0, 0.1}, {1, 0.2}};
       },
       "punch.points[0]",
       {"[0, 0.1]", "[0, 0]"}},
      {"profile x not increasing",
       [](Scene& s) {
         s.punch.shape = indentlab::PunchShape::Profile;
         s.punch.points = {{0, 0}, {0.5, 0.1}, {0.5, 0.2}};
       },
       "punch.points[2]",
       {"[0.5, 0.2]", "increase"}},
      {"profile h decreasing",
       [](Scene& s) {
         s.punch.shape = indentlab::PunchShape::Profile;
         s.punch.points = {{0, 0}, {0.5, 0.1}, {1.0, 0.05}};
       },
       "punch.points[2]",
       {"[1, 0.05]", "decrease"}},
      {"V 0", [](Scene& s) { s.motion.V = 0.0; }, "motion.V", {"= 0", "(0, 10]"}},
      {"a 200",
       [](Scene& s) {
         s.motion.kind = indentlab::MotionKind::Acceleration;
         s.motion.a = 200.0;
       },
       "motion.a",
       {"200", "(0, 100]"}},
      {"impact mass 0",
       [](Scene& s) {
         s.motion.kind = indentlab::MotionKind::Impact;
         s.motion.mass = 0.0;
       },
       "motion.mass",
       {"motion.mass = 0", "(0, 1e+06]"}},
      {"impact V0 above c1",
       [](Scene& s) {
         s.motion.kind = indentlab::MotionKind::Impact;
         s.motion.V0 = 1.5;
       },
       "motion.V0",
       {"motion.V0 = 1.5", "(0, 1]"}},
      {"impact force negative",
       [](Scene& s) {
         s.motion.kind = indentlab::MotionKind::Impact;
         s.motion.force = -1.0;
       },
       "motion.force",
       {"motion.force = -1", "[0, 10000]"}},
      {"table empty",
       [](Scene& s) { s.motion.kind = indentlab::MotionKind::Table; },
       "motion.points",
       {"0 points", "at least 2"}},
      {"table not monotone in t",
       [](Scene& s) {
         s.motion.kind = indentlab::MotionKind::Table;
         s.motion.points = {{0, 0}, {0.8, 0.01}, {0.6, 0.02}, {2, 0.03}};
       },
       "motion.points[2]",
       {"[0.6, 0.02]", "increase"}},
      {"table ends early",
       [](Scene& s) {
         s.motion.kind = indentlab::MotionKind::Table;
         s.motion.points = {{0, 0}, {0.5, 0.02}};
       },
       "motion.points",
       {"ends at t=0.5", "time.t_end=1"}},
      {"dx 0", [](Scene& s) { s.grid.dx = 0.0; }, "grid.dx", {"= 0", "(0, 1]"}},
      {"dx negative", [](Scene& s) { s.grid.dx = -0.02; }, "grid.dx", {"-0.02", "(0, 1]"}},
      {"dx 2", [](Scene& s) { s.grid.dx = 2.0; }, "grid.dx", {"= 2", "(0, 1]"}},
      {"width 0", [](Scene& s) { s.grid.width = 0.0; }, "grid.width", {"= 0", "0.08"}},
      {"depth 3 dx", [](Scene& s) { s.grid.depth = 0.06; }, "grid.depth", {"0.06", "0.08"}},
      {"width huge", [](Scene& s) { s.grid.width = 2e4; }, "grid.width", {"20000", "10000"}},
      {"courant 0", [](Scene& s) { s.grid.courant = 0.0; }, "grid.courant", {"= 0", "0.877058"}},
      {"courant over bound by 1e-9",
       [](Scene& s) { s.grid.courant = (1.0 / std::sqrt(1.3)) * (1.0 + 1e-9); },
       "grid.courant",
       {"0.877058]", "(7)"}},
      {"courant over bound kappa 0.5",
       [](Scene& s) {
         s.material.kappa = 0.5;
         s.grid.courant = 0.82;
       },
       "grid.courant",
       {"0.82", "0.816497"}},
      {"t_end 0", [](Scene& s) { s.time.t_end = 0.0; }, "time.t_end", {"= 0", "(0, 10000]"}},
      {"t_end negative", [](Scene& s) { s.time.t_end = -1.0; }, "time.t_end", {"-1"}},
      {"threads -1", [](Scene& s) { s.scheme.threads = -1; }, "scheme.threads", {"-1", "[0, 256]"}},
      {"threads 257", [](Scene& s) { s.scheme.threads = 257; }, "scheme.threads", {"257"}},
      {"layer 3", [](Scene& s) { s.boundary.layer_cells = 3; }, "boundary.layer_cells", {"= 3", "[4, 400]"}},
      {"layer 401", [](Scene& s) { s.boundary.layer_cells = 401; }, "boundary.layer_cells", {"401"}},
      {"layer does not fit",
       [](Scene& s) { s.boundary.layer_cells = 50; },
       "boundary.layer_cells",
       {"= 50", "half"}},
      {"snapshot negative",
       [](Scene& s) { s.output.snapshot_interval = -0.1; },
       "output.snapshot_interval",
       {"-0.1", ">= 0"}},
      {"surface_every 0",
       [](Scene& s) { s.output.surface_every = 0; },
       "output.surface_every",
       {"= 0", ">= 1"}},
      {"unknown field",
       [](Scene& s) {
         s.output.fields = {"u", "pressure"};
       },
       "output.fields[1]",
       {"pressure", "sigma_yy"}},
      {"duplicate field",
       [](Scene& s) {
         s.output.fields = {"u", "v", "u"};
       },
       "output.fields[2]",
       {"twice"}},
      {"huge grid",
       [](Scene& s) {
         s.grid.dx = 0.001;
         s.grid.width = 1e4;
         s.grid.depth = 1e4;
       },
       "grid.dx",
       {"10000001 x 10000001", "GiB", "grid.dx"}},
      {"too many steps",
       [](Scene& s) {
         s.grid.dx = 1e-5;
         s.grid.width = 0.01;
         s.grid.depth = 0.01;
         s.boundary.layer_cells = 30;
         s.time.t_end = 1e4;
       },
       "time.t_end",
       {"10000", "time steps"}},
  };
  for (const auto& c : cases) {
    Scene s = valid_scene();
    c.edit(s);
    expect_input_error([&] { indentlab::validate(s); }, c.key, c.contains, c.label);
  }
}

TEST(SceneValidate, HugeGridAboveHalfOfPhysicalMemory) {
  // Choose a square grid under the 2^28-point cap that needs more than half
  // of this machine's memory (only possible below 2 x 12 GiB of RAM; else
  // the cap applies, with the GiB figure as well).
  const double phys =
      static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  Scene s = valid_scene();
  s.grid.dx = 0.001;
  s.grid.width = 1.0;
  s.grid.depth = 1.0;
  s.boundary.layer_cells = 30;
  const double side = std::ceil(std::sqrt(0.502 * phys / 48.0));
  if (side * side > 268435456.0) GTEST_SKIP() << "machine memory above the point cap";
  s.grid.width = (side - 1.0) * s.grid.dx;
  s.grid.depth = s.grid.width;
  expect_input_error([&] { indentlab::validate(s); }, "grid.dx", {"GiB", "more than half of this machine's"},
                     "half of memory");
  // Float precision halves the memory: accepted.
  s.scheme.precision = indentlab::Precision::Float;
  EXPECT_NO_THROW(indentlab::validate(s));
}

TEST(SceneValidate, CourantAtTheBoundIsAccepted) {
  Scene s = valid_scene();
  s.grid.courant = s.courant_limit();
  EXPECT_NO_THROW(indentlab::validate(s));
}

TEST(SceneValidate, ProfileAndTableAccepted) {
  Scene s = valid_scene();
  s.punch.shape = indentlab::PunchShape::Profile;
  s.punch.points = {{0, 0}, {0.5, 0.05}, {1.0, 0.05}, {2.0, 0.3}};
  s.motion.kind = indentlab::MotionKind::Table;
  s.motion.points = {{0, 0}, {0.5, 0.01}, {1.0, 0.01}};
  EXPECT_NO_THROW(indentlab::validate(s));
  // A motion table may go down (receding contact): load and unload.
  s.motion.points = {{0, 0}, {0.5, 0.02}, {1.0, 0.0}};
  EXPECT_NO_THROW(indentlab::validate(s));
}

// The domain check takes the largest penetration of a load-unload table, not p(t_end).
TEST(SceneValidate, UnloadingTableDomainUsesLargestPenetration) {
  Scene s = valid_scene();
  s.motion.kind = indentlab::MotionKind::Table;
  s.motion.points = {{0, 0}, {0.5, 0.15}, {1.0, 0.0}}; // X0 = 1.5 at t = 0.5, 0 at t_end
  s.grid.width = 2.0;                                  // 1.5 + layer 0.6 + 4 cells > 2
  expect_input_error([&] { indentlab::validate(s); }, "grid.width", {"x = 1.4999", "max p(t)"},
                     "unloading table outgrows the domain");
}

TEST(SceneValidate, Warnings) {
  Scene s = valid_scene();
  EXPECT_TRUE(indentlab::validate(s).empty());

  s.boundary.far = indentlab::FarBoundary::Fixed;
  EXPECT_TRUE(indentlab::validate(s).empty()); // t_end 1 < 2 depth, < 2 width - 1
  s.time.t_end = 3.5;
  auto w = indentlab::validate(s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("far boundary reflections"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("after t = 2"), std::string::npos) << w[0];

  s = valid_scene();
  s.boundary.layer_cells = 6;
  w = indentlab::validate(s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("boundary.layer_cells"), std::string::npos) << w[0];
}

#ifdef INDENTLAB_SCENES_DIR
TEST(ScenePresets, EmbeddedTextMatchesResourceFiles) {
  // The build embeds resources/scenes/*.json; a stale embedding would show here.
  for (const auto& name : indentlab::preset_names()) {
    SCOPED_TRACE(name);
    const Scene from_file =
        indentlab::scene_from_file(std::string(INDENTLAB_SCENES_DIR) + "/" + name + ".json");
    EXPECT_EQ(indentlab::scene_to_json(from_file),
              indentlab::scene_to_json(indentlab::scene_from_preset(name)));
  }
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(INDENTLAB_SCENES_DIR))
    if (e.path().extension() == ".json") ++files;
  EXPECT_EQ(files, indentlab::preset_names().size());
}
#endif

// The damping layer acts on the contact solution once waves reach it: a
// warning says so; the presets (waves still inside at t_end) have none.
TEST(SceneWarnings, AbsorbingLayerWithinReachIsWarned) {
  for (const auto& name : indentlab::preset_names())
    EXPECT_TRUE(indentlab::validate(indentlab::scene_from_preset(name)).empty()) << name;
  indentlab::Scene s = indentlab::scene_from_preset("fig2");
  s.grid.dx = 0.005;
  s.grid.width = 0.6;
  s.grid.depth = 0.5;
  const auto warnings = indentlab::validate(s);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("quasi-static"), std::string::npos) << warnings[0];
  s.boundary.far = indentlab::FarBoundary::Fixed;
  ASSERT_EQ(indentlab::validate(s).size(), 1u);
  EXPECT_NE(indentlab::validate(s)[0].find("reflections"), std::string::npos);
}
