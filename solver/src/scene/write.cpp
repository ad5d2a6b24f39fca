/// @file write.cpp
/// A Scene back to JSON, every key, defaults included (scene.hpp).

#include <optional>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "indentlab/scene.hpp"
#include "sections.hpp"
#include "values.hpp"

namespace indentlab {

using nlohmann::json;

namespace {

/// visit_scene's writer: each member into the key of its object, an enum by
/// its JSON name, a point table as an array of [x, y] pairs, an optional
/// value only when it is set (a scene without it writes what it wrote before),
/// motion.U as its number or its table (neither when the punch does not slide).
struct KeyWriter {
  json& object;
  template <class T> void value(const char* key, const T& member) const {
    if constexpr (std::is_same_v<T, PointTable>) {
      object[key] = table(member);
    } else if constexpr (std::is_same_v<T, scene_detail::SlidingSpeedKey<const MotionSpec>>) {
      if (member.motion.U)
        object[key] = *member.motion.U;
      else if (!member.motion.U_table.empty())
        object[key] = table(member.motion.U_table);
    } else if constexpr (std::is_same_v<T, std::vector<LessonClaim>>) {
      object[key] = scene_detail::claims_to_json(member);
    } else if constexpr (std::is_same_v<T, std::optional<double>>) {
      if (member) object[key] = *member;
    } else {
      object[key] = member;
    }
  }
  static json table(const PointTable& points) {
    json a = json::array();
    for (const auto& p : points)
      a.push_back(json::array({p.first, p.second}));
    return a;
  }
  template <class E, std::size_t N>
  void choice(const char* key, const scene_detail::EnumName<E> (&names)[N], E member) const {
    object[key] = scene_detail::enum_name(names, member);
  }
  template <class Fill> void section(const char* name, Fill fill) const {
    KeyWriter keys{object[name]};
    fill(keys);
  }
  template <class Fill> void section_if(const char* name, bool present, Fill fill) const {
    if (present) section(name, fill);
  }
};

} // namespace

json scene_to_json(const Scene& s) {
  json j = json::object();
  KeyWriter writer{j};
  scene_detail::visit_scene(s, writer);
  return j;
}

std::string scene_to_json_text(const Scene& s, int indent) {
  return scene_to_json(s).dump(indent, ' ', false, json::error_handler_t::replace);
}

} // namespace indentlab
