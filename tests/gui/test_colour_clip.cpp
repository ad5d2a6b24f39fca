// The field view's colour range away from a singular tip: for the cone
// (preset indent_cone) the stress under the tip grows as Sneddon's
// arccosh(a/r), without bound at r = 0, and a range that follows the largest
// values hides the waves. The range is the 95th percentile of |value| over
// the disturbed nodes: the tip's value lies outside it (saturates), the bar
// says it is clipped, and the waves between the S and P fronts are drawn
// with colours, not as the zero colour.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <QApplication>

#include "indentlab/frame.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/ui/field_style.hpp"

namespace {

using namespace indentlab;

/// The fraction of the nodes between radii r0 and r1 (d) from the tip whose
/// |value| is beyond the first colour bin from zero of range [-m, m] (256 bins).
double coloured_fraction(const Frame& f, double r0, double r1, double m) {
  long in = 0, coloured = 0;
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const double r = std::hypot(i * f.h, j * f.h);
      if (r < r0 || r > r1) continue;
      ++in;
      coloured += std::fabs(f.values[static_cast<size_t>(j) * f.nx + i]) > m / 128;
    }
  return in > 0 ? static_cast<double>(coloured) / static_cast<double>(in) : 0.0;
}

TEST(ColourClip, TheConesTipSaturatesAndTheWavesShow) {
  const Scene s = scene_from_preset("indent_cone"); // its grid, to its end (t = 10)
  Simulation sim(s);
  while (!sim.finished())
    sim.step();
  Frame f;
  fill_frame(sim, FieldKind::SigmaYY, f); // sigma_zz in r-z
  float tip = 0;
  for (float v : f.values)
    tip = std::max(tip, std::fabs(v));

  gui::FieldView view(nullptr, true);
  view.resize(900, 600);
  view.showFrame(f);
  const auto range = view.colourRange();
  const double m = range[1];
  EXPECT_DOUBLE_EQ(range[0], -m);
  EXPECT_LT(m, 0.1 * tip) << "the tip's value is left out of the range";
  EXPECT_EQ(view.clipNote().toStdString(), "clipped at the 95th percentile");
  view.grabView();
  EXPECT_TRUE(view.colourBarTitle().contains(QStringLiteral("clipped at the 95th percentile")))
      << view.colourBarTitle().toStdString();

  // The waves: between the S front (c2 t) and the P front (c1 t = t).
  const double c2 = std::sqrt(s.material.kappa), t = f.t;
  const double old_m = ui::follow_colour_range(f, f.ny, true)[1];
  const double now = coloured_fraction(f, c2 * t, 0.95 * t, m);
  const double before = coloured_fraction(f, c2 * t, 0.95 * t, old_m);
  RecordProperty("coloured_fraction", std::to_string(now));
  RecordProperty("coloured_fraction_max_rule", std::to_string(before));
  std::printf("range %g (tip %g, follow_colour_range %g); coloured between the fronts: %.3f (was %.3f)\n", m,
              tip, old_m, now, before);
  EXPECT_GT(now, 0.5) << "most of the wave region is drawn in colour";
  EXPECT_LT(before, 0.5) << "as it was not with the range of the largest values";

  // A fixed range inside the values: the bar says so; one holding them all: no note.
  view.options().follow_range = false;
  view.options().range_min = -0.5 * m;
  view.options().range_max = 0.5 * m;
  view.refresh();
  EXPECT_EQ(view.clipNote().toStdString(), "clipped at the range set");
  view.options().range_min = -2 * tip;
  view.options().range_max = 2 * tip;
  view.refresh();
  EXPECT_TRUE(view.clipNote().isEmpty());
}

} // namespace
