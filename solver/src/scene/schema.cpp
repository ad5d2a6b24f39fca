/// @file schema.cpp
/// The scene's keys (listed from sections.hpp) and enum names (schema.hpp),
/// the field names and the enums' to_string (scene.hpp).

#include "schema.hpp"

#include <utility>

#include "sections.hpp"

namespace indentlab {

namespace scene_detail {

namespace {

/// A section's keys in schema order (visit_scene's visitor of a section).
struct SectionKeys {
  std::vector<std::string> names;
  template <class T> void value(const char* key, const T&) { names.emplace_back(key); }
  template <class E, std::size_t N> void choice(const char* key, const EnumName<E> (&)[N], E) {
    names.emplace_back(key);
  }
};

/// visit_scene's key lister: the top-level keys (names) and each section's
/// keys, in schema order.
struct KeyLister : SectionKeys {
  std::vector<std::pair<std::string, std::vector<std::string>>> sections;
  template <class Fill> void section(const char* name, Fill fill) {
    SectionKeys keys;
    fill(keys);
    names.emplace_back(name);
    sections.emplace_back(name, std::move(keys.names));
  }
  template <class Fill> void section_if(const char* name, bool, Fill fill) { section(name, fill); }
};

const KeyLister& schema_keys() {
  static const KeyLister keys = [] {
    KeyLister lister;
    const Scene defaults;
    visit_scene(defaults, lister);
    return lister;
  }();
  return keys;
}

} // namespace

const std::vector<std::string>& section_keys(const std::string& section) {
  static const std::vector<std::string> none;
  const KeyLister& keys = schema_keys();
  if (section.empty()) return keys.names;
  for (const auto& [name, names] : keys.sections)
    if (name == section) return names;
  return none;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += sep;
    out += v[i];
  }
  return out;
}

} // namespace scene_detail

using namespace scene_detail;

const std::vector<std::string>& field_names() {
  static const std::vector<std::string> names = {"u",        "v",         "speed",    "displacement",
                                                 "div",      "curl",      "sigma_xx", "sigma_yy",
                                                 "sigma_xy", "max_shear", "sigma_tt"};
  return names;
}

const char* to_string(PunchShape v) {
  return enum_name(kShapes, v);
}
const char* to_string(Geometry v) {
  return enum_name(kGeometries, v);
}
const char* to_string(MotionKind v) {
  return enum_name(kMotions, v);
}
const char* to_string(ContactKind v) {
  return enum_name(kContacts, v);
}
const char* to_string(SurfaceScheme v) {
  return enum_name(kSurfaces, v);
}
const char* to_string(Precision v) {
  return enum_name(kPrecisions, v);
}
const char* to_string(FarBoundary v) {
  return enum_name(kFars, v);
}

} // namespace indentlab
