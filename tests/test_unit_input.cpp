// Values with SI units through --set (apply_set, unit_input.hpp): the program's
// value against conversions worked by hand from docs/units.md's table
// (steel c1 = 5900 m/s, glass c1 = 5640 m/s; one velocity unit c1, one length
// d, one time d/c1, one acceleration c1^2/d), and the refusals.

#include "indentlab/scene.hpp"
#include "indentlab/unit_input.hpp"

#include "indentlab/error.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using indentlab::apply_set;
using indentlab::InputError;
using indentlab::Scene;

namespace {

/// fig2 in steel with the default length scale d = 10 mm.
Scene steel_fig2() {
  Scene s = indentlab::scene_from_preset("fig2");
  apply_set(s, "units.material=steel");
  EXPECT_EQ(s.units.d, 0.01);
  return s;
}

/// apply_set(s, assignment) must throw InputError about key, saying every
/// string of `says`, and leave the scene as it was.
void expect_refused(Scene s, const std::string& assignment, const std::string& key,
                    const std::vector<std::string>& says) {
  const double V = s.motion.V, dx = s.grid.dx, kappa = s.material.kappa;
  try {
    apply_set(s, assignment);
    FAIL() << assignment << " was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    for (const auto& w : says)
      EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << "'" << w << "' not in: " << e.what();
  }
  EXPECT_EQ(s.motion.V, V);
  EXPECT_EQ(s.grid.dx, dx);
  EXPECT_EQ(s.material.kappa, kappa);
}

} // namespace

TEST(UnitInput, VelocitiesInMetresPerSecondOverC1) {
  Scene s = steel_fig2();
  apply_set(s, "motion.V=120m/s");
  EXPECT_DOUBLE_EQ(s.motion.V, 0.020338983050847458); // 120 / 5900
  apply_set(s, "motion.V=\"120 m/s\""); // a JSON string, as the Python module passes its changes
  EXPECT_DOUBLE_EQ(s.motion.V, 0.020338983050847458);
  apply_set(s, "motion.V = 1.5 km/s");
  EXPECT_DOUBLE_EQ(s.motion.V, 0.25423728813559322); // 1500 / 5900
  apply_set(s, "motion.kind=impact");
  apply_set(s, "motion.V0=59m/s");
  EXPECT_DOUBLE_EQ(s.motion.V0, 0.01); // 59 / 5900
}

TEST(UnitInput, LengthsInMillimetresAndMetresOverD) {
  Scene s = steel_fig2();
  apply_set(s, "grid.dx=0.2mm");
  EXPECT_DOUBLE_EQ(s.grid.dx, 0.02); // 0.0002 m / 0.01 m
  apply_set(s, "grid.width=3cm");
  EXPECT_DOUBLE_EQ(s.grid.width, 3.0); // 0.03 m / 0.01 m
  apply_set(s, "grid.depth=0.025m");
  EXPECT_DOUBLE_EQ(s.grid.depth, 2.5);
  apply_set(s, "grid.dx=250um");
  EXPECT_DOUBLE_EQ(s.grid.dx, 0.025);
  apply_set(s, "grid.dx=100\xC2\xB5m");
  EXPECT_DOUBLE_EQ(s.grid.dx, 0.01);
}

TEST(UnitInput, TimesInMicrosecondsOverDOverC1) {
  Scene s = steel_fig2();
  apply_set(s, "time.t_end=3us"); // 3e-6 s * 5900 m/s / 0.01 m
  EXPECT_DOUBLE_EQ(s.time.t_end, 1.77);
  apply_set(s, "output.snapshot_interval=500ns"); // 5e-7 * 5900 / 0.01
  EXPECT_DOUBLE_EQ(s.output.snapshot_interval, 0.295);
  // Glass with d = 2 cm: 10 us * 5640 m/s / 0.02 m.
  apply_set(s, "units.material=glass");
  apply_set(s, "units.d=2cm");
  EXPECT_DOUBLE_EQ(s.units.d, 0.02);
  apply_set(s, "time.t_end=10\xC2\xB5s");
  EXPECT_DOUBLE_EQ(s.time.t_end, 2.82);
}

TEST(UnitInput, AccelerationOverC1SquaredOverD) {
  Scene s = steel_fig2();
  apply_set(s, "motion.kind=acceleration");
  apply_set(s, "motion.a=1e9m/s^2"); // 1e9 * 0.01 / 5900^2 = 1e7 / 34810000
  EXPECT_DOUBLE_EQ(s.motion.a, 0.28727377190462511);
}

TEST(UnitInput, LengthScaleInMetresNeedsNoMaterial) {
  Scene s = indentlab::scene_from_preset("fig2");
  apply_set(s, "units.d=5mm");
  EXPECT_DOUBLE_EQ(s.units.d, 0.005);
  EXPECT_TRUE(s.units.material.empty());
}

TEST(UnitInput, PlainNumbersAndWordsAsBefore) {
  Scene s = steel_fig2();
  apply_set(s, "motion.V=0.03");
  EXPECT_EQ(s.motion.V, 0.03);
  apply_set(s, "name=3 d");
  EXPECT_EQ(s.name, "3 d");
  EXPECT_FALSE(indentlab::value_with_unit(s, "motion.V", "0.03"));
  EXPECT_FALSE(indentlab::value_with_unit(s, "motion.V", "fast"));
}

TEST(UnitInput, RefusedWithoutAMaterial) {
  const Scene s = indentlab::scene_from_preset("fig2");
  expect_refused(s, "motion.V=120m/s", "motion.V",
                 {"'120m/s'", "units.material", "steel", "units.d", "in c1"});
  expect_refused(s, "grid.dx=0.2mm", "grid.dx", {"'0.2mm'", "units.material", "in d"});
  expect_refused(s, "time.t_end=3us", "time.t_end", {"'3us'", "units.material", "in d/c1"});
}

TEST(UnitInput, RefusedWhenTheUnitDoesNotFitTheKey) {
  const Scene s = steel_fig2();
  expect_refused(s, "motion.V=120mm", "motion.V", {"'mm'", "velocity", "allowed: m/s, km/s", "in c1"});
  expect_refused(s, "grid.dx=3us", "grid.dx",
                 {"'us'", "length", "allowed: m, cm, mm, um, \xC2\xB5m", "in d"});
  expect_refused(s, "time.t_end=2m/s", "time.t_end", {"'m/s'", "time", "allowed: s, ms, us, \xC2\xB5s, ns"});
  expect_refused(s, "motion.V=120furlongs", "motion.V", {"'furlongs'", "allowed: m/s, km/s"});
  expect_refused(s, "units.d=1s", "units.d", {"'s'", "length", "in metres"});
  expect_refused(s, "material.kappa=0.3mm", "material.kappa",
                 {"'0.3mm'", "'mm'", "takes no unit", "plain number"});
}

// The sliding speed U (docs/sliding.md) as a velocity: 2950 m/s in steel is
// 0.5 c1, set where the scene had no U, had one, or had a table of U(t).
TEST(UnitInput, SlidingSpeedInMetresPerSecondOverC1) {
  Scene s = steel_fig2();
  ASSERT_FALSE(s.sliding());
  apply_set(s, "motion.U=2950m/s");
  ASSERT_TRUE(s.motion.U.has_value());
  EXPECT_DOUBLE_EQ(*s.motion.U, 0.5); // 2950 / 5900
  apply_set(s, "motion.U=1.18 km/s");
  EXPECT_DOUBLE_EQ(*s.motion.U, 0.2); // 1180 / 5900
  apply_set(s, "motion.U=[[0, 0.1], [3, 0.2]]");
  apply_set(s, "motion.U=\"590 m/s\"");
  EXPECT_DOUBLE_EQ(*s.motion.U, 0.1);
  EXPECT_TRUE(s.motion.U_table.empty());
}

// A value given with a unit and outside its key's range: refused in the
// unit typed, with the program's range and the scale beside it. U: [0, 3] c1
// is [0, 17700] m/s = [0, 17.7] km/s in steel; V: (0, 10] c1 is (0, 59] km/s;
// grid.dx: (0, 1] d is (0, 10] mm with d = 10 mm; t_end: (0, 1e4] d/c1 is
// (0, 16949.2] us (1e4 * 0.01 / 5900 s).
TEST(UnitInput, OutOfRangeRefusedInTheUnitGiven) {
  const Scene s = steel_fig2();
  expect_refused(s, "motion.U=20km/s", "motion.U",
                 {"'20km/s'", "(3.38983 c1)", "allowed range [0, 17.7] km/s", "[0, 3] c1", "5900 m/s"});
  expect_refused(s, "motion.U=-10m/s", "motion.U", {"allowed range [0, 17700] m/s"});
  expect_refused(s, "motion.V=60km/s", "motion.V", {"allowed range (0, 59] km/s", "(0, 10] c1"});
  expect_refused(s, "grid.dx=11mm", "grid.dx", {"'11mm'", "1.1 d", "allowed range (0, 10] mm", "(0, 1] d"});
  expect_refused(s, "time.t_end=20000us", "time.t_end", {"allowed range (0, 16949.2] us"});
  expect_refused(s, "units.d=2000m", "units.d", {"'2000m'", "allowed range (0, 1000] m"});
  // Within the range, as before; and a plain number out of range is left to validate().
  Scene ok = s;
  apply_set(ok, "motion.U=17.7km/s");
  EXPECT_DOUBLE_EQ(*ok.motion.U, 3.0);
  apply_set(ok, "motion.U=5");
  EXPECT_THROW(indentlab::validate(ok), InputError);
}
