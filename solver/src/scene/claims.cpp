/// @file claims.cpp
/// A lesson's claims read from and written to a scene's JSON (values.hpp,
/// lesson_claim.hpp): each claim's form is checked here, its truth by
/// lesson.hpp.

#include <algorithm>
#include <cmath>

#include "indentlab/events.hpp"
#include "indentlab/lesson_claim.hpp"
#include "values.hpp"

namespace indentlab {

const std::vector<std::string>& claim_quantity_names() {
  static const std::vector<std::string> names = {"contact_speed",
                                                 "contact_speed_reference",
                                                 "edge_end",
                                                 "max_edge",
                                                 "max_edge_time",
                                                 "load_end",
                                                 "max_load",
                                                 "max_penetration",
                                                 "contact_time",
                                                 "restitution",
                                                 "energy_radiated_fraction",
                                                 "contact_left",
                                                 "contact_right"};
  return names;
}

const std::vector<std::string>& claim_regime_names() {
  static const std::vector<std::string> names = {"sub-Rayleigh", "transonic", "transonic (cR..c2)",
                                                 "transonic (c2..c1)", "supersonic"};
  return names;
}

const std::vector<std::string>& claim_event_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (int k = 0; k <= static_cast<int>(EventKind::ContactAgain); ++k)
      n.emplace_back(to_string(static_cast<EventKind>(k)));
    return n;
  }();
  return names;
}

namespace scene_detail {

namespace {

using nlohmann::json;

/// The string at obj[name] (key for messages), one of allowed.
std::string read_name(const json& obj, const char* name, const std::string& key,
                      const std::vector<std::string>& allowed) {
  std::string s;
  read_value(obj.at(name), key + "." + name, s);
  if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
    throw InputError(key + "." + name, show(obj.at(name)) + " is not one of: " + join(allowed));
  return s;
}

/// value and tolerance: value finite, tolerance finite and > 0, both or neither
/// (a Value claim needs both).
void read_number(const json& obj, const std::string& key, LessonClaim& c, bool required) {
  const bool has_value = obj.contains("value"), has_tol = obj.contains("tolerance");
  if (!has_value && !has_tol) {
    if (required)
      throw InputError(key + ".value", "missing: a quantity claim quotes a value and its tolerance");
    return;
  }
  if (has_value != has_tol)
    throw InputError(key + (has_value ? ".tolerance" : ".value"), "missing: value and tolerance go together");
  double v = 0, tol = 0;
  read_value(obj.at("value"), key + ".value", v);
  read_value(obj.at("tolerance"), key + ".tolerance", tol);
  if (!std::isfinite(v)) throw InputError(key + ".value", fmt(v) + ": allowed a finite number");
  if (!(tol > 0) || !std::isfinite(tol))
    throw InputError(key + ".tolerance", fmt(tol) + ": allowed range (0, inf)");
  c.value = v;
  c.tolerance = tol;
}

LessonClaim read_claim(const json& obj, const std::string& key) {
  static const std::vector<std::string> allowed = {"regime", "quantity",  "event",
                                                   "value",  "tolerance", "absent"};
  if (!obj.is_object()) type_error(key, obj, "an object with one of the keys regime, quantity, event");
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
      throw InputError(key + "." + sanitize(it.key()), "unknown key; allowed: " + join(allowed));
  const int kinds = int(obj.contains("regime")) + int(obj.contains("quantity")) + int(obj.contains("event"));
  if (kinds != 1)
    throw InputError(key, "a claim has exactly one of the keys regime, quantity, event (found " +
                              std::to_string(kinds) + ")");
  LessonClaim c;
  if (obj.contains("regime")) {
    c.kind = ClaimKind::Regime;
    c.regime = read_name(obj, "regime", key, claim_regime_names());
    if (obj.size() != 1) throw InputError(key, "a regime claim has no other key");
  } else if (obj.contains("quantity")) {
    c.kind = ClaimKind::Value;
    c.quantity = read_name(obj, "quantity", key, claim_quantity_names());
    if (obj.contains("absent")) throw InputError(key + ".absent", "only an event claim can be absent");
    read_number(obj, key, c, true);
  } else {
    c.kind = ClaimKind::Event;
    c.event = read_name(obj, "event", key, claim_event_names());
    if (obj.contains("absent")) read_value(obj.at("absent"), key + ".absent", c.absent);
    read_number(obj, key, c, false);
    if (c.absent && c.value) throw InputError(key + ".value", "an absent event has no time");
  }
  return c;
}

} // namespace

void read_value(const json& v, const std::string& key, std::vector<LessonClaim>& out) {
  if (!v.is_array()) type_error(key, v, "an array of claims");
  std::vector<LessonClaim> claims;
  for (std::size_t i = 0; i < v.size(); ++i)
    claims.push_back(read_claim(v[i], key + "[" + std::to_string(i) + "]"));
  out = std::move(claims);
}

json claims_to_json(const std::vector<LessonClaim>& claims) {
  json a = json::array();
  for (const LessonClaim& c : claims) {
    json o = json::object();
    switch (c.kind) {
    case ClaimKind::Regime: o["regime"] = c.regime; break;
    case ClaimKind::Value: o["quantity"] = c.quantity; break;
    case ClaimKind::Event:
      o["event"] = c.event;
      if (c.absent) o["absent"] = true;
      break;
    }
    if (c.value) {
      o["value"] = *c.value;
      o["tolerance"] = c.tolerance;
    }
    a.push_back(std::move(o));
  }
  return a;
}

} // namespace scene_detail

} // namespace indentlab
