#pragma once
/// @file values.hpp
/// Reading typed values from a scene's JSON (internal to solver/src/scene/).
/// `key` is always the full dotted key; every error is an InputError naming it.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "indentlab/error.hpp"
#include "schema.hpp"
#include "text.hpp"

namespace indentlab::scene_detail {

/// Throws InputError(key, "expected <expected>, got <type> <value>").
[[noreturn]] void type_error(const std::string& key, const nlohmann::json& v, const char* expected);

/// Throws InputError naming the first key of obj that section_keys(section) does not allow.
void check_keys(const nlohmann::json& obj, const std::string& section);

void read_value(const nlohmann::json& v, const std::string& key, double& out);
/// A number; its presence sets the optional.
void read_value(const nlohmann::json& v, const std::string& key, std::optional<double>& out);
/// motion.U: a number (MotionSpec::U) or an array of [t, U] pairs
/// (MotionSpec::U_table); either one clears the other.
void read_value(const nlohmann::json& v, const std::string& key, SlidingSpeedKey<MotionSpec>& out);
/// An integer within int's range; a float only if it is a whole number.
void read_value(const nlohmann::json& v, const std::string& key, int& out);
void read_value(const nlohmann::json& v, const std::string& key, bool& out);
/// A string of valid UTF-8.
void read_value(const nlohmann::json& v, const std::string& key, std::string& out);
/// An array of [x, y] pairs of numbers.
void read_value(const nlohmann::json& v, const std::string& key, PointTable& out);
void read_value(const nlohmann::json& v, const std::string& key, std::vector<std::string>& out);
/// A lesson's claims (lesson_claim.hpp): an array of objects, each with
/// exactly one of "regime", "quantity", "event" and the keys that kind allows
/// (claims.cpp).
void read_value(const nlohmann::json& v, const std::string& key, std::vector<LessonClaim>& out);
/// The claims as the reader reads them back.
nlohmann::json claims_to_json(const std::vector<LessonClaim>& claims);

/// One of the names of an enum's table.
template <class E, std::size_t N>
void read_enum(const nlohmann::json& v, const std::string& key, const EnumName<E> (&table)[N], E& out) {
  std::vector<std::string> names;
  for (const auto& e : table)
    names.emplace_back(e.name);
  if (!v.is_string()) type_error(key, v, ("one of the strings " + join(names)).c_str());
  const auto& s = v.get_ref<const std::string&>();
  for (const auto& e : table) {
    if (s == e.name) {
      out = e.value;
      return;
    }
  }
  throw InputError(key, show(v) + " is not one of: " + join(names));
}

/// Visits one section: checks it is an object with known keys.
class Section {
public:
  Section(const nlohmann::json& root, std::string name) : name_(std::move(name)) {
    auto it = root.find(name_);
    if (it == root.end()) return;
    if (!it->is_object()) type_error(name_, *it, "an object");
    check_keys(*it, name_);
    obj_ = &*it;
  }
  template <class T> void read(const char* key, T& out) const {
    if (const nlohmann::json* v = find(key)) read_value(*v, name_ + "." + key, out);
  }
  template <class E, std::size_t N>
  void read_enum_key(const char* key, const EnumName<E> (&table)[N], E& out) const {
    if (const nlohmann::json* v = find(key)) read_enum(*v, name_ + "." + key, table, out);
  }

private:
  const nlohmann::json* find(const char* key) const {
    if (!obj_) return nullptr;
    auto it = obj_->find(key);
    return it == obj_->end() ? nullptr : &*it;
  }
  std::string name_;
  const nlohmann::json* obj_ = nullptr;
};

} // namespace indentlab::scene_detail
