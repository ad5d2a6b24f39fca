#pragma once
/// @file scene.hpp
/// Scene description: material, punch, motion, contact, grid, time, scheme,
/// boundaries and output (docs/method.md sections 1-3). A scene is read from
/// JSON, edited by dotted `--set` keys, and validated before any run.
/// All quantities are dimensionless (docs/method.md section 2: lengths in d,
/// time in d/c1, velocities over c1, stresses in lam + 2 mu).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "indentlab/lesson_claim.hpp"

namespace indentlab {

enum class PunchShape { Wedge, Parabola, Profile, Power, Cone, Sphere };
/// Plane strain in (x, y), or axisymmetric in (r, z) about x = 0 (docs/axisymmetric.md):
/// the same grid keys, x read as r and y as z.
enum class Geometry { Plane, Axisymmetric };
/// Prescribed p(t) (velocity, acceleration, table), or Impact: a rigid punch
/// of mass M striking at V0, M p'' = F - P (docs/method.md section 6.2).
enum class MotionKind { Velocity, Acceleration, Table, Impact };
/// Contact law under the punch: smooth (no shear), adhesive (no slip), or
/// Coulomb friction (stick or slip, |shear| <= mu * pressure; docs/friction.md).
enum class ContactKind { Smooth, Adhesive, Friction };
/// Surface closure: the paper's first-order one-sided closure with the
/// iterated grid-point edge (section 3), or the second-order half-cell
/// summation-by-parts row with nodal contact (section 4, "what a probe found").
enum class SurfaceScheme { Paper, Sbp };
enum class Precision { Double, Float };
/// Far boundaries x = width, y = depth: clamped (u = v = 0) or a damping layer.
enum class FarBoundary { Fixed, Absorbing };

/// A table of (abscissa, value) points, strictly increasing abscissae.
using PointTable = std::vector<std::pair<double, double>>;

struct MaterialSpec {
  double kappa = 0.3; ///< (c2/c1)^2, in (0, 1/2]
};

struct PunchSpec {
  PunchShape shape = PunchShape::Wedge;
  double tan_theta = 0.1; ///< wedge: f = p - |x| tan(theta)
  double b = 0.4;         ///< parabola: f = p - b x^2 (b in 1/d)
  PointTable points;      ///< profile: (x, h) with h(0) = 0, h non-decreasing
  double k = 0.1;         ///< power law h = k x^n
  double n = 1.5;
  double radius = 1.0; ///< sphere: the exact cap h = R - sqrt(R^2 - x^2) (R in d)
  // cone: h = |x| tan_theta (the wedge's profile; in r-z a cone)
};

struct MotionSpec {
  MotionKind kind = MotionKind::Velocity;
  double V = 0.0273861; ///< p = V t (V/c1)
  double a = 0.08;      ///< p = a t^2 / 2 (a d / c1^2)
  PointTable points;    ///< table (t, p), t increasing, first t = 0, p(0) = 0; p may go down
  double mass = 0.5;    ///< impact: punch mass per unit length, in rho d^2 (axisymmetric: mass in rho d^3)
  double V0 = 0.1;      ///< impact: speed at first touch (t = 0), over c1
  double force =
      0.0; ///< impact: constant force pushing the punch, per unit length, in (lam+2mu) d (axisymmetric: d^2)
  /// Sliding (docs/sliding.md): the punch's horizontal speed U/c1, constant,
  /// x_p(t) = U t, with any of the vertical motions above; plane strain only.
  /// Absent (and no U_table): the punch does not slide and the run is the
  /// symmetric half domain x >= 0. Present (0 included): the whole width
  /// x in [-width, width].
  std::optional<double> U;
  /// Sliding with a speed that changes: the table (t, U/c1) of U(t), t
  /// increasing from 0 to at least time.t_end, interpolated as motion.points
  /// is (monotone cubic), x_p(t) its exact integral. The JSON key "U" holds
  /// either a number (U) or this table; at most one of the two is set.
  PointTable U_table;
};

/// Coulomb friction (contact = friction only; docs/friction.md).
struct FrictionSpec {
  double mu = 0.3; ///< friction coefficient, >= 0 (0: smooth contact; large: adhesive)
};

struct GridSpec {
  double dx = 0.02;     ///< h = dx = dy, in d
  double courant = 0.5; ///< c1 dt / h
  double width = 2.0;   ///< computed half-width (x in [0, width]; sliding: [-width, width])
  double depth = 2.0;   ///< computed depth (y in [0, depth])
};

struct TimeSpec {
  double t_end = 1.0; ///< end time in d/c1
};

struct SchemeSpec {
  SurfaceScheme surface = SurfaceScheme::Sbp;
  Precision precision = Precision::Double;
  int threads = 0;           ///< 0: all hardware threads
  bool active_region = true; ///< skip cells no wave can have reached yet
};

struct BoundarySpec {
  FarBoundary far = FarBoundary::Absorbing;
  int layer_cells = 30; ///< thickness of the damping layer, in cells
};

struct OutputSpec {
  double snapshot_interval = 0.0;  ///< time between field snapshots; 0: none
  std::vector<std::string> fields; ///< field names written in snapshots
  int surface_every = 1;           ///< store surface histories every N steps
  /// Fields sampled at the receivers every step besides u and v (always
  /// recorded); names as in `fields`.
  std::vector<std::string> receiver_fields;
};

/// Physical units for display (docs/units.md): a material preset and the
/// length scale d. The solver itself stays dimensionless.
struct UnitsSpec {
  std::string material; ///< "" (dimensionless only) or a preset of units.hpp ("steel")
  double d = 0.01;      ///< the length scale d, in metres
};

/// Complete scene. Construct with defaults (the Fig. 2 case), from_json,
/// then validate().
struct Scene {
  Geometry geometry = Geometry::Plane;
  MaterialSpec material;
  PunchSpec punch;
  MotionSpec motion;
  ContactKind contact = ContactKind::Smooth;
  /// Written and read only with contact = friction ("friction": {"mu": ...}).
  FrictionSpec friction;
  GridSpec grid;
  TimeSpec time;
  SchemeSpec scheme;
  BoundarySpec boundary;
  OutputSpec output;
  UnitsSpec units;
  /// Receivers (x, y) in d, 0 <= x <= grid.width, 0 <= y <= grid.depth (the
  /// computed half x >= 0): u, v and output.receiver_fields are sampled there
  /// every step by bilinear interpolation of the nodal values (receivers.hpp).
  PointTable receivers;
  std::string name; ///< preset or file stem, informational
  /// Teaching text of a preset (what is shown, what to watch, the number to
  /// compare with), informational; empty for user scenes.
  std::string lesson;
  /// The lesson's claims as data (lesson_claim.hpp), checked against the run
  /// by lesson.hpp; empty for user scenes.
  std::vector<LessonClaim> claims;

  /// The punch slides (motion.U given, a number or a table): the whole width is computed.
  bool sliding() const { return motion.U.has_value() || !motion.U_table.empty(); }
  /// Number of grid points along x and y: x_i = x_origin() + i h, i = 0..nx-1.
  int nx() const;
  /// x of node 0: 0 (the half domain x >= 0), or -grid.width when sliding.
  double x_origin() const;
  int ny() const;
  /// Time step and step count: dt = t_end / steps with
  /// steps = max(1, ceil(t_end / (courant h) - 1e-9)) (a quotient a rounding
  /// error above an integer takes that integer).
  int steps() const;
  double dt() const;
  /// Stability bound on c1 dt / h: (7), 1 / sqrt(1 + kappa), for the paper's
  /// closure; the (lower or equal) bound of the SBP closure for "sbp"; the
  /// axisymmetric SBP bound (axisym_courant_limit) in the axisymmetric geometry.
  double courant_limit() const;
  /// Bytes the solver will allocate for this scene (fields, work arrays).
  double memory_bytes() const;
};

/// Parse a scene from JSON text. Throws InputError naming the key on a type
/// error, unknown key, or malformed document. Does not validate ranges.
Scene scene_from_json_text(const std::string& text, const std::string& source = "scene");
Scene scene_from_json(const nlohmann::json& j);
/// Read a scene file (UTF-8 JSON). Throws InputError("scene", ...) if unreadable.
Scene scene_from_file(const std::string& path);
/// A preset by name ("fig2" ... "fig7"); throws InputError("preset", ...).
Scene scene_from_preset(const std::string& name);
/// Names of the presets built in.
std::vector<std::string> preset_names();

/// Serialise (every key, including defaults).
nlohmann::json scene_to_json(const Scene& s);
std::string scene_to_json_text(const Scene& s, int indent = 2);

/// Apply one dotted assignment "punch.tan_theta=0.2". The value is parsed
/// as JSON when it parses (numbers, arrays, true/false), else as a string.
/// Throws InputError naming the key.
void apply_set(Scene& s, const std::string& assignment);

/// Why `s` does not read the dotted `key`, or "" if it does: a punch key of
/// another shape ("punch.b" of a wedge), a motion key of another kind
/// ("motion.V" of a constant acceleration), boundary.layer_cells of a fixed
/// far boundary. A key the scene does not read cannot change its run.
std::string unread_key_reason(const Scene& s, const std::string& key);

/// Range checks of every value (docs/method.md sections 1-3). Throws InputError
/// with the key, the value and the allowed range. Returns warnings (for
/// example: a far-boundary reflection can reach the surface region before
/// t_end) for the caller to print.
std::vector<std::string> validate(const Scene& s);

/// Field names allowed in output.fields, in schema order: u, v, speed,
/// displacement, div, curl, sigma_xx, sigma_yy, sigma_xy, max_shear.
const std::vector<std::string>& field_names();

/// Names used in JSON for the enums.
const char* to_string(PunchShape);
const char* to_string(Geometry);
const char* to_string(MotionKind);
const char* to_string(ContactKind);
const char* to_string(SurfaceScheme);
const char* to_string(Precision);
const char* to_string(FarBoundary);

} // namespace indentlab
