#pragma once
// The laid-out geometry of a chart::Figure: primitives in image pixels (x to
// the right, y downwards, origin at the top-left corner), in drawing order.
// Both writers (SVG in chart.cpp, PNG in chart_png.cpp) draw exactly these.

#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "indentlab/ui/chart.hpp"

namespace indentlab::ui::chart::detail {

struct RectItem {
  double x = 0, y = 0, w = 0, h = 0;
  std::optional<Colour> fill, stroke;
  double stroke_width = 1;
};
struct PolyItem {
  std::vector<std::array<double, 2>> points;
  Colour colour;
  double width = 1;
  Dash dash = Dash::Solid;
};
struct CircleItem {
  double x = 0, y = 0, r = 1;
  Colour colour;
};
enum class Anchor { Start, Middle, End };
/// Text at baseline (x, y); `vertical`: rotated 90 degrees counter-clockwise
/// about (x, y).
struct TextItem {
  double x = 0, y = 0;
  std::string text;
  double size = 12;
  Colour colour;
  Anchor anchor = Anchor::Start;
  bool vertical = false, bold = false;
};
/// Opens a named group (SVG <g class=kind data-label=label>); closed by GroupEnd.
struct GroupBegin {
  std::string kind, label;
};
struct GroupEnd {};

using Item = std::variant<RectItem, PolyItem, CircleItem, TextItem, GroupBegin, GroupEnd>;

struct Drawing {
  int width = 0, height = 0;
  Colour background;
  std::vector<Item> items;
};

/// Validate the figure (InputError naming the field) and lay it out.
Drawing layout(const Figure& figure);

/// Dash pattern (on, off, on, off, ...) in pixels for a line of this width;
/// empty for a solid line.
std::vector<double> dash_pattern(Dash dash, double width);

/// Estimated advance width of text in pixels (DejaVu Sans-like metrics).
double text_width(const std::string& text, double size);

} // namespace indentlab::ui::chart::detail
