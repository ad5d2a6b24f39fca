// Axisymmetric views, offscreen: the (r, z) section
// mirrored about the axis and the solid revolved over 270 degrees with a
// quarter cut away (ui::RevolvedScene), and their headless export. Checked
// against geometry the code does not produce itself: the mirror symmetry of
// the section's pixels, the grid revolved (radii, angles, bounds, counts),
// and what can be seen of a solid with a quarter cut away.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include "indentlab/frame.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/ui/field_scene.hpp"
#include "indentlab/ui/field_style.hpp"
#include "indentlab/ui/frame_export.hpp"
#include "indentlab/ui/offscreen.hpp"
#include "indentlab/ui/revolved_scene.hpp"
#include "indentlab/ui/surface_plots.hpp"

#include "support/image_match.hpp"

namespace fs = std::filesystem;
using namespace indentlab;
using namespace indentlab::ui;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// A cone pressed into the r-z half-space: 51 x 41 nodes (h = 0.02).
Scene small_cone() {
  Scene s;
  s.geometry = Geometry::Axisymmetric;
  s.punch.shape = PunchShape::Cone;
  s.punch.tan_theta = 0.2;
  s.motion.V = 0.05;
  s.grid.dx = 0.02;
  s.grid.width = 1.0;
  s.grid.depth = 0.8;
  s.time.t_end = 0.6;
  s.boundary.layer_cells = 8;
  s.scheme.threads = 1;
  return s;
}

Frame run_frame(const Scene& scene, FieldKind field, int steps) {
  Simulation sim(scene);
  for (int k = 0; k < steps; ++k)
    sim.step();
  Frame f;
  fill_frame(sim, field, f);
  return f;
}

int channel(const RgbaImage& im, int x, int y, int c) {
  return im.rgba[(static_cast<size_t>(y) * static_cast<size_t>(im.width) + static_cast<size_t>(x)) * 4 +
                 static_cast<size_t>(c)];
}

struct Asymmetry {
  double mean_abs = 0;  // per channel, 0..255
  double differing = 0; // fraction of pixels with a channel off by > 24
};

/// How far an image is from its mirror image about the vertical centre line.
Asymmetry mirror_asymmetry(const RgbaImage& im) {
  Asymmetry a;
  long n = 0, off = 0;
  double sum = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width / 2; ++x) {
      int worst = 0;
      for (int c = 0; c < 3; ++c) {
        const int d = std::abs(channel(im, x, y, c) - channel(im, im.width - 1 - x, y, c));
        sum += d;
        worst = std::max(worst, d);
      }
      off += worst > 24;
      ++n;
    }
  a.mean_abs = sum / (3.0 * static_cast<double>(n));
  a.differing = static_cast<double>(off) / static_cast<double>(n);
  return a;
}

ViewOptions plain_section() {
  ViewOptions v;
  v.show_colour_bar = false; // the bar and the label sit on one side
  v.show_time_label = false;
  v.show_wavefronts = false; // their labels too
  v.show_rayleigh = false;
  return v;
}

std::string batch() {
  return INDENTLAB_BATCH_EXE;
}
int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
const image_match::Baselines kBaselines{INDENTLAB_BASELINE_DIR, INDENTLAB_RENDER_OUT_DIR};

fs::path out_dir() {
  return kBaselines.out_dir();
}

} // namespace

// The section at -r is the half-plane theta + pi: u_r there is the u_r at r
// (the plane solver's u is odd instead). The picture is its own mirror image.
TEST(AxisymRender, MirroredSectionIsSymmetricAboutTheAxis) {
  Frame f = run_frame(small_cone(), FieldKind::U, 40);
  ASSERT_EQ(f.geometry, Geometry::Axisymmetric);
  float umax = 0;
  for (float v : f.values)
    umax = std::max(umax, std::fabs(v));
  ASSERT_GT(umax, 1e-6f) << "no field to see";
  OffscreenRenderer r(640, 360, "osmesa");
  FieldScene scene;
  scene.attach(r.window());
  scene.update(f, plain_section());
  const RgbaImage axisym = r.render();
  const Asymmetry a = mirror_asymmetry(axisym);
  EXPECT_LT(a.mean_abs, 0.5);
  EXPECT_LT(a.differing, 0.002);
  // Control: the same values read as plane strain (u odd) are not symmetric.
  f.geometry = Geometry::Plane;
  scene.update(f, plain_section());
  const Asymmetry p = mirror_asymmetry(r.render());
  EXPECT_GT(p.differing, 0.02) << "the check cannot tell an odd mirror from an even one";
  std::printf("mirror asymmetry: axisymmetric mean %.3f, differing %.5f; read as plane (u odd) mean %.3f, "
              "differing %.4f\n",
              a.mean_abs, a.differing, p.mean_abs, p.differing);
}

// The revolved solid is the sampled grid revolved about the axis over 0..270
// degrees: every point at a node's radius and depth, none in the quarter
// 270..360, both cut faces and the rims there, the counts of the boundary.
TEST(AxisymRender, RevolvedSolidIsTheGridRevolvedOver270Degrees) {
  const Scene scene = small_cone();
  const Frame f = run_frame(scene, FieldKind::SigmaTT, 30);
  RevolvedScene rs;
  rs.update(f, ViewOptions{});
  const auto pts = rs.solid_points();
  const auto val = rs.solid_scalars();
  const double h = f.h, R = (f.nx - 1) * h, D = (f.ny - 1) * h;
  const long NR = f.nx, NZ = f.ny, rings = RevolvedScene::kSegments + 1; // 51, 41 < kMaxSamples: every node
  ASSERT_EQ(static_cast<long>(pts.size()), 2 * NR * NZ + rings * NR + rings * NZ);
  ASSERT_EQ(val.size(), pts.size());
  double vmax = 0;
  for (double v : f.v)
    vmax = std::max(vmax, std::fabs(v));
  // VTK stores the points in float: positions to ~1e-7 relative.
  constexpr double eps = 1e-6;
  std::array<double, 6> b{1e9, -1e9, 1e9, -1e9, 1e9, -1e9};
  std::set<long> angles_at_rim;
  long checked = 0;
  for (size_t k = 0; k < pts.size(); ++k) {
    const auto& p = pts[k];
    for (int c = 0; c < 3; ++c) {
      b[2 * c] = std::min(b[2 * c], p[c]);
      b[2 * c + 1] = std::max(b[2 * c + 1], p[c]);
    }
    const double rho = std::hypot(p[0], p[1]);
    const double i = rho / h;
    ASSERT_NEAR(i, std::round(i), 1e-4) << "point " << k << " is not at a node's radius";
    ASSERT_LE(rho, R + eps);
    ASSERT_GE(p[2], -D - eps);
    ASSERT_LE(p[2], vmax + eps);
    if (rho > eps) {
      double deg = std::atan2(p[1], p[0]) * 180 / kPi;
      if (deg < -1e-6) deg += 360;
      ASSERT_LE(deg, 270 + 1e-6) << "point " << k << " in the quarter cut away";
      if (std::fabs(rho - R) < eps) angles_at_rim.insert(std::lround(deg * 1000));
    }
    // The colour is the value of the (r, z) node, whatever the angle.
    // The free surface is displaced by u_z; the other rows are at z_j = j h.
    const int ii = static_cast<int>(std::lround(i));
    const bool surface = std::fabs(p[2] + f.v[static_cast<size_t>(ii)]) < eps;
    const int jj = surface ? 0 : static_cast<int>(std::lround(-p[2] / h));
    if (!surface) {
      ASSERT_NEAR(-p[2] / h, jj, 1e-4) << "point " << k << " is not at a node's depth";
    }
    ASSERT_EQ(val[k], f.values[static_cast<size_t>(jj * f.nx + ii)]) << "point " << k;
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<long>(pts.size()));
  // The rim holds every 5 degrees from 0 to 270, both ends included.
  EXPECT_EQ(static_cast<long>(angles_at_rim.size()), rings);
  EXPECT_EQ(*angles_at_rim.begin(), 0);
  EXPECT_EQ(*angles_at_rim.rbegin(), 270000);
  EXPECT_NEAR(b[0], -R, eps); // theta = 180
  EXPECT_NEAR(b[1], R, eps);  // theta = 0
  EXPECT_NEAR(b[2], -R, eps); // theta = 270
  EXPECT_NEAR(b[3], R, eps);  // theta = 90
  EXPECT_NEAR(b[4], -D, eps);
  EXPECT_EQ(rs.solid_cells(), 2 * (NR - 1) * (NZ - 1) + RevolvedScene::kSegments * ((NR - 1) + (NZ - 1)));
}

// The topology is built once per grid: later frames write points and scalars.
TEST(AxisymRender, RevolvedTopologyIsReusedBetweenFrames) {
  const Scene scene = small_cone();
  Simulation sim(scene);
  RevolvedScene rs;
  Frame f;
  std::vector<float> first;
  for (int k = 0; k < 3; ++k) {
    for (int s = 0; s < 10; ++s)
      sim.step();
    fill_frame(sim, FieldKind::V, f);
    rs.update(f, ViewOptions{});
    if (k == 0) first = rs.solid_scalars();
  }
  EXPECT_EQ(rs.topology_builds(), 1);
  EXPECT_NE(rs.solid_scalars(), first) << "the scalars did not follow the frames";
  Scene finer = scene;
  finer.grid.dx = 0.01;
  fill_frame(Simulation(finer), FieldKind::V, f);
  rs.update(f, ViewOptions{});
  EXPECT_EQ(rs.topology_builds(), 2);
}

// What the camera sees through the cut: the interior of the solid. Values 1
// everywhere but on the free surface and the outer cylinder (0): the colour
// of 1 can only come from the cut faces, seen from the cut's side and hidden
// from the opposite side.
TEST(AxisymRender, QuarterCutShowsTheInteriorFromItsSideOnly) {
  Frame f = run_frame(small_cone(), FieldKind::SigmaYY, 0);
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i)
      f.values[static_cast<size_t>(j * f.nx + i)] = (j == 0 || i == f.nx - 1) ? 0.0f : 1.0f;
  ViewOptions v;
  v.follow_range = false;
  v.range_min = -1;
  v.range_max = 1;
  v.show_punch = false;
  v.show_colour_bar = false; // its orange end would count
  auto orange_fraction = [](const RgbaImage& im) {
    long n = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x)
        n += channel(im, x, y, 0) - channel(im, x, y, 2) > 60;
    return static_cast<double>(n) / (static_cast<double>(im.width) * im.height);
  };
  OffscreenRenderer r(640, 360, "osmesa");
  RevolvedScene rs;
  rs.attach(r.window());
  rs.update(f, v);
  const RgbaImage into_cut = r.render();
  rs.rotate(180, 0);
  const RgbaImage behind = r.render();
  const double seen = orange_fraction(into_cut), hidden = orange_fraction(behind);
  std::printf("interior colour: %.4f of the pixels looking into the cut, %.5f from behind\n", seen, hidden);
  EXPECT_GT(seen, 0.05) << "the cut faces are not seen";
  EXPECT_LT(hidden, 0.002) << "interior colour seen through the uncut side";
  if (seen <= 0.05 || hidden >= 0.002) {
    write_png(into_cut, (out_dir() / "revolved_into_cut.png").string());
    write_png(behind, (out_dir() / "revolved_behind.png").string());
  }
}

// Headless export of both views of an axisymmetric scene; the revolved view
// of a plane scene is refused naming --view.
TEST(AxisymRender, BatchExportsBothViews) {
  const std::string scene = " --set geometry=axisymmetric --set punch.shape=sphere --set punch.radius=1"
                            " --set motion.V=0.05 --set grid.dx=0.02 --set grid.width=1 --set grid.depth=0.8"
                            " --set time.t_end=0.2 --set boundary.layer_cells=8";
  for (const char* view : {"section", "revolved"}) {
    const fs::path dir = out_dir() / (std::string("axisym_") + view);
    fs::remove_all(dir);
    ASSERT_EQ(run(batch() + scene + " --frames " + dir.string() +
                  " --field sigma_tt --every 10 --size 320x180 --view " + view + " --quiet"),
              0)
        << view;
    const RgbaImage im = read_png((dir / "sigma_tt_00010.png").string());
    ASSERT_EQ(im.width, 320);
    std::set<unsigned> colours;
    for (size_t k = 0; k + 3 < im.rgba.size(); k += 4)
      colours.insert(unsigned(im.rgba[k]) << 16 | unsigned(im.rgba[k + 1]) << 8 | im.rgba[k + 2]);
    EXPECT_GT(colours.size(), 100u) << view << ": blank frame?";
  }
  const std::string log = (out_dir() / "axisym_bad_view.log").string();
  EXPECT_EQ(run(batch() + " --preset fig2 --frames " + (out_dir() / "bad_view").string() +
                " --view revolved 2> " + log),
            2);
  EXPECT_EQ(
      run(batch() + scene + " --frames " + (out_dir() / "bad_view").string() + " --view sideways 2>> " + log),
      2);
  std::FILE* fl = std::fopen(log.c_str(), "r");
  ASSERT_NE(fl, nullptr);
  char buf[2048] = {};
  const size_t n = std::fread(buf, 1, sizeof buf - 1, fl);
  std::fclose(fl);
  const std::string msg(buf, n);
  EXPECT_NE(msg.find("--view: revolved needs geometry = axisymmetric"), std::string::npos) << msg;
  EXPECT_NE(msg.find("--view: 'sideways' is not a view"), std::string::npos) << msg;
}

namespace {

/// A frame of the surface only: nx nodes at spacing h, the punch at depth p.
Frame surface_frame(Geometry g, double p, double h = 0.01, int nx = 101) {
  Frame f;
  f.geometry = g;
  f.nx = nx;
  f.ny = 1;
  f.h = h;
  f.t = 1;
  f.penetration = p;
  f.values.assign(static_cast<size_t>(nx), 0.0f);
  for (auto* v : {&f.sigma_yy, &f.v, &f.u, &f.face})
    v->assign(static_cast<size_t>(nx), 0.0);
  return f;
}

} // namespace

// The exporter's plots layout draws the GUI's quasi-static references
// (ui::AxisymReference): here against Hertz's and Sneddon's formulas written
// out (E* = 4 kappa (1 - kappa), docs/method.md section 6.3), for the curves
// the charts hold; none for adhesive contact and plane strain.
TEST(AxisymRender, ExportedPlotsOverlayHertzAndSneddon) {
  const double kappa = 0.3, Estar = 4 * kappa * (1 - kappa), pi = kPi;
  Scene s;
  s.geometry = Geometry::Axisymmetric;
  s.material.kappa = kappa;
  s.punch.shape = PunchShape::Parabola; // Hertz with R = 1/(2b)
  s.punch.b = 0.4;
  s.motion.V = 0.01;
  s.time.t_end = 2;
  const double R = 1 / (2 * s.punch.b), p = 0.012, h = 0.01;
  {
    SurfacePlots plots;
    plots.set_scene(s);
    plots.update(surface_frame(Geometry::Axisymmetric, p, h), {}, {}, s.time.t_end);
    const double a = std::sqrt(R * p), p0 = 2 * Estar * a / (pi * R);
    const auto stress = plots.stress_reference();
    ASSERT_GT(stress.size(), 100u);
    int inside = 0;
    double rmin = 1e9, rmax = -1e9;
    for (const auto& q : stress) {
      const double r = std::fabs(q[0]);
      const double hertz = r < a ? -p0 * std::sqrt(1 - r * r / (a * a)) : 0.0;
      ASSERT_NEAR(q[1], hertz, 1e-12 * p0) << "r = " << q[0];
      inside += r < a;
      rmin = std::min(rmin, q[0]);
      rmax = std::max(rmax, q[0]);
    }
    EXPECT_GT(inside, 50);
    EXPECT_NEAR(rmin, -2 * a, 1e-12); // both sides of the axis, out to 2 a
    EXPECT_NEAR(rmax, 2 * a, 1e-12);
    // a(t) = sqrt(R V t) of the prescribed p = V t, over the whole run.
    const auto radius = plots.radius_reference();
    ASSERT_GT(radius.size(), 100u);
    EXPECT_NEAR(radius.back()[0], s.time.t_end, 1e-12);
    for (const auto& q : radius)
      ASSERT_NEAR(q[1], std::sqrt(R * s.motion.V * q[0]), 1e-12) << "t = " << q[0];
    const auto titles = plots.titles();
    EXPECT_EQ(titles[0], "sigma_zz(r, 0, t), Hertz dashed");
    EXPECT_EQ(titles[2], "contact radius a(t), Hertz dashed");
  }
  {
    // The cone h = r tan_theta: a = 2 p / (pi tan_theta), pressure
    // (E* tan_theta / 2) arccosh(a / r), no point on the (singular) tip.
    Scene c = s;
    c.punch.shape = PunchShape::Cone;
    c.punch.tan_theta = 0.25;
    SurfacePlots plots;
    plots.set_scene(c);
    plots.update(surface_frame(Geometry::Axisymmetric, p, h), {}, {}, c.time.t_end);
    const double a = 2 * p / (pi * c.punch.tan_theta);
    int inside = 0;
    for (const auto& q : plots.stress_reference()) {
      const double r = std::fabs(q[0]);
      ASSERT_GT(r, 0) << "a point on the tip";
      const double sneddon = r < a ? -0.5 * Estar * c.punch.tan_theta * std::acosh(a / r) : 0.0;
      ASSERT_NEAR(q[1], sneddon, 1e-12 * Estar) << "r = " << q[0];
      inside += r < a;
    }
    EXPECT_GT(inside, 50);
    for (const auto& q : plots.radius_reference())
      ASSERT_NEAR(q[1], 2 * c.motion.V * q[0] / (pi * c.punch.tan_theta), 1e-12) << "t = " << q[0];
    EXPECT_EQ(plots.titles()[0], "sigma_zz(r, 0, t), Sneddon dashed");
  }
  {
    // An impact (exact cap: Hertz with its R): a(t) of the punch's own p(t).
    Scene m = s;
    m.punch.shape = PunchShape::Sphere;
    m.punch.radius = 1.5;
    m.motion.kind = MotionKind::Impact;
    m.motion.mass = 1;
    m.motion.V0 = 0.01;
    SurfacePlots plots(true);
    plots.set_scene(m);
    EXPECT_TRUE(plots.radius_reference().empty()) << "p(t) is not known before the run";
    const std::vector<double> t{0, 0.5, 1.0, 1.5}, pen{0, 0.004, 0.006, -0.001}, P{0, 0.1, 0.2, 0};
    plots.update_punch(t, pen, P, 0, m.time.t_end);
    plots.update(surface_frame(Geometry::Axisymmetric, 0.006, h), t, {0, 0.05, 0.08, 0}, m.time.t_end);
    const auto radius = plots.radius_reference();
    ASSERT_EQ(radius.size(), t.size());
    for (size_t k = 0; k < t.size(); ++k) {
      EXPECT_EQ(radius[k][0], t[k]);
      EXPECT_NEAR(radius[k][1], pen[k] > 0 ? std::sqrt(m.punch.radius * pen[k]) : 0.0, 1e-12) << k;
    }
    EXPECT_EQ(plots.titles()[3], "punch p(t) white, force F(t) yellow");
  }
  {
    // Adhesive contact and plane strain: no reference, the plane titles.
    Scene adh = s;
    adh.contact = ContactKind::Adhesive;
    SurfacePlots plots;
    plots.set_scene(adh);
    plots.update(surface_frame(Geometry::Axisymmetric, p, h), {}, {}, s.time.t_end);
    EXPECT_TRUE(plots.stress_reference().empty());
    EXPECT_TRUE(plots.radius_reference().empty());
    EXPECT_EQ(plots.titles()[0], "sigma_zz(r, 0, t)");
    Scene plane = scene_from_preset("fig2");
    SurfacePlots pp;
    pp.set_scene(plane);
    pp.update(surface_frame(Geometry::Plane, p, h), {}, {}, plane.time.t_end);
    EXPECT_TRUE(pp.stress_reference().empty());
    EXPECT_TRUE(pp.radius_reference().empty());
    EXPECT_EQ(pp.titles()[0], "sigma_yy(x, 0, t)");
  }
}

// ... and draws them: the references' pink appears in the charts of an r-z
// frame with a theory, not without one.
TEST(AxisymRender, ExportedOverlaysAreDrawn) {
  Scene s = small_cone();
  Simulation sim(s);
  std::vector<double> t, X;
  for (int k = 0; k < 60; ++k) {
    sim.step();
    t.push_back(sim.time());
    X.push_back(std::max(0.0, sim.edge_subgrid()));
  }
  Frame f;
  fill_frame(sim, FieldKind::SigmaYY, f);
  ASSERT_GT(f.penetration, 0);
  auto pink_pixels = [&](const Scene& scene) {
    OffscreenRenderer r(400, 600, "osmesa");
    SurfacePlots plots;
    plots.attach(r.window(), {0, 0, 1, 1});
    plots.set_scene(scene);
    plots.update(f, t, X, scene.time.t_end);
    const RgbaImage im = r.render();
    long n = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) {
        const int c0 = channel(im, x, y, 0), c1 = channel(im, x, y, 1), c2 = channel(im, x, y, 2);
        n += c0 > 180 && c1 < 150 && c2 > 130 && c2 < 225 && c0 - c1 > 60;
      }
    return n;
  };
  Scene adhesive = s;
  adhesive.contact = ContactKind::Adhesive;
  const long with = pink_pixels(s), without = pink_pixels(adhesive);
  std::printf("reference pink pixels: %ld with Sneddon, %ld without a reference\n", with, without);
  EXPECT_GT(with, without + 200);
}

// One rule for the time label of both views and the GUI's (field_style):
// P, the load per length, in plane strain; F, the total force, in r-z, where
// the frame's load is F = -2 pi Int_0^a sigma_zz r dr: here written out with
// the r-weights of docs/axisymmetric.md ("Mass": r_i h, the disc h^2/8 of
// the axis node, which integrate r dr exactly up to every r_{i+1/2}) over
// the frame's surface stress. The plane rule -2 Int sigma dx on the same
// values is far off (the check tells the two apart).
TEST(AxisymRender, TimeLabelNamesTheLoadOfTheGeometry) {
  const Scene s = small_cone();
  Simulation sim(s);
  for (int k = 0; k < 80; ++k)
    sim.step();
  Frame f;
  fill_frame(sim, FieldKind::SigmaYY, f);
  ASSERT_GT(f.load, 0);
  double rz = f.h * f.h / 8 * f.sigma_yy[0], xy_sum = f.h * f.sigma_yy[0];
  for (int i = 1; i < f.nx; ++i) {
    rz += (i * f.h) * f.h * f.sigma_yy[static_cast<size_t>(i)];
    xy_sum += 2 * f.h * f.sigma_yy[static_cast<size_t>(i)];
  }
  const double F = -2 * kPi * rz, P = -xy_sum;
  std::printf("F = %.9g (frame), %.9g (written out); the plane rule %.6g\n", f.load, F, P);
  EXPECT_NEAR(f.load, F, 1e-12 * F);
  EXPECT_GT(std::fabs(P - F), 0.5 * F);
  char value[32];
  std::snprintf(value, sizeof value, "%.4f", f.load);
  const std::string label = time_label_text(f, true);
  EXPECT_NE(label.find(std::string("F = ") + value), std::string::npos) << label;
  EXPECT_EQ(label.find("P = "), std::string::npos) << label;
  EXPECT_NE(label.find("a = "), std::string::npos) << label;
  Frame plane = f;
  plane.geometry = Geometry::Plane;
  const std::string xy = time_label_text(plane, true);
  EXPECT_NE(xy.find(std::string("P = ") + value), std::string::npos) << xy;
  EXPECT_NE(xy.find("X = "), std::string::npos) << xy;
  EXPECT_STREQ(load_symbol(Geometry::Axisymmetric), "F");
  EXPECT_STREQ(load_symbol(Geometry::Plane), "P");
}

// Frame files are named in the geometry's own components in r-z (u_r, u_z,
// sigma_zz, ...), the plane names unchanged (tests/render/test_render.cpp).
TEST(AxisymRender, BatchNamesFramesByTheGeometrysFields) {
  const fs::path dir = out_dir() / "axisym_names";
  fs::remove_all(dir);
  const std::string film = (out_dir() / "axisym_names.mp4").string();
  const bool ffmpeg = ffmpeg_available();
  ASSERT_EQ(
      run(batch() +
          " --set geometry=axisymmetric --set punch.shape=cone --set punch.tan_theta=0.2 --set motion.V=0.05"
          " --set grid.dx=0.04 --set grid.width=1 --set grid.depth=0.8 --set time.t_end=0.1"
          " --set boundary.layer_cells=6 --frames " +
          dir.string() + " --field u,v,sigma_xx,sigma_yy,sigma_xy,sigma_tt,div --every 100 --size 160x90" +
          (ffmpeg ? " --video " + film : std::string()) + " --quiet"),
      0);
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.insert(e.path().filename().string());
  std::set<std::string> stems;
  for (const auto& n : names)
    stems.insert(n.substr(0, n.rfind('_')));
  EXPECT_EQ(stems,
            (std::set<std::string>{"u_r", "u_z", "sigma_rr", "sigma_zz", "sigma_rz", "sigma_tt", "div"}));
  EXPECT_EQ(names.size(), 7u);
  EXPECT_EQ(frame_path("d", FieldKind::SigmaYY, 10, Geometry::Axisymmetric), "d/sigma_zz_00010.png");
  EXPECT_EQ(frame_path("d", FieldKind::SigmaYY, 10), "d/sigma_yy_00010.png");
  EXPECT_EQ(frame_path("d", FieldKind::SigmaTT, 10, Geometry::Axisymmetric), "d/sigma_tt_00010.png");
  if (ffmpeg) { // one film per field, named likewise
    EXPECT_TRUE(fs::exists(out_dir() / "axisym_names_u_r.mp4"));
    EXPECT_TRUE(fs::exists(out_dir() / "axisym_names_sigma_zz.mp4"));
  }
}

// Image baseline of the revolved 3-D view (as test_render.cpp's of the plane
// section: the thresholds of image_match.hpp, a missing or failing baseline writes out/<name>.png
// for a person to look at, and the test fails): an exact spherical cap
// (R = 0.2) pressed at V = 0.1 into the r-z half-space, sigma_zz at step 60
// (t = 0.6, p = 0.06, a = 0.113), the default view options with the punch's
// state. The picture (looked at when it was made): the solid revolved with
// the quarter cut, the compression under the punch on the cut faces, the
// ball drawn whole with its own quarter cut, the contact circle r = a drawn
// over the ball (which hides it from this camera), the colour bar (sigma_zz,
// symmetric range) and the time label with a, p and F.
TEST(AxisymRender, RevolvedViewMatchesBaseline) {
  Scene s = small_cone();
  s.punch.shape = PunchShape::Sphere;
  s.punch.radius = 0.2;
  s.motion.V = 0.1;
  const Frame f = run_frame(s, FieldKind::SigmaYY, 60);
  ASSERT_GT(f.edge_subgrid, 0.1);
  ViewOptions v;
  v.show_punch_state = true; // p and F in the time label
  OffscreenRenderer r(640, 360, "osmesa");
  RevolvedScene rs;
  rs.attach(r.window());
  rs.update(f, v, s.punch.radius);
  const RgbaImage image = r.render();
  EXPECT_GT(distinct_colours(image), 300) << "blank frame?";
  const std::string name = "axisym_sphere_sigma_zz_revolved";
  const std::optional<RgbaImage> baseline = kBaselines.read(image, name);
  if (!baseline) return;
  // The thresholds of the plane baselines (image_match.hpp).
  const RgbaImage& expected = *baseline;
  // The contact circle (r = a on the ball, yellow 255, 209, 64) is a thin
  // line, a few hundred pixels: too few for the thresholds above, so it is
  // counted apart (left of the colour bar). Under the ball, as the default
  // camera saw it before it was drawn on top, it showed 0 pixels.
  auto ring_pixels = [](const RgbaImage& im) {
    long n = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width * 4 / 5; ++x) {
        const unsigned char* c = &im.rgba[4 * (static_cast<size_t>(y) * im.width + x)];
        n += c[0] >= 225 && std::abs(c[1] - 209) <= 30 && c[2] <= 110;
      }
    return n;
  };
  const long ring_expected = ring_pixels(expected);
  EXPECT_GE(ring_expected, 150) << "the baseline shows no contact circle";
  auto matches = [&](const RgbaImage& im) {
    const ImageDifference d = compare_images(im, expected);
    const long ring = ring_pixels(im);
    std::printf(
        "against the baseline: mean abs %.3f, differing %.3f %%, contact circle %ld px (baseline %ld)\n",
        d.mean_abs, 100 * d.differing_fraction, ring, ring_expected);
    return image_match::within_thresholds(d) && 2 * ring >= ring_expected;
  };
  const bool ok = matches(image);
  const fs::path actual = ok ? fs::path() : kBaselines.keep(image, name);
  EXPECT_TRUE(ok) << "image differs from the baseline " << name << ".png; rendered: " << actual;
  // Controls: the thresholds see the punch and the colour bar missing.
  v.show_punch = false;
  rs.update(f, v, s.punch.radius);
  EXPECT_FALSE(matches(r.render())) << "the baseline check does not see the punch";
  v.show_punch = true;
  v.show_colour_bar = false;
  rs.update(f, v, s.punch.radius);
  EXPECT_FALSE(matches(r.render())) << "the baseline check does not see the colour bar";
  v.show_colour_bar = true;
  v.show_contact = false;
  rs.update(f, v, s.punch.radius);
  EXPECT_FALSE(matches(r.render())) << "the baseline check does not see the contact circle";
}
