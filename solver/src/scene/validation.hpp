#pragma once
/// @file validation.hpp
/// The checks of validate() (scene.hpp), one function per section, and the
/// helpers they share (internal to solver/src/scene/). validate.cpp calls
/// them in a fixed order: a scene with several faults always names the same
/// one. Each throws InputError naming the key, its value and the allowed
/// range; the ones given `warnings` append warnings for the caller to print.

#include <string>
#include <utility>
#include <vector>

#include "indentlab/scene.hpp"

namespace indentlab::scene_detail {

// Helpers (checks.cpp).

/// "[lo, hi)" and the like.
std::string range_text(double lo, bool lo_open, double hi, bool hi_open);
/// key = v within lo .. hi, each end open or closed.
void check_range(const std::string& key, double v, double lo, bool lo_open, double hi, bool hi_open);
/// A key's fixed allowed range, lo .. hi, each end open or closed.
struct KeyRange {
  double lo;
  bool lo_open;
  double hi;
  bool hi_open;
};
/// The fixed range of a scalar key (validate's, in program units), or
/// nullptr for a key without one: the one table of these ranges, also read
/// where a value given with an SI unit is checked in that unit (unit_input.cpp).
const KeyRange* key_range(const std::string& key);
/// key = v within key_range(key).
void check_range(const std::string& key, double v);
/// key = v within [lo, hi].
void check_int_range(const std::string& key, int v, int lo, int hi);
void check_finite(const std::string& key, double v);
/// Every x and y of a table finite; the error names the point, key[i].
void check_table_finite(const std::string& key, const PointTable& t);
/// "[x, y]".
std::string pair_text(const std::pair<double, double>& p);
/// A table starting at (0, 0): abscissa strictly increasing, value
/// non-decreasing when `monotone` (a profile; a motion table may go down as
/// well as up: receding contact, docs/impact.md). xs/ys name the columns in
/// messages ("x", "h"). The interpolant is C1 either way (punch.hpp).
void check_table(const std::string& key, const PointTable& t, const char* xs, const char* ys,
                 const char* what, bool monotone = true);

// Sections, in the order validate() calls them.

/// Every double finite (NaN/inf can only come from code or 1e999); validate.cpp.
void check_all_finite(const Scene& s);
/// material.kappa (validate_material.cpp).
void check_material(const Scene& s);
/// The active punch shape's parameters (validate_punch.cpp).
void check_punch(const Scene& s);
/// time.t_end (validate_motion.cpp); before the motion, whose table's end is compared with it.
void check_time(const Scene& s);
/// The active motion kind's parameters (validate_motion.cpp).
void check_motion(const Scene& s);
/// friction.mu when contact = friction (validate_contact.cpp).
void check_contact(const Scene& s);
/// The one place that refuses combinations an engine does not implement
/// (validate_geometry.cpp).
void refuse_unsupported_combinations(const Scene& s);
/// A sphere larger than the largest penetration (validate_punch.cpp).
void check_sphere_clears_penetration(const Scene& s);
/// grid.dx, grid.width, grid.depth, grid.courant (validate_grid.cpp).
void check_grid(const Scene& s);
/// scheme.threads (validate_boundary.cpp).
void check_scheme(const Scene& s);
/// boundary.layer_cells (validate_boundary.cpp).
void check_boundary(const Scene& s);
/// output.* (validate_output.cpp).
void check_output(const Scene& s);
/// units.material (a warning if its kappa differs) and units.d (validate_material.cpp).
void check_units(const Scene& s, std::vector<std::string>& warnings);
/// Receivers inside the computed half domain (validate_output.cpp).
void check_receivers(const Scene& s);
/// The grid's memory, before anything is allocated (validate_grid.cpp).
void check_memory(const Scene& s);
/// The step count (validate_grid.cpp).
void check_step_count(const Scene& s);
/// The contact region inside the domain, clear of the damping layer (validate_grid.cpp).
void check_contact_region(const Scene& s);
/// Reflections from a fixed far boundary, or a damping layer that the
/// waves reach, before t_end (validate_boundary.cpp).
void far_boundary_warnings(const Scene& s, std::vector<std::string>& warnings);

} // namespace indentlab::scene_detail
