/// @file checks.cpp
/// The helpers of validation (validation.hpp).

#include <cmath>

#include "indentlab/error.hpp"
#include "text.hpp"
#include "validation.hpp"

namespace indentlab::scene_detail {

std::string range_text(double lo, bool lo_open, double hi, bool hi_open) {
  return std::string(lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + (hi_open ? ")" : "]");
}

void check_range(const std::string& key, double v, double lo, bool lo_open, double hi, bool hi_open) {
  const bool ok = (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  if (!ok)
    throw InputError(key, key + " = " + fmt(v) + ": allowed range " + range_text(lo, lo_open, hi, hi_open));
}

const KeyRange* key_range(const std::string& key) {
  struct Entry {
    const char* key;
    KeyRange range;
  };
  static const Entry kRanges[] = {
      {"material.kappa", {0.0, true, 0.5, false}},   {"units.d", {0.0, true, 1e3, false}},
      {"punch.tan_theta", {0.0, true, 10.0, false}}, {"punch.radius", {0.0, true, 1e4, false}},
      {"punch.b", {0.0, true, 1000.0, false}},       {"punch.n", {1.0, false, 8.0, false}},
      {"time.t_end", {0.0, true, 1e4, false}},       {"motion.V", {0.0, true, 10.0, false}},
      {"motion.a", {0.0, true, 100.0, false}},       {"motion.mass", {0.0, true, 1e6, false}},
      {"motion.V0", {0.0, true, 1.0, false}},        {"motion.force", {0.0, false, 1e4, false}},
      {"motion.U", {0.0, false, 3.0, false}},        {"grid.dx", {0.0, true, 1.0, false}},
  };
  for (const auto& e : kRanges)
    if (key == e.key) return &e.range;
  return nullptr;
}

void check_range(const std::string& key, double v) {
  const KeyRange& r = *key_range(key);
  check_range(key, v, r.lo, r.lo_open, r.hi, r.hi_open);
}

void check_int_range(const std::string& key, int v, int lo, int hi) {
  if (v < lo || v > hi)
    throw InputError(key, key + " = " + std::to_string(v) + ": allowed range [" + std::to_string(lo) + ", " +
                              std::to_string(hi) + "]");
}

void check_finite(const std::string& key, double v) {
  if (!std::isfinite(v)) throw InputError(key, key + " = " + fmt(v) + ": not a finite number");
}

void check_table_finite(const std::string& key, const PointTable& t) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i].first) || !std::isfinite(t[i].second))
      throw InputError(key + "[" + std::to_string(i) + "]", key + "[" + std::to_string(i) + "] = [" +
                                                                fmt(t[i].first) + ", " + fmt(t[i].second) +
                                                                "]: not a finite number");
  }
}

std::string pair_text(const std::pair<double, double>& p) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on "[" + std::string here.
  std::string text = "[";
  text += fmt(p.first);
  text += ", ";
  text += fmt(p.second);
  text += "]";
  return text;
}

void check_table(const std::string& key, const PointTable& t, const char* xs, const char* ys,
                 const char* what, bool monotone) {
  if (t.size() < 2)
    throw InputError(key, key + " has " + std::to_string(t.size()) + " points: " + what +
                              " needs at least 2 points [" + xs + ", " + ys + "]");
  if (t[0].first != 0.0 || t[0].second != 0.0)
    throw InputError(key + "[0]", key + "[0] = " + pair_text(t[0]) + ": " + what + " must start at [0, 0] (" +
                                      xs + " = 0, " + ys + " = 0)");
  for (std::size_t i = 1; i < t.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!(t[i].first > t[i - 1].first))
      throw InputError(k, k + " = " + pair_text(t[i]) + ": " + xs + " must increase strictly (" + xs + " = " +
                              fmt(t[i - 1].first) + " before it)");
    if (monotone && t[i].second < t[i - 1].second)
      throw InputError(k, k + " = " + pair_text(t[i]) + ": " + ys + " must not decrease (" + ys + " = " +
                              fmt(t[i - 1].second) + " before it)");
  }
}

} // namespace indentlab::scene_detail
