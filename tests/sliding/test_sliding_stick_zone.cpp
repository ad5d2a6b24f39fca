/// @file test_sliding_stick_zone.cpp
/// The stick zone of a sliding punch with Coulomb friction (docs/friction.md,
/// "A sliding punch's stick zone"): Simulation::stick_left(), stick_right()
/// and the run file's /sliding/stick_left, stick_right, against
///   - the node states the run file stores (/friction/state, 1 where a node
///     sticks, computed by the recorder from the surface, not by the stick
///     zone's code): the longest run of 1s, at every stored step;
///   - the limit mu -> infinity (nothing slips: the stick zone is the
///     contact, its end nodes within a cell inside the sub-grid edges);
///   - mu = 0 (nothing sticks: NaN, and null in the summary);
///   - a punch pressed in place, whose stick zone about x = 0 is the one
///     stick_edge() gives.

#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "indentlab/events.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"
#include "support/scratch_dir.hpp"

using namespace indentlab;

namespace {

std::vector<double> read_doubles(hid_t f, const char* path) {
  std::vector<double> out;
  if (H5Lexists(f, "/sliding", H5P_DEFAULT) <= 0 || H5Lexists(f, path, H5P_DEFAULT) <= 0) return out;
  const hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  out.resize(static_cast<size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(d);
  return out;
}

// A parabola pressed at V while it slides at U, 3.2 x 1.0 at d/25.
Scene sliding_scene(double U, double V, double mu) {
  Scene s;
  s.punch.shape = PunchShape::Parabola;
  s.punch.b = 0.4;
  s.motion.kind = MotionKind::Velocity;
  s.motion.V = V;
  s.motion.U = U;
  s.contact = ContactKind::Friction;
  s.friction.mu = mu;
  s.grid.dx = 0.04;
  s.grid.width = 1.6;
  s.grid.depth = 1.0;
  s.boundary.layer_cells = 8;
  s.time.t_end = 0.8;
  s.scheme.threads = 1;
  return s;
}

// The first and last x of the longest run of 1s in one row of states (the
// leftmost of equal runs); NaN, NaN without a 1.
std::pair<double, double> longest_stick_run(const double* state, const std::vector<double>& x) {
  const double none = std::nan("");
  std::pair<double, double> best{none, none};
  std::size_t best_length = 0;
  for (std::size_t i = 0; i < x.size();) {
    if (state[i] != 1.0) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < x.size() && state[j + 1] == 1.0)
      ++j;
    if (j - i + 1 > best_length) {
      best_length = j - i + 1;
      best = {x[i], x[j]};
    }
    i = j + 1;
  }
  return best;
}

std::string temp_path(const std::string& name) {
  return (indentlab::testing::scratch_dir_for_test("indentlab_stick_zone") / (name + ".h5")).string();
}

bool same(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

} // namespace

// Slow sliding (U = 0.003) at mu = 0.3: a stick zone inside the contact and
// off its centre (measured at t = 0.8: contact -0.128 .. 0.130, stick zone
// -0.080 .. 0.040).
TEST(SlidingStickZone, SeriesAreTheLongestStickRunOfTheStoredStates) {
  const Scene s = sliding_scene(0.003, 0.02, 0.3);
  RunOptions o;
  o.output = temp_path("states");
  const RunSummary r = run_scene(s, o);
  const hid_t f = H5Fopen(o.output.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const auto x = read_doubles(f, "/grid/x"), t = read_doubles(f, "/series/t"),
             state = read_doubles(f, "/friction/state"), left = read_doubles(f, "/sliding/stick_left"),
             right = read_doubles(f, "/sliding/stick_right"),
             contact_left = read_doubles(f, "/sliding/X_left"),
             contact_right = read_doubles(f, "/sliding/X_right"), x_p = read_doubles(f, "/sliding/x_p");
  H5Fclose(f);
  std::filesystem::remove(o.output);
  ASSERT_EQ(left.size(), t.size());
  ASSERT_EQ(right.size(), t.size());
  ASSERT_EQ(state.size(), t.size() * x.size());
  int inside = 0, off_centre = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const auto [l, rr] = longest_stick_run(&state[k * x.size()], x);
    EXPECT_TRUE(same(left[k], l)) << "t = " << t[k] << ": " << left[k] << " against " << l;
    EXPECT_TRUE(same(right[k], rr)) << "t = " << t[k] << ": " << right[k] << " against " << rr;
    if (std::isnan(l)) continue;
    if (l > contact_left[k] + s.grid.dx || rr < contact_right[k] - s.grid.dx) ++inside;
    if (std::abs(0.5 * (l + rr) - x_p[k]) > s.grid.dx) ++off_centre;
  }
  EXPECT_GT(inside, static_cast<int>(t.size()) / 2);
  EXPECT_GT(off_centre, static_cast<int>(t.size()) / 4);
  // The "stick zone" event at the first stored step whose series has a stick
  // zone (the series is stored every step).
  std::size_t first = 0;
  while (first < t.size() && std::isnan(left[first]))
    ++first;
  ASSERT_LT(first, t.size());
  int stick_events = 0;
  for (const Event& e : r.events)
    if (e.kind == EventKind::StickZoneForms) {
      ++stick_events;
      EXPECT_EQ(e.t, t[first]);
    }
  EXPECT_EQ(stick_events, 1);
  const nlohmann::json j = summary_to_json(r);
  EXPECT_EQ(j.at("stick_left").get<double>(), left.back());
  EXPECT_EQ(j.at("stick_right").get<double>(), right.back());
}

// mu = 1e6: nothing slips, the stick zone is the contact: its end nodes are
// the contact's, within a cell inside the sub-grid edges (a node that enters
// contact in a step sticks from the next, docs/friction.md; the first
// contact step, all of whose nodes enter then, left out). Sliding slowly
// (U t_end = 0.0024, a sixteenth of a cell), as the small-displacement
// contact assumes of a no-slip slider. mu = 0: nothing sticks.
TEST(SlidingStickZone, LimitsOfMu) {
  Simulation sticky(sliding_scene(0.003, 0.02, 1e6));
  const double h = sticky.h(), slack = 1e-12;
  int compared = 0;
  bool first = true;
  while (!sticky.finished()) {
    sticky.step();
    if (sticky.edge_index() < 0) continue;
    if (first) {
      first = false;
      continue;
    }
    ++compared;
    EXPECT_GE(sticky.stick_left(), sticky.contact_left() - slack) << sticky.time();
    EXPECT_LE(sticky.stick_left(), sticky.contact_left() + h + slack) << sticky.time();
    EXPECT_LE(sticky.stick_right(), sticky.contact_right() + slack) << sticky.time();
    EXPECT_GE(sticky.stick_right(), sticky.contact_right() - h - slack) << sticky.time();
  }
  EXPECT_GT(compared, sticky.steps() / 2);
  const RunSummary none = run_scene(sliding_scene(0.3, 0.02, 0.0), RunOptions{});
  const nlohmann::json j = summary_to_json(none);
  EXPECT_TRUE(j.at("stick_left").is_null());
  EXPECT_TRUE(j.at("stick_right").is_null());
  for (const Event& e : none.events)
    EXPECT_NE(e.kind, EventKind::StickZoneForms) << "mu = 0: nothing sticks";
  const RunSummary all = run_scene(sliding_scene(0.003, 0.02, 1e6), RunOptions{});
  int stick_events = 0;
  for (const Event& e : all.events)
    stick_events += e.kind == EventKind::StickZoneForms;
  EXPECT_EQ(stick_events, 1) << "mu = 1e6: the contact sticks";
  Simulation smooth(sliding_scene(0.3, 0.02, 0.0));
  while (!smooth.finished()) {
    smooth.step();
    EXPECT_TRUE(std::isnan(smooth.stick_left()));
    EXPECT_TRUE(std::isnan(smooth.stick_right()));
  }
}

// A wedge pressed in place with mu = 0.3 (the half domain): the stick zone
// runs from the centre, x = 0, to stick_edge().
TEST(SlidingStickZone, PressedInPlaceIsTheCentralStickZone) {
  Scene s = sliding_scene(0.0, 0.0273861, 0.3);
  s.motion.U.reset();
  s.punch.shape = PunchShape::Wedge;
  s.punch.tan_theta = 0.1;
  s.grid.width = 1.2;
  Simulation sim(s);
  int sticking = 0;
  while (!sim.finished()) {
    sim.step();
    if (sim.stick_edge() < 0) continue;
    ++sticking;
    EXPECT_EQ(sim.stick_left(), 0.0) << sim.time();
    EXPECT_EQ(sim.stick_right(), sim.stick_edge()) << sim.time();
  }
  EXPECT_GT(sticking, sim.steps() / 2);
}
