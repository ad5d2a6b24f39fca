// The fuzzing dictionary (scene.dict) names every key of the scene schema:
// each key as a JSON string ("\"kappa\""), each dotted --set key
// ("material.kappa="), every enum value the presets use ("\"impact\"") and
// every field name.
// Keys and values come from the reader's own serialisation of the default
// scene and of every preset, so a key added to the schema without a
// dictionary entry fails here (the dictionary had fallen behind once:
// impact, receivers, geometry, units).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <string>

#include "indentlab/error.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"

namespace {

/// The dictionary's tokens: the quoted part of every `name="value"` line,
/// with \" and \\ unescaped (\xNN left as written: no schema key uses one).
std::set<std::string> dictionary_tokens() {
  std::ifstream in(INDENTLAB_FUZZ_DICT);
  EXPECT_TRUE(in) << INDENTLAB_FUZZ_DICT;
  std::set<std::string> tokens;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto open = line.find('"'), close = line.rfind('"');
    if (open == std::string::npos || close <= open) continue;
    std::string token;
    for (std::size_t i = open + 1; i < close; ++i) {
      if (line[i] == '\\' && i + 1 < close && (line[i + 1] == '"' || line[i + 1] == '\\')) ++i;
      token.push_back(line[i]);
    }
    tokens.insert(token);
  }
  return tokens;
}

/// s in double quotes (appended piecewise: GCC 12 warns, -Wrestrict, on
/// "\"" + s).
std::string quoted(const std::string& s) {
  std::string q(1, '"');
  q.append(s);
  q.push_back('"');
  return q;
}

/// Keys (as "\"key\"" and "dotted.key="), and enum-like string values.
void collect(const nlohmann::json& j, const std::string& prefix, std::set<std::string>& keys,
             std::set<std::string>& values) {
  for (const auto& [key, value] : j.items()) {
    keys.insert(quoted(key));
    const std::string dotted = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) {
      collect(value, dotted, keys, values);
      continue;
    }
    keys.insert(dotted + "=");
    if (key == "name" || key == "lesson") continue; // free text
    if (value.is_string() && !value.get<std::string>().empty())
      values.insert(quoted(value.get<std::string>()));
    if (value.is_array())
      for (const auto& v : value)
        if (v.is_string() && !v.get<std::string>().empty()) values.insert(quoted(v.get<std::string>()));
  }
}

} // namespace

TEST(FuzzDictionary, NamesEveryKeyOfTheSchemaAndEveryEnumValueOfThePresets) {
  const std::set<std::string> dict = dictionary_tokens();
  ASSERT_GT(dict.size(), 50u);
  std::set<std::string> keys, values;
  collect(indentlab::scene_to_json(indentlab::Scene{}), "", keys, values);
  for (const std::string& name : indentlab::preset_names())
    collect(indentlab::scene_to_json(indentlab::scene_from_preset(name)), "", keys, values);
  EXPECT_GT(keys.size(), 80u);
  // Every field name, from the allowed list the field parser gives.
  try {
    (void)indentlab::field_from_string("");
    ADD_FAILURE() << "the empty field name was accepted";
  } catch (const indentlab::InputError& e) {
    std::string list = e.what();
    list = list.substr(list.find("allowed: ") + 9);
    std::size_t fields = 0;
    for (std::size_t pos = 0; pos < list.size();) {
      std::size_t end = list.find_first_of(", ", pos);
      if (end == std::string::npos) end = list.size();
      if (end > pos) {
        values.insert(quoted(list.substr(pos, end - pos)));
        ++fields;
      }
      pos = end + 1;
    }
    EXPECT_GE(fields, 10u) << e.what();
  }
  for (const auto& k : keys)
    EXPECT_TRUE(dict.count(k)) << "scene.dict lacks " << k;
  for (const auto& v : values)
    EXPECT_TRUE(dict.count(v)) << "scene.dict lacks the value " << v;
}
