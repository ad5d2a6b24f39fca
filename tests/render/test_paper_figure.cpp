// indentlab-batch --preset figN --paper-figure DIR (paper_figure.hpp): the
// CSV's columns against the run files' surface histories (HDF5, read back),
// the curves against what the physics fixes independently of the code (the
// punch face under contact, (18) and (P) on [0.25 X, 0.75 X], the exact
// supersonic surface), the contact speeds of the accuracy-first grids within
// 0.1 % of their references, and the PNG/SVG written. Label render (PNGs are
// drawn offscreen).

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "indentlab/analytic.hpp"
#include "indentlab/output.hpp"
#include "indentlab/ui/offscreen.hpp"

namespace fs = std::filesystem;
using namespace indentlab;

namespace {

struct Csv {
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> col; ///< empty fields are NaN
};

Csv read_csv(const fs::path& path) {
  Csv c;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');)
    c.header.push_back(h);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    size_t start = 0;
    for (size_t k = 0; k <= line.size(); ++k)
      if (k == line.size() || line[k] == ',') {
        f.push_back(line.substr(start, k - start));
        start = k + 1;
      }
    EXPECT_EQ(f.size(), c.header.size()) << line;
    for (size_t k = 0; k < c.header.size() && k < f.size(); ++k)
      c.col[c.header[k]].push_back(f[k].empty() ? NAN : std::stod(f[k]));
  }
  return c;
}

fs::path out_root() {
  const fs::path p = fs::path(INDENTLAB_RENDER_OUT_DIR) / "paper";
  fs::create_directories(p);
  return p;
}

/// Run the batch; returns the parsed --summary.
nlohmann::json make_figure(const std::string& preset, const fs::path& dir, const std::string& extra = "") {
  fs::remove_all(dir);
  const fs::path summary = dir.string() + ".json";
  const std::string cmd = std::string(INDENTLAB_BATCH_EXE) + " --preset " + preset + " --paper-figure " +
                          dir.string() + " --quiet --summary " + summary.string() + " " + extra;
  const int rc = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << cmd;
  std::ifstream in(summary);
  return nlohmann::json::parse(in);
}

/// Row of the run file whose time is t (to 1e-9), or -1.
int row_at(const RunFile& f, double t) {
  for (size_t k = 0; k < f.t.size(); ++k)
    if (std::fabs(f.t[k] - t) < 1e-9) return static_cast<int>(k);
  return -1;
}

/// Every run column of the CSV equals the run file's surface history at the
/// time: v at t, sigma_yy at t + lag (the default closure's stress refers to
/// t - dt). Exact step times: to the CSV's 10 digits.
void expect_columns_match_run(const Csv& csv, const fs::path& h5, const std::string& tag, double lag) {
  const RunFile f = read_run_file(h5.string());
  ASSERT_EQ(csv.col.at("x").size(), f.x.size());
  for (size_t i = 0; i < f.x.size(); ++i)
    EXPECT_NEAR(csv.col.at("x")[i], f.x[i], 1e-12);
  for (const double t : {0.5, 1.0}) {
    const std::string ts = t == 0.5 ? "t0.5" : "t1";
    const int kv = row_at(f, t), ks = row_at(f, t + lag);
    ASSERT_GE(kv, 0) << "no step at t = " << t;
    ASSERT_GE(ks, 0) << "no step at t = " << t + lag;
    const auto& v = csv.col.at("v" + tag + "_" + ts);
    const auto& s = csv.col.at("sigma_yy" + tag + "_" + ts);
    for (int i = 0; i < f.nx; ++i) {
      const size_t iv = static_cast<size_t>(kv) * f.nx + i, is = static_cast<size_t>(ks) * f.nx + i;
      EXPECT_NEAR(v[i], f.v[iv], 1e-9 * std::fabs(f.v[iv]) + 1e-15) << ts << " i = " << i;
      EXPECT_NEAR(s[i], f.sigma_yy[is], 1e-9 * std::fabs(f.sigma_yy[is]) + 1e-15) << ts << " i = " << i;
    }
  }
}

double lag_of(const nlohmann::json& run) {
  return run["dt"].get<double>();
} // SBP closure: one step

/// max |num - ref| / max |ref| on the nodes of [0.25 X, 0.75 X].
double window_error(const std::vector<double>& x, const std::vector<double>& num,
                    const std::vector<double>& ref, double X) {
  double e = 0, s = 0;
  for (size_t i = 0; i < x.size(); ++i)
    if (x[i] >= 0.25 * X && x[i] <= 0.75 * X) {
      e = std::max(e, std::fabs(num[i] - ref[i]));
      s = std::max(s, std::fabs(ref[i]));
    }
  return e / s;
}

void expect_figure_files(const fs::path& dir, const std::string& name) {
  const ui::RgbaImage img = ui::read_png((dir / (name + ".png")).string());
  EXPECT_EQ(img.width, 1200);
  EXPECT_EQ(img.height, 620);
  EXPECT_GT(ui::distinct_colours(img), 50);
  std::ifstream in(dir / (name + ".svg"));
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find("c1 t/d = 0.5\""), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

} // namespace

TEST(PaperFigure, Fig2MatchesRunFileAnd18) {
  const fs::path dir = out_root() / "fig2";
  const auto j = make_figure("fig2", dir);
  ASSERT_EQ(j["runs"].size(), 1u);
  const auto& run = j["runs"][0];
  // The accuracy-first grid meets its criterion: alpha within 0.1 % of (19).
  EXPECT_LT(std::fabs(run["contact_speed_error"].get<double>()), 1e-3);
  EXPECT_FALSE(run["interpolated_in_time"].get<bool>());
  const Csv csv = read_csv(dir / "fig2.csv");
  expect_columns_match_run(csv, dir / "fig2.h5", "", lag_of(run));
  const auto& x = csv.col.at("x");
  const double kappa = 0.3, tan_theta = 0.1, V = 0.0273861;
  const double alpha = *analytic::wedge_alpha(kappa, tan_theta, V);
  for (const double t : {0.5, 1.0}) {
    const std::string ts = t == 0.5 ? "t0.5" : "t1";
    const auto& v = csv.col.at("v_" + ts);
    const auto& s = csv.col.at("sigma_yy_" + ts);
    const auto& ref = csv.col.at("sigma_yy_ref18_" + ts);
    // Under the punch the surface is the punch face: v(0, 0, t) = p(t) = V t.
    EXPECT_NEAR(v[0], V * t, 1e-12);
    for (size_t i = 1; i < x.size(); ++i)
      EXPECT_NEAR(ref[i], analytic::wedge_stress(kappa, tan_theta, alpha, x[i], t), 1e-9);
    EXPECT_TRUE(std::isnan(ref[0])); // (18) is singular at the tip
    // (18) on [0.25 X, 0.75 X] at d/100: measured 2.26 % at t = 0.5 (five
    // nodes in the window) and 0.80 % at t = 1 (second order in h / X).
    EXPECT_LT(window_error(x, s, ref, alpha * t), t == 0.5 ? 0.03 : 0.01) << ts;
  }
  EXPECT_NE(j["caption"].get<std::string>().find("0.1883912"), std::string::npos);
  EXPECT_NE(j["footnotes"][0].get<std::string>().find("0.207"), std::string::npos);
  expect_figure_files(dir, "fig2");
}

TEST(PaperFigure, Fig5HasTheAdhesiveAndSmoothRuns) {
  const fs::path dir = out_root() / "fig5";
  const auto j = make_figure("fig5", dir);
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["runs"][0]["label"], "adhesive");
  EXPECT_EQ(j["runs"][1]["label"], "smooth");
  EXPECT_TRUE(j["runs"][0]["contact_speed_reference"].is_null());
  EXPECT_LT(std::fabs(j["runs"][1]["contact_speed_error"].get<double>()), 1e-3);
  const Csv csv = read_csv(dir / "fig5.csv");
  expect_columns_match_run(csv, dir / "fig5.h5", "_adhesive", lag_of(j["runs"][0]));
  expect_columns_match_run(csv, dir / "fig5_smooth.h5", "_smooth", lag_of(j["runs"][1]));
  // (18) only for the smooth run: measured 0.09 % at d/200.
  const double alpha = *analytic::wedge_alpha(1.0 / 3.0, 0.1, 0.034641);
  EXPECT_LT(
      window_error(csv.col.at("x"), csv.col.at("sigma_yy_smooth_t1"), csv.col.at("sigma_yy_ref18_t1"), alpha),
      0.002);
  // Adhesion slows the edge (Bedding-Willis; docs/method.md section 4.6: ratio 0.949).
  EXPECT_LT(j["runs"][0]["contact_speed"].get<double>(), 0.96 * j["runs"][1]["contact_speed"].get<double>());
  expect_figure_files(dir, "fig5");
}

TEST(PaperFigure, Fig7MatchesRelationP) {
  const fs::path dir = out_root() / "fig7";
  const auto j = make_figure("fig7", dir);
  const auto& run = j["runs"][0];
  EXPECT_LT(std::fabs(run["contact_speed_error"].get<double>()), 1e-3);
  const Csv csv = read_csv(dir / "fig7.csv");
  expect_columns_match_run(csv, dir / "fig7.h5", "", lag_of(run));
  const auto p = *analytic::parabola_reference(0.3, 0.4, 0.05);
  const auto& x = csv.col.at("x");
  for (const double t : {0.5, 1.0}) {
    const std::string ts = t == 0.5 ? "t0.5" : "t1";
    EXPECT_NEAR(csv.col.at("v_" + ts)[0], 0.05 * t * t / 2, 1e-12); // p = a t^2 / 2 under contact
    const auto& ref = csv.col.at("sigma_yy_refP_" + ts);
    for (size_t i = 0; i < x.size(); ++i) {
      const double xi = x[i] / t;
      EXPECT_NEAR(ref[i], xi < p.alpha ? -p.B * t * std::sqrt(p.alpha * p.alpha - xi * xi) : 0.0, 1e-9);
    }
    // Measured 0.18 % at t = 1, d/100.
    EXPECT_LT(window_error(x, csv.col.at("sigma_yy_" + ts), ref, p.alpha * t), 0.004) << ts;
  }
  EXPECT_NE(j["footnotes"][0].get<std::string>().find("0.22"), std::string::npos);
}

TEST(PaperFigure, Fig4SurfaceIsExactOutsideAndUnderThePunch) {
  const fs::path dir = out_root() / "fig4";
  const auto j = make_figure("fig4", dir);
  EXPECT_LT(std::fabs(j["runs"][0]["contact_speed_error"].get<double>()), 1e-3);
  const Csv csv = read_csv(dir / "fig4.csv");
  expect_columns_match_run(csv, dir / "fig4.h5", "", lag_of(j["runs"][0]));
  // Supersonic: v = V t - x tan(theta) under the punch, at rest outside (docs/method.md section 4.2).
  const auto& x = csv.col.at("x");
  for (const double t : {0.5, 1.0}) {
    const std::string ts = t == 0.5 ? "t0.5" : "t1";
    const auto& v = csv.col.at("v_" + ts);
    const auto& ref = csv.col.at("v_ref_" + ts);
    const double X0 = 0.12 * t / 0.1;
    for (size_t i = 0; i < x.size(); ++i) {
      EXPECT_NEAR(ref[i], std::max(0.0, 0.12 * t - 0.1 * x[i]), 1e-12);
      // Under the punch nodal contact makes v = f exactly; outside, the
      // discrete stencil leaks a little ahead of the edge: measured 1.8e-5 d
      // at the first node outside (d/50), falling about fivefold per node.
      EXPECT_NEAR(v[i], ref[i], x[i] < X0 - 1e-9 ? 1e-12 : 5e-5) << ts << " x = " << x[i];
    }
  }
}

TEST(PaperFigure, TimesBetweenStepsAreInterpolated) {
  // c1 dt/h = 0.45 at d/100: dt = 0.0045 does not divide 0.5.
  const fs::path dir = out_root() / "fig2_interp";
  const auto j = make_figure("fig2", dir, "--set grid.courant=0.45");
  const auto& run = j["runs"][0];
  ASSERT_TRUE(run["interpolated_in_time"].get<bool>());
  EXPECT_NE(j["caption"].get<std::string>().find("interpolated linearly in time"), std::string::npos);
  const RunFile f = read_run_file((dir / "fig2.h5").string());
  const Csv csv = read_csv(dir / "fig2.csv");
  const double dt = run["dt"].get<double>();
  for (const double t : {0.5, 1.0}) {
    const std::string ts = t == 0.5 ? "t0.5" : "t1";
    // v: between the steps around t; sigma_yy: around t + dt.
    for (const auto& [name, target, hist] :
         {std::tuple{"v_", t, &f.v}, std::tuple{"sigma_yy_", t + dt, &f.sigma_yy}}) {
      size_t k = 0;
      while (k < f.t.size() && f.t[k] < target)
        ++k;
      ASSERT_TRUE(k > 0 && k < f.t.size());
      const double w = (target - f.t[k - 1]) / (f.t[k] - f.t[k - 1]);
      ASSERT_GT(w, 1e-6);
      ASSERT_LT(w, 1 - 1e-6);
      const auto& col = csv.col.at(std::string(name) + ts);
      for (int i = 0; i < f.nx; ++i) {
        const double a = (*hist)[(k - 1) * f.nx + i], b = (*hist)[k * f.nx + i];
        EXPECT_NEAR(col[i], a + w * (b - a), 1e-9 * std::fabs(a) + 1e-14) << name << ts << " i = " << i;
      }
    }
    EXPECT_NEAR(csv.col.at("v_" + ts)[0], 0.0273861 * t, 1e-12); // linear in t under the punch: exact
  }
}

TEST(PaperFigure, RefusesWhatIsNotAPaperFigure) {
  for (const std::string args :
       {"--preset fig5_smooth --paper-figure out_x", "--preset nope --paper-figure out_x",
        "scene.json --paper-figure out_x", "--preset fig2 --paper-figure out_x --output a.h5"}) {
    const std::string cmd = std::string(INDENTLAB_BATCH_EXE) + " " + args + " 2>/dev/null";
    const int rc = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 2) << args;
  }
}
