/// @file set.cpp
/// A dotted assignment "punch.tan_theta=0.2" applied to a Scene (scene.hpp):
/// the key walked through the schema, the value parsed as JSON when it
/// parses, or as a number with an SI unit for a numeric key (unit_input.hpp),
/// the whole scene read again so that every type check applies.

#include <algorithm>
#include <optional>

#include <nlohmann/json.hpp>

#include "indentlab/error.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/unit_input.hpp"
#include "parse.hpp"
#include "schema.hpp"
#include "text.hpp"

namespace indentlab {

using nlohmann::json;
using namespace scene_detail;

void apply_set(Scene& s, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos)
    throw InputError("--set",
                     "'" + sanitize(assignment) + "': expected key=value (e.g. punch.tan_theta=0.2)");
  auto trim = [](std::string t) {
    const char* ws = " \t\r\n";
    const auto b = t.find_first_not_of(ws);
    if (b == std::string::npos) return std::string();
    return t.substr(b, t.find_last_not_of(ws) - b + 1);
  };
  const std::string key = sanitize(trim(assignment.substr(0, eq)));
  const std::string text = assignment.substr(eq + 1);
  if (key.empty())
    throw InputError("--set", "'" + sanitize(assignment) + "': empty key (expected key=value)");

  try {
    json j = scene_to_json(s);
    json* node = &j;
    std::string section; // dotted prefix walked so far
    bool optional_value = false;
    std::size_t start = 0;
    while (true) {
      const auto dot = key.find('.', start);
      const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      const std::string here = section.empty() ? part : section + "." + part;
      if (part.empty()) throw InputError(key, "empty component in dotted key '" + key + "'");
      if (!node->is_object())
        throw InputError(key, "'" + section + "' is a value, not a section; cannot set '" + key + "'");
      const auto& allowed = section_keys(section);
      if (std::find(allowed.begin(), allowed.end(), part) == allowed.end())
        throw InputError(here, "unknown key; allowed: " + join(allowed));
      // motion.U is the one optional value: a scene without it can be given one.
      optional_value = section == "motion" && part == "U" && dot == std::string::npos;
      if (!node->contains(part) && !optional_value)
        throw InputError(here, "not part of this scene: the '" + part +
                                   "' section belongs to one choice only (friction: contact=friction); "
                                   "set that first");
      node = &(*node)[part];
      section = here;
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    json value = json::parse(text, nullptr, false, false);
    // A number with a unit, as typed ("120m/s") or as a JSON string (the Python module's changes).
    // motion.U takes a speed with a unit whether it is absent, a number or a table.
    std::optional<double> converted;
    const bool numeric = node->is_number() || optional_value;
    if (numeric && (value.is_discarded() || value.is_string()))
      converted = checked_value_with_unit(s, key, value.is_string() ? value.get<std::string>() : text);
    if (converted)
      value = *converted;
    else if (value.is_discarded())
      value = text;
    *node = std::move(value);
    // A section of one choice leaves with it (friction with contact = friction).
    if (j.value("contact", json()) != json("friction")) j.erase("friction");
    s = scene_from_parsed(j);
  } catch (const json::exception& e) {
    throw InputError(key, strip_nlohmann(e.what()));
  }
}

} // namespace indentlab
