/// @file unit_input.cpp
/// Values with SI units on input (unit_input.hpp): value = number * (the
/// unit in SI) / (one program unit in SI), one program unit being c1 (m/s),
/// d (m), d/c1 (s) or c1^2/d (m/s^2) of the scene's material and d
/// (units.hpp, UnitScale::factor). The SI value of the number is formed by
/// multiplying or dividing by an exact power of ten (1e3, 1e6, 1e9 are exact
/// doubles), so "5mm" is 5 / 1000 m, rounded once.

#include "indentlab/unit_input.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "indentlab/error.hpp"
#include "text.hpp"
#include "validation.hpp"

namespace indentlab {

namespace {

/// One unit as typed, its quantity, and its SI value as times * value / over.
struct UnitSymbol {
  std::string_view symbol;
  Quantity quantity;
  double times;
  double over;
};

constexpr std::array<UnitSymbol, 13> kUnits{{
    {"m/s", Quantity::Velocity, 1, 1},
    {"km/s", Quantity::Velocity, 1e3, 1},
    {"m", Quantity::Length, 1, 1},
    {"cm", Quantity::Length, 1, 1e2},
    {"mm", Quantity::Length, 1, 1e3},
    {"um", Quantity::Length, 1, 1e6},
    {"\xC2\xB5m", Quantity::Length, 1, 1e6},
    {"s", Quantity::Time, 1, 1},
    {"ms", Quantity::Time, 1, 1e3},
    {"us", Quantity::Time, 1, 1e6},
    {"\xC2\xB5s", Quantity::Time, 1, 1e6},
    {"ns", Quantity::Time, 1, 1e9},
    {"m/s^2", Quantity::Acceleration, 1, 1},
}};

struct KeyQuantity {
  std::string_view key;
  Quantity quantity;
};

constexpr std::array<KeyQuantity, 11> kKeys{{
    {"motion.V", Quantity::Velocity},
    {"motion.U", Quantity::Velocity},
    {"motion.V0", Quantity::Velocity},
    {"motion.a", Quantity::Acceleration},
    {"grid.dx", Quantity::Length},
    {"grid.width", Quantity::Length},
    {"grid.depth", Quantity::Length},
    {"punch.radius", Quantity::Length},
    {"time.t_end", Quantity::Time},
    {"output.snapshot_interval", Quantity::Time},
    {"units.d", Quantity::Length},
}};

/// The program's unit of a quantity, as the docs write it.
const char* program_unit(Quantity q) {
  switch (q) {
  case Quantity::Velocity: return "c1";
  case Quantity::Length: return "d";
  case Quantity::Time: return "d/c1";
  case Quantity::Acceleration: return "c1^2/d";
  default: return "";
  }
}

const char* quantity_noun(Quantity q) {
  switch (q) {
  case Quantity::Velocity: return "a velocity";
  case Quantity::Length: return "a length";
  case Quantity::Time: return "a time";
  case Quantity::Acceleration: return "an acceleration";
  default: return "a quantity";
  }
}

std::string_view trim(std::string_view t) {
  const char* ws = " \t\r\n";
  const auto b = t.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  return t.substr(b, t.find_last_not_of(ws) - b + 1);
}

/// A unit as typed: letters, the micro sign, '/', '^' and digits after the first character.
bool looks_like_unit(std::string_view u) {
  if (u.empty() || std::isdigit(static_cast<unsigned char>(u.front()))) return false;
  return std::all_of(u.begin(), u.end(), [](char c) {
    const auto b = static_cast<unsigned char>(c);
    return std::isalpha(b) || std::isdigit(b) || c == '/' || c == '^' || b == 0xC2 || b == 0xB5;
  });
}

} // namespace

std::optional<Quantity> key_quantity(const std::string& key) {
  for (const auto& k : kKeys)
    if (k.key == key) return k.quantity;
  return std::nullopt;
}

std::string allowed_units(const std::string& key) {
  const auto q = key_quantity(key);
  std::string list;
  if (!q) return list;
  for (const auto& u : kUnits) {
    if (u.quantity != *q) continue;
    if (!list.empty()) list += ", ";
    list += u.symbol;
  }
  return list;
}

std::optional<double> value_with_unit(const Scene& s, const std::string& key, const std::string& text) {
  if (s.units.material.empty()) return value_with_unit(std::optional<UnitScale>(), key, text);
  return value_with_unit(UnitScale(material(s.units.material), s.units.d), key, text);
}

namespace {

/// A number with a unit as typed, converted: the value in program units and the unit found.
struct Converted {
  double value = 0;
  const UnitSymbol* unit = nullptr;
};

std::optional<Converted> convert(const std::optional<UnitScale>& scale, const std::string& key,
                                 const std::string& text) {
  const std::string_view t = trim(text);
  double number = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), number);
  if (ec != std::errc() || end == t.data() + t.size() || !std::isfinite(number)) return std::nullopt;
  const std::string_view unit =
      trim(std::string_view(end, static_cast<std::size_t>(t.data() + t.size() - end)));
  if (!looks_like_unit(unit)) return std::nullopt;
  std::string given = "'";
  given.append(one_line_text(t)).append("'");
  const auto q = key_quantity(key);
  if (!q)
    throw InputError(key, given + ": the unit '" + one_line_text(unit) +
                              "' given, but this key takes no unit; allowed: a plain number");
  const auto symbol =
      std::find_if(kUnits.begin(), kUnits.end(), [&](const UnitSymbol& u) { return u.symbol == unit; });
  if (symbol == kUnits.end() || symbol->quantity != *q)
    throw InputError(key, given + ": the unit '" + one_line_text(unit) + "' does not fit " +
                              quantity_noun(*q) + "; allowed: " + allowed_units(key) +
                              ", or a plain number in " + (key == "units.d" ? "metres" : program_unit(*q)));
  const double si = number * symbol->times / symbol->over;
  if (key == "units.d") return Converted{si, &*symbol};
  if (!scale) {
    std::string names;
    for (const auto& m : materials()) {
      if (!names.empty()) names += ", ";
      names += m.name;
    }
    throw InputError(
        key, given + " is in SI units, which need a material and a length scale: set units.material (" +
                 names + ") and units.d (in metres) first, or give " + key.substr(key.find('.') + 1) +
                 " in " + program_unit(*q) + " as a plain number");
  }
  return Converted{scale->from_si(*q, si), &*symbol};
}

} // namespace

std::optional<double> value_with_unit(const std::optional<UnitScale>& scale, const std::string& key,
                                      const std::string& text) {
  const auto c = convert(scale, key, text);
  if (!c) return std::nullopt;
  return c->value;
}

namespace {

/// Six significant digits, as a value typed by hand is read back ("17.7", "16949.2").
std::string short_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

} // namespace

// The range's ends in the unit typed: program units -> SI (the scale) -> the
// unit (over / times), the inverse of the conversion of the value.
std::optional<double> checked_value_with_unit(const Scene& s, const std::string& key,
                                              const std::string& text) {
  std::optional<UnitScale> scale;
  if (!s.units.material.empty()) scale = UnitScale(material(s.units.material), s.units.d);
  const auto c = convert(scale, key, text);
  if (!c) return std::nullopt;
  const scene_detail::KeyRange* r = scene_detail::key_range(key);
  if (!r) return c->value;
  const bool ok = (r->lo_open ? c->value > r->lo : c->value >= r->lo) &&
                  (r->hi_open ? c->value < r->hi : c->value <= r->hi);
  if (ok) return c->value;
  const Quantity q = c->unit->quantity;
  const bool metres = key == "units.d";
  auto in_unit = [&](double v) { return (metres ? v : scale->to_si(q, v)) * c->unit->over / c->unit->times; };
  const std::string unit(c->unit->symbol);
  std::string message = key + " = '" + std::string(one_line_text(trim(text))) + "'";
  if (!metres) message += " (" + short_number(c->value) + " " + program_unit(q) + ")";
  message += std::string(": allowed range ") + (r->lo_open ? "(" : "[") + short_number(in_unit(r->lo)) +
             ", " + short_number(in_unit(r->hi)) + (r->hi_open ? ")" : "]") + " " + unit;
  if (!metres)
    message += " (" + scene_detail::range_text(r->lo, r->lo_open, r->hi, r->hi_open) + " " + program_unit(q) +
               " with " + s.units.material + "'s c1 = " + scene_detail::fmt(scale->c1) +
               " m/s and d = " + scene_detail::fmt(s.units.d) + " m)";
  throw InputError(key, message);
}

} // namespace indentlab
