/// @file spec.cpp
/// SPEC parsing and checking, and case expansion (sweep.hpp).

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

#include "indentlab/accuracy.hpp"
#include "indentlab/error.hpp"
#include "indentlab/precision_choice.hpp"
#include "indentlab/sweep.hpp"

namespace indentlab {

namespace {

using ojson = nlohmann::ordered_json;

constexpr long kMaxCases = 1000000;

/// Rethrow a scene error under a SPEC prefix: "base.grid.dx = ..." or "set.motion.V: ...".
[[noreturn]] void rethrow_prefixed(const InputError& e, const std::string& prefix) {
  const std::string key = e.key().empty() ? prefix : prefix + "." + e.key();
  const std::string what = e.what();
  if (!e.key().empty() && what.rfind(e.key(), 0) == 0) throw InputError(key, prefix + "." + what);
  throw InputError(key, what);
}

std::string type_name(const ojson& v) {
  return v.type_name();
}

void apply_value(Scene& s, const std::string& key, const ojson& value) {
  apply_set(s, key + "=" + value.dump());
}

double number_at(const ojson& obj, const std::string& field, const std::string& key) {
  const std::string k = key + "." + field;
  if (!obj.contains(field)) throw InputError(k, "missing (a number)");
  const ojson& v = obj.at(field);
  if (!v.is_number()) throw InputError(k, "expected a number, got " + type_name(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(k, "must be finite");
  return d;
}

SweepAxis parse_axis(const std::string& key, const ojson& v) {
  const std::string k = "axes." + key;
  SweepAxis axis;
  axis.key = key;
  if (v.is_array()) {
    if (v.empty()) throw InputError(k, "empty list; give at least one value");
    for (std::size_t i = 0; i < v.size(); ++i) {
      const ojson& x = v[i];
      if (!(x.is_number() || x.is_string() || x.is_boolean()))
        throw InputError(k + "[" + std::to_string(i) + "]",
                         "expected a number, string or boolean, got " + type_name(x));
      axis.values.push_back(nlohmann::json::parse(x.dump()));
    }
    return axis;
  }
  if (!v.is_object())
    throw InputError(k, "expected a list of values or {\"from\", \"to\", \"steps\", \"scale\"}, got " +
                            type_name(v));
  for (const auto& [field, value] : v.items()) {
    (void)value;
    if (field != "from" && field != "to" && field != "steps" && field != "scale")
      throw InputError(k + "." + field, "unknown key; allowed: from, to, steps, scale");
  }
  const double from = number_at(v, "from", k);
  const double to = number_at(v, "to", k);
  if (!v.contains("steps")) throw InputError(k + ".steps", k + ".steps: missing (an integer >= 1)");
  const ojson& st = v.at("steps");
  if (!st.is_number_integer() || st.get<long>() < 1 || st.get<long>() > kMaxCases)
    throw InputError(k + ".steps", k + ".steps = " + st.dump() + ": allowed range integer in [1, " +
                                       std::to_string(kMaxCases) + "]");
  const long steps = st.get<long>();
  std::string scale = "linear";
  if (v.contains("scale")) {
    const ojson& sc = v.at("scale");
    if (!sc.is_string() || (sc.get<std::string>() != "linear" && sc.get<std::string>() != "log"))
      throw InputError(k + ".scale", k + ".scale = " + sc.dump() + ": allowed \"linear\" or \"log\"");
    scale = sc.get<std::string>();
  }
  if (scale == "log" && !(from > 0 && to > 0))
    throw InputError(k + ".scale", k + ".scale = \"log\" needs from > 0 and to > 0 (from = " +
                                       ojson(from).dump() + ", to = " + ojson(to).dump() + ")");
  if (steps == 1 && from != to)
    throw InputError(k + ".steps", k + ".steps = 1 but from != to; give steps >= 2 or from = to");
  for (long i = 0; i < steps; ++i) {
    const double w = steps == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(steps - 1);
    double x =
        scale == "log" ? std::exp((1 - w) * std::log(from) + w * std::log(to)) : from + w * (to - from);
    if (i == 0) x = from;
    if (i == steps - 1) x = to;
    axis.values.emplace_back(x);
  }
  return axis;
}

/// Checks that a swept key exists: it is set to the base scene's own value
/// (the unknown-key message of apply_set otherwise). k is "axes.KEY".
void check_axis_key(const Scene& base_scene, const std::string& key, const std::string& k) {
  const nlohmann::json base = scene_to_json(base_scene);
  std::string pointer(1, '/');
  for (char ch : key)
    pointer.push_back(ch == '.' ? '/' : ch);
  const nlohmann::json::json_pointer ptr(key.find('~') == std::string::npos ? pointer : std::string());
  Scene probe = base_scene;
  try {
    if (key.find_first_of("~/") != std::string::npos || !base.contains(ptr))
      apply_set(probe, key + "=0"); // throws the unknown-key message
    else
      apply_set(probe, key + "=" + base.at(ptr).dump());
  } catch (const InputError& e) {
    throw InputError(k, std::string(e.what()));
  }
}

/// Checks that every value of an axis is of the key's type (range checks are per case).
void check_axis_values(const Scene& base_scene, const std::string& key, const ojson& value,
                       const SweepAxis& axis, const std::string& k) {
  for (std::size_t i = 0; i < axis.values.size(); ++i) {
    Scene probe = base_scene;
    try {
      apply_value(probe, key, ojson::parse(axis.values[i].dump()));
    } catch (const InputError& e) {
      const std::string ki = value.is_array() ? k + "[" + std::to_string(i) + "]" : k;
      throw InputError(ki, std::string(e.what()));
    }
  }
}

/// "base": a scene object or {"preset": NAME}; fig2 without.
Scene read_base(const ojson& doc) {
  if (!doc.contains("base")) return scene_from_preset("fig2");
  try {
    const ojson& b = doc["base"];
    if (!b.is_object())
      throw InputError("base", "expected a scene object or {\"preset\": NAME}, got " + type_name(b));
    if (!b.contains("preset")) return scene_from_json(nlohmann::json::parse(b.dump()));
    if (b.size() != 1)
      throw InputError("base", "{\"preset\": NAME} takes no other keys; put overrides in \"set\"");
    if (!b["preset"].is_string())
      throw InputError("base.preset", "expected a string, got " + type_name(b["preset"]));
    return scene_from_preset(b["preset"].get<std::string>());
  } catch (const InputError& e) {
    if (e.key().rfind("base", 0) == 0) throw;
    rethrow_prefixed(e, "base");
  }
}

/// "set": dotted keys applied to the base scene.
void apply_fixed_sets(const ojson& doc, Scene& base) {
  if (!doc.contains("set")) return;
  const ojson& set = doc["set"];
  if (!set.is_object())
    throw InputError("set", "expected an object of dotted keys, e.g. {\"material.kappa\": 0.27}, got " +
                                type_name(set));
  for (const auto& [key, value] : set.items()) {
    try {
      apply_value(base, key, value);
    } catch (const InputError& e) {
      throw InputError("set." + key, std::string(e.what()));
    }
  }
}

/// "accuracy": the relative target on the contact-edge speed, if given.
std::optional<double> read_accuracy(const ojson& doc) {
  if (!doc.contains("accuracy")) return std::nullopt;
  const ojson& a = doc["accuracy"];
  if (!a.is_number()) throw InputError("accuracy", "expected a number, got " + type_name(a));
  const double acc = a.get<double>();
  if (!(acc >= kAccuracyMin && acc <= kAccuracyMax))
    throw InputError("accuracy", "accuracy = " + a.dump() + ": allowed range [" + ojson(kAccuracyMin).dump() +
                                     ", " + ojson(kAccuracyMax).dump() +
                                     "] (relative error of the contact-edge speed)");
  return acc;
}

/// An axis takes at least two different values: with one, every case is the same run.
void check_axis_varies(const SweepAxis& axis, const std::string& k) {
  for (const auto& v : axis.values)
    if (v != axis.values.front()) return;
  throw InputError(k,
                   k + " has one value (" + axis.values.front().dump() +
                       "): a sweep axis needs at least two different values; put a fixed value in \"set\"");
}

/// An axis key some case reads (unread_key_reason): read by the base, or by
/// the base with a value of an axis that chooses what is read (punch.shape,
/// motion.kind, boundary.far).
void check_axis_read(const SweepSpec& spec, const SweepAxis& axis) {
  const std::string why = unread_key_reason(spec.base, axis.key);
  if (why.empty()) return;
  for (const SweepAxis& chooser : spec.axes) {
    if (chooser.key != "punch.shape" && chooser.key != "motion.kind" && chooser.key != "boundary.far")
      continue;
    for (const auto& v : chooser.values) {
      Scene probe = spec.base;
      apply_value(probe, chooser.key, ojson::parse(v.dump()));
      if (unread_key_reason(probe, axis.key).empty()) return;
    }
  }
  throw InputError("axes." + axis.key,
                   "the base scene (" + (spec.base.name.empty() ? std::string("scene") : spec.base.name) +
                       ") does not read it: " + why + "; every case would be the same run");
}

/// "axes": dotted key -> values, each key and value checked against the base scene.
void read_axes(const ojson& doc, SweepSpec& spec) {
  if (!doc.contains("axes")) throw InputError("axes", "missing; give at least one dotted key -> values");
  const ojson& axes = doc["axes"];
  if (!axes.is_object() || axes.empty())
    throw InputError("axes", "expected a non-empty object of dotted key -> values, e.g. {\"motion.V\": "
                             "[0.01, 0.02]}");
  double count = 1;
  for (const auto& [key, value] : axes.items()) {
    SweepAxis axis = parse_axis(key, value);
    const std::string k = "axes." + key;
    if (doc.contains("set") && doc["set"].contains(key))
      throw InputError(k, "also in \"set\"; a key is either fixed or swept");
    if (spec.accuracy &&
        (key == "grid.dx" || key == "grid.width" || key == "grid.depth" || key == "boundary.far"))
      throw InputError(k, "chosen by the accuracy rule; remove it or remove \"accuracy\"");
    check_axis_key(spec.base, key, k);
    check_axis_values(spec.base, key, value, axis, k);
    check_axis_varies(axis, k);
    count *= static_cast<double>(axis.values.size());
    spec.axes.push_back(std::move(axis));
  }
  for (const SweepAxis& axis : spec.axes)
    check_axis_read(spec, axis);
  if (count > static_cast<double>(kMaxCases))
    throw InputError("axes", "the product has " + ojson(count).dump() + " cases; at most " +
                                 std::to_string(kMaxCases));
}

} // namespace

bool SweepAxis::numeric() const {
  for (const auto& v : values)
    if (!v.is_number()) return false;
  return true;
}

long SweepSpec::case_count() const {
  long n = 1;
  for (const auto& a : axes)
    n *= static_cast<long>(a.values.size());
  return n;
}

SweepSpec sweep_spec_from_json_text(const std::string& text, const std::string& source) {
  ojson doc = ojson::parse(text, nullptr, false, false);
  if (doc.is_discarded()) throw InputError(source, "not valid JSON");
  if (!doc.is_object()) throw InputError(source, "expected a JSON object, got " + type_name(doc));
  SweepSpec spec;
  spec.document = doc;
  for (const auto& [key, value] : doc.items()) {
    (void)value;
    if (key != "name" && key != "base" && key != "set" && key != "axes" && key != "accuracy")
      throw InputError(key, "unknown key in " + source + "; allowed: name, base, set, axes, accuracy");
  }
  if (doc.contains("name")) {
    if (!doc["name"].is_string())
      throw InputError("name", "expected a string, got " + type_name(doc["name"]));
    spec.name = doc["name"].get<std::string>();
  }

  spec.base = read_base(doc);
  apply_fixed_sets(doc, spec.base);
  spec.accuracy = read_accuracy(doc);
  read_axes(doc, spec);
  return spec;
}

SweepSpec sweep_spec_from_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("SPEC", "cannot read '" + path + "': " + std::strerror(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  return sweep_spec_from_json_text(ss.str(), path);
}

bool sweep_sets_precision(const SweepSpec& spec) {
  const ojson& doc = spec.document;
  if (doc.contains("set") && doc["set"].is_object() && doc["set"].contains("scheme.precision")) return true;
  for (const SweepAxis& axis : spec.axes)
    if (axis.key == "scheme.precision") return true;
  return false;
}

SweepCase sweep_case(const SweepSpec& spec, long index) {
  SweepCase c;
  c.index = index;
  c.scene = spec.base;
  c.values.resize(spec.axes.size());
  long rest = index;
  for (std::size_t k = spec.axes.size(); k-- > 0;) {
    const long n = static_cast<long>(spec.axes[k].values.size());
    c.values[k] = spec.axes[k].values[static_cast<std::size_t>(rest % n)];
    rest /= n;
  }
  try {
    for (std::size_t k = 0; k < spec.axes.size(); ++k)
      apply_set(c.scene, spec.axes[k].key + "=" + c.values[k].dump());
    if (spec.accuracy) {
      const ResolutionPlan plan = plan_resolution(c.scene, *spec.accuracy);
      c.scene = apply_resolution(c.scene, plan);
      c.note = plan.caveat;
      if (!sweep_sets_precision(spec)) {
        const PrecisionChoice choice = choose_precision(c.scene, plan);
        c.scene.scheme.precision = choice.precision;
        c.note += (c.note.empty() ? "" : "; ") + choice.reason;
      }
    }
    validate(c.scene);
  } catch (const Error& e) {
    c.refusal = e.what();
  }
  return c;
}

} // namespace indentlab
