// Run time against error: Fig. 2 (subsonic), Fig. 4
// (supersonic) and the Fig. 7 parabola, both surface closures, h from d/25
// to d/1600. For each run: wall time, contact-speed error against (19),
// alpha0 or (P), and the contact-stress error on the window [0.25 X, 0.75 X]
// against (18) or the Cherepanov-Afanasev form. Writes CSV; plot with
// scripts/plot_bench.py. Also prints, per case and closure, the run time
// needed to reach a 0.1 % contact-speed error (log-log interpolation).
//
//   bench_accuracy [--out bench_accuracy.csv] [--max-n 1600] [--cases fig2,fig4,fig7]
//                  [--precision double|float] [--time-block T]   (T = 1: temporal blocking off,
//                  for comparing the errors with and without it; default 0, automatic)

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "indentlab/analytic.hpp"
#include "indentlab/diagnostics.hpp"
#include "indentlab/punch.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/stability.hpp"

using namespace indentlab;

namespace {

struct Row {
  std::string scene, scheme;
  int n = 0;
  double wall = 0, alpha = 0, alpha_error = 0, stress_error = 0;
};

double stress_reference(const std::string& name, const Scene& s, double x, double t) {
  const double kappa = s.material.kappa;
  if (name == "fig2") {
    const double alpha = *analytic::wedge_alpha(kappa, s.punch.tan_theta, s.motion.V);
    return analytic::wedge_stress(kappa, s.punch.tan_theta, alpha, x, t);
  }
  if (name == "fig7") {
    const auto ref = *analytic::parabola_reference(kappa, s.punch.b, s.motion.a);
    const double r = ref.alpha * ref.alpha - (x / t) * (x / t);
    return r > 0 ? -ref.B * t * std::sqrt(r) : 0.0;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

Row run_case(const std::string& name, SurfaceScheme scheme, int n, Precision precision, int time_block) {
  Scene s = scene_from_preset(name);
  s.grid.dx = 1.0 / n;
  s.scheme.surface = scheme;
  s.scheme.precision = precision;
  s.scheme.threads = 1; // one core: comparable times, no scheduling noise
  s.output.snapshot_interval = 0;
  const double ref = *reference_contact_speed(s);
  // The domain just holds what is measured: clamped far boundaries placed so
  // that no reflection reaches the surface region x <= X before t_end
  // (2 depth > c1 t_end, 2 width - X > c1 t_end); the active region skips
  // what waves have not reached.
  const double t_end = s.time.t_end, X_end = ref * t_end;
  s.boundary.far = FarBoundary::Fixed;
  s.grid.depth = 0.55 * t_end + 0.05;
  const double X0 = Punch(s).geometric_edge(t_end); // the contact region's bound
  s.grid.width = std::max(X0 + 4 * s.grid.dx, 0.5 * (t_end + X_end)) + 0.1;
  sbp_courant_limit(s.material.kappa); // computed once per kappa, outside the timing
  Row row;
  row.scene = name;
  row.scheme = to_string(scheme);
  row.n = n;
  const auto start = std::chrono::steady_clock::now();
  Simulation sim(s);
  sim.set_time_block(time_block);
  RunRecorder rec(sim, "");
  // Temporal blocking on (SBP closure; the paper's steps one by one):
  // results identical to step() (tests/solver/test_blocking.cpp).
  sim.advance(sim.steps(), [&] { rec.record(sim); });
  row.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const RunSummary sum = rec.summary(sim, row.wall);
  row.alpha = sum.contact_speed;
  row.alpha_error = std::abs(sum.contact_speed - ref) / ref;
  const double t = sim.stress_time(), X = ref * t;
  double e2 = 0, norm = 0;
  int count = 0;
  for (int i = 1; i < sim.nx(); ++i) {
    const double x = i * s.grid.dx;
    if (x < 0.25 * X || x > 0.75 * X) continue;
    const double r = stress_reference(name, s, x, t);
    e2 += (sim.surface().sigma_yy[i] - r) * (sim.surface().sigma_yy[i] - r);
    norm += r * r;
    ++count;
  }
  row.stress_error = count > 0 && norm > 0 ? std::sqrt(e2 / norm) : std::numeric_limits<double>::quiet_NaN();
  return row;
}

// Time to reach a target error, interpolating log(time) against log(error)
// between the first resolution below the target and the one before it.
double time_to_reach(const std::vector<Row>& rows, double target) {
  for (size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].alpha_error <= target && rows[k - 1].alpha_error > target) {
      const double a = std::log(rows[k - 1].alpha_error), b = std::log(rows[k].alpha_error);
      const double w = (std::log(target) - a) / (b - a);
      return std::exp((1 - w) * std::log(rows[k - 1].wall) + w * std::log(rows[k].wall));
    }
    if (k == 1 && rows[0].alpha_error <= target) return rows[0].wall;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

} // namespace

int main(int argc, char** argv) {
  std::string out = "bench_accuracy.csv", cases = "fig2,fig4,fig7";
  int max_n = 1600, time_block = 0;
  Precision precision = Precision::Double;
  for (int k = 1; k + 1 < argc; k += 2) {
    if (!std::strcmp(argv[k], "--out"))
      out = argv[k + 1];
    else if (!std::strcmp(argv[k], "--max-n"))
      max_n = std::atoi(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--cases"))
      cases = argv[k + 1];
    else if (!std::strcmp(argv[k], "--time-block"))
      time_block = std::atoi(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--precision"))
      precision = !std::strcmp(argv[k + 1], "float") ? Precision::Float : Precision::Double;
  }
  std::ofstream csv(out);
  csv << "scene,scheme,precision,n,h,wall_seconds,alpha,alpha_error,stress_error\n";
  std::stringstream list(cases);
  std::string name;
  std::printf("%-5s %-6s %5s %10s %12s %12s %12s\n", "case", "scheme", "d/h", "wall [s]", "alpha",
              "alpha err", "stress err");
  while (std::getline(list, name, ',')) {
    std::vector<std::vector<Row>> per_scheme;
    for (SurfaceScheme scheme : {SurfaceScheme::Paper, SurfaceScheme::Sbp}) {
      std::vector<Row> rows;
      for (int n = 25; n <= max_n; n *= 2) {
        const Row r = run_case(name, scheme, n, precision, time_block);
        rows.push_back(r);
        std::printf("%-5s %-6s %5d %10.4f %12.7f %12.3e %12.3e\n", r.scene.c_str(), r.scheme.c_str(), r.n,
                    r.wall, r.alpha, r.alpha_error, r.stress_error);
        std::fflush(stdout);
        csv << r.scene << "," << r.scheme << "," << to_string(precision) << "," << r.n << "," << 1.0 / r.n
            << "," << r.wall << "," << r.alpha << "," << r.alpha_error << "," << r.stress_error << "\n";
      }
      per_scheme.push_back(rows);
    }
    const double tp = time_to_reach(per_scheme[0], 1e-3), ts = time_to_reach(per_scheme[1], 1e-3);
    std::printf("%s: time to 0.1 %% contact-speed error: paper %.4g s, sbp %.4g s, ratio %.4g\n",
                name.c_str(), tp, ts, tp / ts);
  }
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
