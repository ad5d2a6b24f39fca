/// @file read.cpp
/// A Scene from a parsed document, from JSON text, from a file or from a
/// built-in preset (scene.hpp; the schema in schema.hpp).

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "indentlab/error.hpp"
#include "indentlab/scene.hpp"
#include "parse.hpp"
#include "presets.hpp"
#include "schema.hpp"
#include "sections.hpp"
#include "text.hpp"
#include "values.hpp"

namespace indentlab {

namespace scene_detail {

namespace {

using nlohmann::json;

/// visit_scene's reader of a section: each key found in it read into its member.
struct SectionReader {
  Section section;
  template <class T> void value(const char* key, T& out) const { section.read(key, out); }
  template <class E, std::size_t N>
  void choice(const char* key, const EnumName<E> (&names)[N], E& out) const {
    section.read_enum_key(key, names, out);
  }
};

/// visit_scene's reader: each top-level key found in the document read into
/// its member, a section's keys checked against the schema first (Section).
class SceneReader {
public:
  explicit SceneReader(const json& j) : j_(j) {}
  template <class T> void value(const char* key, T& out) const {
    if (auto it = j_.find(key); it != j_.end()) read_value(*it, key, out);
  }
  template <class E, std::size_t N>
  void choice(const char* key, const EnumName<E> (&names)[N], E& out) const {
    if (auto it = j_.find(key); it != j_.end()) read_enum(*it, key, names, out);
  }
  template <class Fill> void section(const char* name, Fill fill) const {
    SectionReader keys{Section(j_, name)};
    fill(keys);
  }
  // A section of one choice only (friction: contact = friction); `present`
  // is that choice as read so far (the choice is visited before it).
  template <class Fill> void section_if(const char* name, bool present, Fill fill) const {
    if (!j_.contains(name)) return;
    if (!present)
      throw InputError(name, std::string("the '") + name + "' section is only valid with \"contact\": \"" +
                                 name + "\" (contact is " + show(j_.value("contact", json("smooth"))) + ")");
    section(name, fill);
  }

private:
  const json& j_;
};

Scene parse_scene(const json& j) {
  if (!j.is_object())
    throw InputError("scene", "expected a JSON object at the top level, got " + std::string(j.type_name()) +
                                  " " + show(j));
  check_keys(j, "");
  Scene s;
  SceneReader reader(j);
  visit_scene(s, reader);
  return s;
}

} // namespace

Scene scene_from_parsed(const json& j) {
  try {
    return parse_scene(j);
  } catch (const json::exception& e) {
    throw InputError("scene", strip_nlohmann(e.what()));
  }
}

} // namespace scene_detail

using nlohmann::json;
using namespace scene_detail;

Scene scene_from_json(const json& j) {
  return scene_from_parsed(j);
}

Scene scene_from_json_text(const std::string& text, const std::string& source) {
  return scene_from_parsed(parse_text(text, source));
}

Scene scene_from_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError("scene", "cannot read '" + sanitize(path) + "': " + std::strerror(errno));
  std::string text;
  char buf[65536];
  std::size_t got = 0;
  while ((got = std::fread(buf, 1, sizeof buf, f)) > 0)
    text.append(buf, got);
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) throw InputError("scene", "cannot read '" + sanitize(path) + "': " + std::strerror(err));
  const json j = parse_text(text, sanitize(path));
  Scene s = scene_from_parsed(j);
  if (!j.contains("name")) s.name = std::filesystem::path(path).stem().string();
  return s;
}

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& p : detail::embedded_presets())
    names.push_back(p.first);
  std::sort(names.begin(), names.end());
  return names;
}

Scene scene_from_preset(const std::string& name) {
  for (const auto& [n, text] : detail::embedded_presets()) {
    if (n != name) continue;
    const json j = parse_text(text, "preset '" + name + "'");
    Scene s = scene_from_parsed(j);
    if (!j.contains("name")) s.name = name;
    return s;
  }
  throw InputError("preset", "unknown preset '" + sanitize(name) + "'; available: " + join(preset_names()));
}

} // namespace indentlab
