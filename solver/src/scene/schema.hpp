#pragma once
/// @file schema.hpp
/// The scene's schema (internal to solver/src/scene/): the allowed keys of
/// every section, in schema order, and the JSON names of the enums.

#include <cstddef>
#include <string>
#include <vector>

#include "indentlab/scene.hpp"

namespace indentlab::scene_detail {

/// Allowed keys of a section ("punch", ...) in schema order; "" gives the
/// top-level keys; a section without sub-keys gives an empty list.
const std::vector<std::string>& section_keys(const std::string& section);

/// The strings of v separated by sep.
std::string join(const std::vector<std::string>& v, const char* sep = ", ");

/// motion.U as the scene's visitors see it (sections.hpp): a number
/// (MotionSpec::U) or a table of U(t) (MotionSpec::U_table), one JSON key.
/// Motion is MotionSpec, or const MotionSpec for the writer and the lister.
template <class Motion> struct SlidingSpeedKey { Motion& motion; };

/// One enum value and its JSON name.
template <class E> struct EnumName {
  E value;
  const char* name;
};

inline constexpr EnumName<PunchShape> kShapes[] = {
    {PunchShape::Wedge, "wedge"}, {PunchShape::Parabola, "parabola"}, {PunchShape::Profile, "profile"},
    {PunchShape::Power, "power"}, {PunchShape::Cone, "cone"},         {PunchShape::Sphere, "sphere"}};
inline constexpr EnumName<Geometry> kGeometries[] = {{Geometry::Plane, "plane"},
                                                     {Geometry::Axisymmetric, "axisymmetric"}};
inline constexpr EnumName<MotionKind> kMotions[] = {{MotionKind::Velocity, "velocity"},
                                                    {MotionKind::Acceleration, "acceleration"},
                                                    {MotionKind::Table, "table"},
                                                    {MotionKind::Impact, "impact"}};
inline constexpr EnumName<ContactKind> kContacts[] = {{ContactKind::Smooth, "smooth"},
                                                      {ContactKind::Adhesive, "adhesive"},
                                                      {ContactKind::Friction, "friction"}};
inline constexpr EnumName<SurfaceScheme> kSurfaces[] = {{SurfaceScheme::Sbp, "sbp"},
                                                        {SurfaceScheme::Paper, "paper"}};
inline constexpr EnumName<Precision> kPrecisions[] = {{Precision::Double, "double"},
                                                      {Precision::Float, "float"}};
inline constexpr EnumName<FarBoundary> kFars[] = {{FarBoundary::Absorbing, "absorbing"},
                                                  {FarBoundary::Fixed, "fixed"}};

/// The JSON name of v in table ("?" if absent).
template <class E, std::size_t N> const char* enum_name(const EnumName<E> (&table)[N], E v) {
  for (const auto& e : table)
    if (e.value == v) return e.name;
  return "?";
}

} // namespace indentlab::scene_detail
