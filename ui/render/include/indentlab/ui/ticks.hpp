#pragma once
/// @file ticks.hpp
/// Axis ticks at 1-2-5 multiples, one implementation for
/// the GUI's plots (indentlab::gui::Plot) and the figure charts of ui/render
/// (indentlab::ui::chart): plain C++, no Qt and no VTK.
///
/// The step is the smallest of 1, 2, 5 x 10^k that is at least
/// (hi - lo) / max_intervals (so there are at most max_intervals intervals),
/// taken finer when fewer than two ticks would fall inside [lo, hi]. Labels
/// carry exactly the decimals the step needs; optionally, values of
/// magnitude >= 1e4 or < 1e-2 are shown scaled by 10^exponent (a multiple of 3).

#include <array>
#include <string>
#include <vector>

namespace indentlab::ui {

struct AxisTicks {
  double step = 0; ///< spacing: mantissa x 10^power, mantissa 1, 2 or 5 (data units)
  int mantissa = 0, power = 0;
  std::vector<double> values; ///< the multiples of step inside [lo, hi] (to 1e-9 step), ascending
  int exponent = 0;           ///< labels show value / 10^exponent (0: unscaled)
  int decimals = 0;           ///< digits after the point of every label (of the scaled values)
};

/// Ticks for [lo, hi] with at most `max_intervals` steps (>= 1). scaled: use
/// the 10^(3m) label scaling for large and small magnitudes. hi <= lo or
/// non-finite ends: no ticks (step 0).
AxisTicks axis_ticks(double lo, double hi, int max_intervals, bool scaled = true);

/// The label of one tick value: value / 10^exponent with `decimals` digits,
/// a typographic minus (U+2212, UTF-8) for negative values, never "-0".
std::string tick_label(double value, int exponent, int decimals);

/// The smallest 1-2-5 step that is at least span / max_intervals.
double tick_step(double span, int max_intervals);

/// [lo, hi] widened outwards to multiples of tick_step(hi - lo, max_intervals);
/// an empty or inverted range is widened about its value, non-finite ends give [0, 1].
std::array<double, 2> tick_range(double lo, double hi, int max_intervals);

} // namespace indentlab::ui
