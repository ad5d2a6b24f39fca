#pragma once
/// @file unit_input.hpp
/// Values written with an SI unit on input ("motion.V=120m/s", "grid.dx=0.2mm",
/// "time.t_end=3us"; docs/units.md, "Values with units"): the number and its
/// unit converted to the program's units (velocities in c1, lengths in d,
/// times in d/c1, accelerations in c1^2/d) with the scene's material (its c1)
/// and length scale d. apply_set (scene.hpp) and the GUI's fields use it.

#include <optional>
#include <string>

#include "indentlab/scene.hpp"
#include "indentlab/units.hpp"

namespace indentlab {

/// The quantity a scalar scene key is measured in, if it takes SI units on
/// input (motion.V: Velocity, grid.dx: Length, time.t_end: Time, ...);
/// std::nullopt for dimensionless keys and keys without a unit table.
/// units.d, the length scale itself, is a Length in metres.
std::optional<Quantity> key_quantity(const std::string& key);

/// The SI units a key accepts, as typed ("m/s, km/s"); "" if none.
std::string allowed_units(const std::string& key);

/// text as "NUMBER UNIT" (spaces optional: "120m/s", "0.2 mm", "3µs") for the
/// key, in the program's units given s.units (material and d).
/// std::nullopt if text is not a number followed by a unit (a plain number,
/// a word). Throws InputError(key, ...) naming the key, the unit given and
/// the units allowed when the key takes no unit or not this one, and when
/// the scene has no material (units.material) to convert with. units.d
/// converts to metres and needs no material.
std::optional<double> value_with_unit(const Scene& s, const std::string& key, const std::string& text);

/// value_with_unit(s, key, text), the value then held to the key's fixed
/// range (validate's), the error given in the unit typed as well as in the
/// program's: "motion.U = '20 km/s' (3.39 c1): allowed range [0, 17.7] km/s
/// ([0, 3] c1 with steel's c1 = 5900 m/s and d = 0.01 m)". apply_set uses it,
/// so that --set, sweeps and the Python module refuse an SI value in its unit.
std::optional<double> checked_value_with_unit(const Scene& s, const std::string& key,
                                              const std::string& text);

/// The same with the scale given directly (the GUI's chosen material and d):
/// std::nullopt for `scale` is "no material chosen".
std::optional<double> value_with_unit(const std::optional<UnitScale>& scale, const std::string& key,
                                      const std::string& text);

} // namespace indentlab
