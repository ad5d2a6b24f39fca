#include "indentlab/ui/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace indentlab::ui {

namespace {

/// The smallest of 1, 2, 5, 10 x 10^k at least raw: (mantissa, k).
std::pair<int, int> step_of(double raw) {
  int k = static_cast<int>(std::floor(std::log10(raw)));
  const double m = raw / std::pow(10.0, k);
  constexpr double tol = 1e-9; // 0.2 / 1 is "2" even after rounding
  int mant = m <= 1 + tol ? 1 : m <= 2 + tol ? 2 : m <= 5 + tol ? 5 : 10;
  if (mant == 10) {
    mant = 1;
    ++k;
  }
  return {mant, k};
}

} // namespace

double tick_step(double span, int max_intervals) {
  if (!(span > 0) || !std::isfinite(span)) return 0;
  const auto [mant, k] = step_of(span / std::max(1, max_intervals));
  return mant * std::pow(10.0, k);
}

AxisTicks axis_ticks(double lo, double hi, int max_intervals, bool scaled) {
  AxisTicks t;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return t;
  auto [mant, k] = step_of((hi - lo) / std::max(1, max_intervals));
  // At least two ticks: a short range between two multiples of the step
  // takes the next smaller steps (5 -> 2 -> 1 -> 0.5 ...).
  for (int guard = 0; guard < 8; ++guard) {
    const double step = mant * std::pow(10.0, k);
    if (std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9) >= 1) break;
    if (mant == 5)
      mant = 2;
    else if (mant == 2)
      mant = 1;
    else {
      mant = 5;
      --k;
    }
  }
  t.mantissa = mant;
  t.power = k;
  t.step = mant * std::pow(10.0, k);
  const double M = std::max(std::fabs(lo), std::fabs(hi));
  if (scaled && (M >= 1e4 || M < 1e-2)) t.exponent = 3 * static_cast<int>(std::floor(std::log10(M) / 3.0));
  // Decimals of the scaled step mant x 10^(k - e).
  t.decimals = std::max(0, t.exponent - k);
  const auto first = static_cast<long long>(std::ceil(lo / t.step - 1e-9));
  const auto last = static_cast<long long>(std::floor(hi / t.step + 1e-9));
  for (long long n = first; n <= last && t.values.size() < 1000; ++n)
    t.values.push_back(n == 0 ? 0.0 : static_cast<double>(n) * t.step); // n * step, not a running sum
  return t;
}

std::string tick_label(double value, int exponent, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 17), value * std::pow(10.0, -exponent));
  std::string s = buf;
  if (!s.empty() && s[0] == '-') {
    if (s.find_first_not_of("-0.") == std::string::npos) return s.substr(1); // "-0.00" -> "0.00"
    s.replace(0, 1, "\u2212");
  }
  return s;
}

std::array<double, 2> tick_range(double lo, double hi, int max_intervals) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0, 1};
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(hi))) {
    const double m = lo == 0 ? 1.0 : 0.1 * std::fabs(lo);
    lo -= m;
    hi += m;
  }
  const double step = tick_step(hi - lo, max_intervals);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

} // namespace indentlab::ui
