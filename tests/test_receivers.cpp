// Receivers: validation of the scene key, the samples
// against the field interpolated here independently, the predicted arrivals
// against closed forms, causality of the recorded trace, the HDF5 round trip
// and the batch runner's --receiver.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "indentlab/analytic.hpp"
#include "indentlab/error.hpp"
#include "indentlab/output.hpp"
#include "indentlab/receivers.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "support/scratch_dir.hpp"

namespace fs = std::filesystem;
using namespace indentlab;

namespace {

Scene coarse_fig2(double t_end = 0.5) {
  Scene s = scene_from_preset("fig2");
  s.grid.dx = 0.02;
  s.time.t_end = t_end;
  s.scheme.threads = 1;
  s.output.snapshot_interval = 0;
  return s;
}

/// Bilinear interpolation written here, from the whole field in double.
double interpolate(const std::vector<double>& f, int nx, int ny, double h, double x, double y) {
  const double qx = x / h, qy = y / h;
  const int i = std::min(static_cast<int>(std::floor(qx)), nx - 2);
  const int j = std::min(static_cast<int>(std::floor(qy)), ny - 2);
  const double a = qx - i, b = qy - j;
  auto at = [&](int ii, int jj) { return f[static_cast<size_t>(jj) * nx + ii]; };
  return (1 - a) * (1 - b) * at(i, j) + a * (1 - b) * at(i + 1, j) + (1 - a) * b * at(i, j + 1) +
         a * b * at(i + 1, j + 1);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path temp_dir() {
  return indentlab::testing::scratch_dir_for_test("indentlab_receivers");
}

} // namespace

TEST(Receivers, SceneKeyIsValidatedWithTheRange) {
  Scene s = coarse_fig2();
  apply_set(s, "receivers=[[0.5,0.1],[0,0]]");
  ASSERT_EQ(s.receivers.size(), 2u);
  EXPECT_NO_THROW(validate(s));
  apply_set(s, "receivers=[[0.5,0.1],[2.5,0]]");
  try {
    validate(s);
    FAIL() << "a receiver outside the domain was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "receivers[1]");
    const std::string m = e.what();
    EXPECT_NE(m.find("[2.5, 0]"), std::string::npos) << m;
    EXPECT_NE(m.find("grid.width = 2"), std::string::npos) << m;
  }
  apply_set(s, "receivers=[[0.5,-0.1]]");
  EXPECT_THROW(validate(s), InputError);
  EXPECT_THROW(apply_set(s, "receivers=[[0.5]]"), InputError);
  apply_set(s, "receivers=[[0.5,0.1]]");
  apply_set(s, "output.receiver_fields=[\"u\"]");
  EXPECT_THROW(validate(s), InputError);
  apply_set(s, "output.receiver_fields=[\"sigma_yy\",\"nope\"]");
  EXPECT_THROW(validate(s), InputError);
  // The key survives the JSON round trip.
  apply_set(s, "output.receiver_fields=[\"sigma_yy\"]");
  const Scene back = scene_from_json_text(scene_to_json_text(s));
  EXPECT_EQ(back.receivers, s.receivers);
  EXPECT_EQ(back.output.receiver_fields, s.output.receiver_fields);
}

TEST(Receivers, SamplesEqualTheFieldInterpolatedAtThePoint) {
  Scene s = coarse_fig2(0.4);
  // A node, a point inside a cell, a surface point and one on the last row.
  s.receivers = {{0.4, 0.2}, {0.513, 0.077}, {0.31, 0.0}, {0.25, 2.0}};
  s.output.receiver_fields = {"sigma_yy", "div", "speed"};
  Simulation sim(s);
  ReceiverTraces traces(s);
  ASSERT_EQ(traces.fields().size(), 5u);
  std::vector<double> field;
  double largest = 0, worst = 0;
  while (!sim.finished()) {
    sim.step();
    traces.record(sim);
    for (std::size_t f = 0; f < traces.fields().size(); ++f) {
      sim.compute_field(traces.fields()[f], field);
      const auto got = traces.last(f);
      for (std::size_t r = 0; r < s.receivers.size(); ++r) {
        const double want =
            interpolate(field, sim.nx(), sim.ny(), sim.h(), s.receivers[r].first, s.receivers[r].second);
        largest = std::max(largest, std::abs(want));
        worst = std::max(worst, std::abs(got[r] - want));
        ASSERT_NEAR(got[r], want, 1e-12 * std::max(1.0, std::abs(want)))
            << "field " << to_string(traces.fields()[f]) << " receiver " << r << " t " << sim.time();
      }
    }
  }
  EXPECT_GT(largest, 1e-3); // the traces are not trivially zero
  EXPECT_EQ(traces.t().size(), static_cast<std::size_t>(sim.steps()));
  EXPECT_EQ(traces.values(0).size(), traces.t().size() * s.receivers.size());
}

TEST(Receivers, ArrivalsMatchClosedForms) {
  // Fig. 2: the edge moves at V/tan(theta) = 0.27 c1, slower than every wave:
  // the waves leave the axis at t = 0 (distance / speed).
  const Scene s2 = scene_from_preset("fig2");
  const double kappa = s2.material.kappa, cR = analytic::rayleigh_speed(kappa);
  const Arrivals a = predicted_arrivals(s2, 0.6, 0.3);
  const double r = std::hypot(0.6, 0.3);
  EXPECT_NEAR(a.p, r, 1e-12);
  EXPECT_NEAR(a.s, r / std::sqrt(kappa), 1e-12);
  EXPECT_NEAR(a.rayleigh, 0.6 / cR, 1e-12);
  // Fig. 4: supersonic edge, alpha0 = V/tan(theta) = 1.2 c1. On the surface
  // every wave arrives with the edge, x / alpha0; below it, the Mach front
  // x / alpha0 + y sqrt(1/c^2 - 1/alpha0^2).
  const Scene s4 = scene_from_preset("fig4");
  const double alpha0 = 1.2;
  const Arrivals b = predicted_arrivals(s4, 0.6, 0.0);
  EXPECT_NEAR(b.p, 0.5, 1e-9);
  EXPECT_NEAR(b.s, 0.5, 1e-9);
  EXPECT_NEAR(b.rayleigh, 0.5, 1e-9);
  const Arrivals c = predicted_arrivals(s4, 0.6, 0.2);
  EXPECT_NEAR(c.p, 0.6 / alpha0 + 0.2 * std::sqrt(1.0 - 1.0 / (alpha0 * alpha0)), 1e-9);
  EXPECT_NEAR(c.s, 0.6 / alpha0 + 0.2 * std::sqrt(1.0 / kappa - 1.0 / (alpha0 * alpha0)), 1e-9);
}

TEST(Receivers, TraceIsQuietBeforeThePArrival) {
  // Causality, checked on the solution: the explicit scheme's numerical
  // signal runs ahead of c1, but what arrives before the P time is tiny.
  Scene s = coarse_fig2(1.0);
  s.receivers = {{0.6, 0.3}};
  Simulation sim(s);
  ReceiverTraces traces(s);
  while (!sim.finished()) {
    sim.step();
    traces.record(sim);
  }
  const double tp = traces.arrivals()[0].p;
  double before = 0, after = 0;
  for (std::size_t k = 0; k < traces.t().size(); ++k) {
    const double v = std::abs(traces.values(1)[k]);
    (traces.t()[k] < 0.9 * tp ? before : after) = std::max(traces.t()[k] < 0.9 * tp ? before : after, v);
  }
  EXPECT_GT(after, 0.0);
  EXPECT_LT(before, 1e-3 * after) << "before " << before << " after " << after;
}

TEST(Receivers, RecordedInTheRunFile) {
  Scene s = coarse_fig2(0.3);
  s.receivers = {{0.3, 0.1}, {0.5, 0.0}};
  s.output.receiver_fields = {"sigma_xy"};
  const fs::path file = temp_dir() / "run.h5";
  RunOptions options;
  options.output = file.string();
  std::vector<double> t, v;
  options.after_step = [&](const Simulation&, const RunRecorder& rec) {
    t = rec.receivers().t();
    v = rec.receivers().values(1);
  };
  const RunSummary summary = run_scene(s, options);
  const RunFile f = read_run_file(file.string());
  ASSERT_EQ(f.receiver_positions.size(), 2u);
  EXPECT_EQ(f.receiver_positions, s.receivers);
  ASSERT_EQ(f.receiver_fields, (std::vector<std::string>{"u", "v", "sigma_xy"}));
  EXPECT_EQ(f.receiver_t, t);
  EXPECT_EQ(f.receiver_values[1], v);
  EXPECT_EQ(f.receiver_t.size(), static_cast<std::size_t>(summary.steps));
  const Arrivals a = predicted_arrivals(s, 0.3, 0.1);
  EXPECT_DOUBLE_EQ(f.receiver_arrival_p[0], a.p);
  EXPECT_DOUBLE_EQ(f.receiver_arrival_s[0], a.s);
  EXPECT_DOUBLE_EQ(f.receiver_arrival_r[0], a.rayleigh);
  const auto j = summary_to_json(summary);
  ASSERT_EQ(j["receivers"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["receivers"][1]["arrival_P"].get<double>(), 0.5);
}

TEST(Receivers, BatchRunnerOption) {
  const fs::path d = temp_dir();
  auto run = [&](const std::string& args) {
    const std::string cmd = std::string(INDENTLAB_BATCH_EXE) + " " + args + " > " + (d / "out").string() +
                            " 2> " + (d / "err").string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  const std::string base = "--preset fig2 --set grid.dx=0.02 --set time.t_end=0.2 "
                           "--set output.snapshot_interval=0 --quiet ";
  ASSERT_EQ(
      run(base + "--receiver 0.5,0.2 --receiver 0.3,0 --output " + (d / "r.h5").string() + " --summary -"), 0)
      << slurp(d / "err");
  const auto j = nlohmann::json::parse(slurp(d / "out"));
  ASSERT_EQ(j["receivers"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["receivers"][0]["x"].get<double>(), 0.5);
  EXPECT_NEAR(j["receivers"][0]["arrival_P"].get<double>(), std::hypot(0.5, 0.2), 1e-12);
  const RunFile f = read_run_file((d / "r.h5").string());
  EXPECT_EQ(f.receiver_positions.size(), 2u);
  EXPECT_EQ(run(base + "--receiver 0.5"), 2);
  EXPECT_NE(slurp(d / "err").find("--receiver"), std::string::npos) << slurp(d / "err");
  EXPECT_EQ(run(base + "--receiver 5,0"), 2);
  EXPECT_NE(slurp(d / "err").find("receivers[0]"), std::string::npos) << slurp(d / "err");
  EXPECT_EQ(run(base + "--set receivers=[[0.5,0.1]]"), 0) << slurp(d / "err");
}
