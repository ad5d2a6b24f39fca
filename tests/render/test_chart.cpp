// The chart module (chart.hpp): 1-2-5 ticks; the SVG parsed by an XML parser
// that is not ours (python3's xml.etree) with its series, points and labels
// found in it; the PNG drawn offscreen, of the asked size, not blank, with
// the SVG's markers at the same pixels in the same colours.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "indentlab/error.hpp"
#include "indentlab/ui/chart.hpp"
#include "indentlab/ui/offscreen.hpp"

namespace fs = std::filesystem;
using namespace indentlab;
namespace c = indentlab::ui::chart;

namespace {

fs::path out_dir() {
  fs::create_directories(INDENTLAB_RENDER_OUT_DIR);
  return INDENTLAB_RENDER_OUT_DIR;
}

/// Two panels: (a) a sine (solid) and a dashed cosine over [0, 2 pi], a
/// horizontal line at 0.5; (b) a regime-map-like scatter coloured per point,
/// a reference curve and lines at two levels, the x range fixed to cut the curve.
c::Figure sample_figure() {
  c::Figure f;
  f.width = 900;
  f.height = 420;
  f.title = "sample <figure> & test";
  f.caption = "Caption: contact speed 0.18839 (19); a long sentence that must be wrapped onto more than one "
              "line because it is longer than the figure is wide, which the layout handles.";
  f.footnotes = {"* a footnote with \"quotes\""};
  c::Panel& a = f.panels.emplace_back();
  a.title = "(a) waves";
  a.x.label = "x / d";
  a.y.label = "value";
  a.series.resize(2); // references into the vector only after it stops growing
  c::Series& s = a.series[0];
  s.label = "sin";
  c::Series& co = a.series[1];
  co.label = "cos";
  co.colour = c::kOrange;
  co.dash = c::Dash::Dashed;
  for (int k = 0; k < 50; ++k) {
    const double x = 2 * M_PI * k / 49;
    s.x.push_back(x);
    s.y.push_back(std::sin(x));
    co.x.push_back(x);
    co.y.push_back(std::cos(x));
  }
  a.lines.push_back({c::RefLine::Horizontal, 0.5, "half", c::kGrey, c::Dash::Dotted, 1.2});

  c::Panel& b = f.panels.emplace_back();
  b.title = "(b) map";
  b.x.label = "V / tan(theta)";
  b.y.label = "alpha / c1";
  b.x.min = 0;
  b.x.max = 1;
  b.legend = c::LegendPosition::TopLeft;
  c::Scatter& sc = b.scatter.emplace_back();
  sc.label = "runs";
  sc.radius = 5;
  for (int k = 0; k < 5; ++k) {
    sc.x.push_back(0.15 + 0.15 * k);
    sc.y.push_back(0.15 + 0.2 * k);
    sc.colours.push_back(k < 2 ? c::kGreen : c::kRed);
  }
  c::Series& ref = b.series.emplace_back();
  ref.label = "reference";
  ref.colour = c::kBlack;
  ref.dash = c::Dash::Dashed;
  for (int k = 0; k <= 30; ++k) {
    ref.x.push_back(0.05 * k); // to 1.5: beyond the fixed x range
    ref.y.push_back(0.8 * 0.05 * k);
  }
  b.lines.push_back({c::RefLine::Horizontal, 0.5067, "cR", c::kPurple, c::Dash::Dashed, 1.2});
  b.lines.push_back({c::RefLine::Horizontal, 0.5477, "c2", c::kBrown, c::Dash::Dashed, 1.2});
  return f;
}

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0)
    out.append(buf, n);
  pclose(p);
  return out;
}

} // namespace

TEST(Chart, NiceTicksAreOneTwoFiveSteps) {
  for (auto [lo, hi] : {std::pair{0.0, 1.0}, {-0.37, 2.9}, {1e-4, 7e-4}, {-1234.0, -5.0}, {0.1, 0.1001}}) {
    const auto t = c::nice_ticks(lo, hi, 6);
    ASSERT_GE(t.size(), 3u) << lo << " " << hi;
    ASSERT_LE(t.size(), 13u) << lo << " " << hi;
    const double step = t[1] - t[0];
    const double mant = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::fabs(mant - 1) < 1e-6 || std::fabs(mant - 2) < 1e-6 || std::fabs(mant - 5) < 1e-6)
        << step;
    for (size_t k = 0; k < t.size(); ++k) {
      EXPECT_GE(t[k], lo - 1e-9 * step);
      EXPECT_LE(t[k], hi + 1e-9 * step);
      EXPECT_NEAR(t[k] / step, std::round(t[k] / step), 1e-6);
      if (k > 0) {
        EXPECT_NEAR(t[k] - t[k - 1], step, 1e-9 * step);
      }
    }
  }
  EXPECT_TRUE(c::nice_ticks(1, 1).empty());
  EXPECT_TRUE(c::nice_ticks(0, NAN).empty());
}

TEST(Chart, AxisRangeRoundsAutomaticEndsOutwards) {
  c::Axis a;
  auto r = c::axis_range(a, 0.13, 0.87);
  EXPECT_NEAR(r[0], 0.1, 1e-12);
  EXPECT_NEAR(r[1], 0.9, 1e-12);
  a.min = 0.05;
  r = c::axis_range(a, 0.13, 0.87);
  EXPECT_EQ(r[0], 0.05);
  a = {};
  a.include_zero = true;
  r = c::axis_range(a, -0.33, -0.1);
  EXPECT_LE(r[0], -0.33);
  EXPECT_EQ(r[1], 0.0);
  r = c::axis_range(c::Axis{}, 2.0, 2.0); // degenerate data: widened
  EXPECT_LT(r[0], 2.0);
  EXPECT_GT(r[1], 2.0);
}

TEST(Chart, RefusesMalformedFigures) {
  c::Figure f;
  EXPECT_THROW(c::to_svg(f), InputError);
  f = sample_figure();
  f.panels[0].series[0].y.pop_back();
  try {
    c::to_svg(f);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("figure.panels[0].series[0]"), std::string::npos) << e.what();
  }
  f = sample_figure();
  f.panels[1].scatter[0].colours.pop_back();
  EXPECT_THROW(c::to_svg(f), InputError);
  f = sample_figure();
  f.width = 10;
  EXPECT_THROW(c::to_svg(f), InputError);
}

TEST(Chart, SvgIsWellFormedAndCarriesTheData) {
  const fs::path svg = out_dir() / "chart_sample.svg";
  c::write_svg(sample_figure(), svg.string());
  // python3's XML parser reads it; it prints what it found, one item a line.
  const std::string script = R"PY(
import sys, xml.etree.ElementTree as ET
ns = {'s': 'http://www.w3.org/2000/svg'}
root = ET.parse(sys.argv[1]).getroot()
print('root', root.tag, root.get('width'), root.get('height'))
frames = [r for r in root.iter('{http://www.w3.org/2000/svg}rect') if r.get('fill') == 'none']
boxes = [(float(r.get('x')), float(r.get('y')), float(r.get('width')), float(r.get('height'))) for r in frames]
for g in root.iter('{http://www.w3.org/2000/svg}g'):
    pts = []
    for pl in g.findall('s:polyline', ns):
        pts += [tuple(map(float, p.split(','))) for p in pl.get('points').split()]
    circles = [(float(c.get('cx')), float(c.get('cy')), c.get('fill')) for c in g.findall('s:circle', ns)]
    inside = all(any(x >= bx - 0.01 and x <= bx + bw + 0.01 and y >= by - 0.01 and y <= by + bh + 0.01
                     for bx, by, bw, bh in boxes) for x, y in pts + [(c[0], c[1]) for c in circles])
    dash = [pl.get('stroke-dasharray') is not None for pl in g.findall('s:polyline', ns)]
    print(g.get('class'), repr(g.get('data-label')), len(g.findall('s:polyline', ns)), len(pts),
          len(circles), ' '.join(sorted(set(c[2] for c in circles))) or '-', int(inside), int(all(dash) and dash != []))
texts = [t.text for t in root.iter('{http://www.w3.org/2000/svg}text')]
print('title', int('sample <figure> & test' in texts))
print('footnote', int('* a footnote with "quotes"' in texts))
print('caption_lines', sum(1 for t in texts if t and (t.startswith('Caption') or 'wrapped' in t or 'handles' in t)))
)PY";
  const fs::path py = out_dir() / "check_svg.py";
  std::ofstream(py) << script;
  const std::string out =
      run(std::string(INDENTLAB_PYTHON) + " " + py.string() + " " + svg.string() + " 2>&1");
  SCOPED_TRACE(out);
  EXPECT_NE(out.find("root {http://www.w3.org/2000/svg}svg 900 420"), std::string::npos);
  // The sine: one polyline with all 50 points, inside a plot frame, solid.
  EXPECT_NE(out.find("series 'sin' 1 50 0 - 1 0"), std::string::npos);
  EXPECT_NE(out.find("series 'cos' 1 50 0 - 1 1"), std::string::npos);
  // The reference curve is cut at x = 1 (21 of its 31 points inside), dashed.
  EXPECT_NE(out.find("series 'reference' 1 21 0 - 1 1"), std::string::npos);
  EXPECT_NE(out.find("scatter 'runs' 0 0 5 #2ca02c #d62728 1 0"), std::string::npos);
  EXPECT_NE(out.find("refline 'half' 1 2 0 - 1 1"), std::string::npos);
  EXPECT_NE(out.find("refline 'cR' 1 2 0"), std::string::npos);
  EXPECT_NE(out.find("refline 'c2' 1 2 0"), std::string::npos);
  EXPECT_NE(out.find("title 1"), std::string::npos);
  EXPECT_NE(out.find("footnote 1"), std::string::npos);
  EXPECT_EQ(out.find("caption_lines 1\n"), std::string::npos); // wrapped: more than one line
  EXPECT_EQ(out.find("caption_lines 0\n"), std::string::npos);
}

TEST(Chart, PngHasTheSizeAndTheSvgMarkers) {
  const c::Figure f = sample_figure();
  const ui::RgbaImage img = c::render(f);
  ASSERT_EQ(img.width, 900);
  ASSERT_EQ(img.height, 420);
  EXPECT_GT(ui::distinct_colours(img), 50); // lines, text, antialiasing: far from blank
  ui::write_png(img, (out_dir() / "chart_sample.png").string());

  // Every marker of the SVG is found in the PNG at the same place, in its colour.
  const std::string svg = c::to_svg(f);
  const std::regex circle(R"re(<circle cx="([0-9.]+)" cy="([0-9.]+)" r="[0-9.]+" fill="#([0-9a-f]{6})"/>)re");
  int found = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), circle); it != std::sregex_iterator(); ++it) {
    const int x = static_cast<int>(std::lround(std::stod((*it)[1]))),
              y = static_cast<int>(std::lround(std::stod((*it)[2])));
    const unsigned rgb = static_cast<unsigned>(std::stoul((*it)[3], nullptr, 16));
    const unsigned char* p = &img.rgba[(static_cast<size_t>(y) * 900 + static_cast<size_t>(x)) * 4];
    EXPECT_NEAR(p[0], (rgb >> 16) & 255, 12) << "marker at " << x << "," << y;
    EXPECT_NEAR(p[1], (rgb >> 8) & 255, 12) << "marker at " << x << "," << y;
    EXPECT_NEAR(p[2], rgb & 255, 12) << "marker at " << x << "," << y;
    ++found;
  }
  EXPECT_EQ(found, 6); // five points and the legend's marker

  // The solid blue series covers pixels of its colour (line width 2 over ~400 px).
  int blue = 0;
  for (size_t k = 0; k < img.rgba.size(); k += 4)
    blue += std::abs(img.rgba[k] - 31) < 20 && std::abs(img.rgba[k + 1] - 119) < 20 &&
            std::abs(img.rgba[k + 2] - 180) < 20;
  EXPECT_GT(blue, 400);
}

TEST(Chart, PngWriterWritesAReadablePng) {
  const fs::path png = out_dir() / "chart_written.png";
  c::Figure f = sample_figure();
  f.width = 400;
  f.height = 300;
  c::write_png(f, png.string());
  const ui::RgbaImage back = ui::read_png(png.string());
  EXPECT_EQ(back.width, 400);
  EXPECT_EQ(back.height, 300);
  EXPECT_GT(ui::distinct_colours(back), 20);
}

// Points on the ends of the ranges are drawn (they were dropped when rounding
// put them a hair outside the plot area: a regime map lost its top row).
TEST(Chart, ScatterOnTheRangeEndsIsDrawn) {
  c::Figure f;
  f.width = 640;
  f.height = 400;
  c::Panel& p = f.panels.emplace_back();
  c::Scatter& s = p.scatter.emplace_back();
  // Axis ends at the extreme values (automatic ends land on ticks: 0.2 and 0.45).
  for (double y : {0.2, 0.25, 0.3, 0.35, 0.4, 0.45})
    for (double x : {0.3, 0.7, 1.1, 1.4}) {
      s.x.push_back(x);
      s.y.push_back(y);
    }
  const std::string svg = c::to_svg(f);
  std::size_t n = 0;
  for (std::size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1))
    ++n;
  EXPECT_EQ(n, s.x.size());
}
