/// @file values.cpp
/// Reading typed values from a scene's JSON (values.hpp).

#include "values.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>

namespace indentlab::scene_detail {

using nlohmann::json;

[[noreturn]] void type_error(const std::string& key, const json& v, const char* expected) {
  throw InputError(key, "expected " + std::string(expected) + ", got " + v.type_name() + " " + show(v));
}

void check_keys(const json& obj, const std::string& section) {
  const auto& allowed = section_keys(section);
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
      const std::string k = sanitize(section.empty() ? it.key() : section + "." + it.key());
      // A top-level key with an empty name is named by its quotes, so that
      // the error still names the key it is about.
      if (k.empty()) throw InputError("\"\"", "unknown key (an empty name); allowed: " + join(allowed));
      throw InputError(k, "unknown key; allowed: " + join(allowed));
    }
  }
}

void read_value(const json& v, const std::string& key, double& out) {
  if (!v.is_number()) type_error(key, v, "a number");
  out = v.get<double>();
}

void read_value(const json& v, const std::string& key, std::optional<double>& out) {
  double value = 0.0;
  read_value(v, key, value);
  out = value;
}

void read_value(const json& v, const std::string& key, SlidingSpeedKey<MotionSpec>& out) {
  if (v.is_array()) {
    read_value(v, key, out.motion.U_table);
    out.motion.U.reset();
    return;
  }
  if (!v.is_number()) type_error(key, v, "a number or an array of [t, U] pairs");
  read_value(v, key, out.motion.U);
  out.motion.U_table.clear();
}

void read_value(const json& v, const std::string& key, int& out) {
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(INT_MAX))
      throw InputError(key, show(v) + " is too large for an integer");
    out = static_cast<int>(u);
  } else if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if (i < INT_MIN || i > INT_MAX) throw InputError(key, show(v) + " is out of range for an integer");
    out = static_cast<int>(i);
  } else if (v.is_number_float()) {
    const double d = v.get<double>();
    if (!std::isfinite(d) || d != std::floor(d) || d < INT_MIN || d > INT_MAX)
      type_error(key, v, "an integer");
    out = static_cast<int>(d);
  } else {
    type_error(key, v, "an integer");
  }
}

void read_value(const json& v, const std::string& key, bool& out) {
  if (!v.is_boolean()) type_error(key, v, "a boolean (true or false)");
  out = v.get<bool>();
}

void read_value(const json& v, const std::string& key, std::string& out) {
  if (!v.is_string()) type_error(key, v, "a string");
  const auto& s = v.get_ref<const std::string&>();
  if (!valid_utf8(s)) throw InputError(key, show(v) + " is not valid UTF-8");
  out = s;
}

void read_value(const json& v, const std::string& key, PointTable& out) {
  if (!v.is_array()) type_error(key, v, "an array of [x, y] pairs");
  PointTable t;
  t.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const json& p = v[i];
    const std::string pk = key + "[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      type_error(pk, p, "a pair of numbers [x, y]");
    t.emplace_back(p[0].get<double>(), p[1].get<double>());
  }
  out = std::move(t);
}

void read_value(const json& v, const std::string& key, std::vector<std::string>& out) {
  if (!v.is_array()) type_error(key, v, "an array of strings");
  std::vector<std::string> r;
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::string s;
    read_value(v[i], key + "[" + std::to_string(i) + "]", s);
    r.push_back(std::move(s));
  }
  out = std::move(r);
}

} // namespace indentlab::scene_detail
