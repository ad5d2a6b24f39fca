#include "indentlab/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "indentlab/analytic.hpp"
#include "indentlab/geometry_words.hpp"

namespace indentlab {

Regime classify_speed(double alpha, double kappa) {
  const double cR = analytic::rayleigh_speed(kappa), c2 = std::sqrt(kappa);
  if (alpha < cR) return Regime::SubRayleigh;
  if (alpha < c2) return Regime::TransonicRayleighShear;
  if (alpha < 1.0) return Regime::TransonicShearDilatational;
  return Regime::Supersonic;
}

const char* regime_name(Regime r) {
  switch (r) {
  case Regime::SubRayleigh: return "sub-Rayleigh";
  case Regime::TransonicRayleighShear:
  case Regime::TransonicShearDilatational: return "transonic";
  case Regime::Supersonic: return "supersonic";
  }
  return "";
}

const char* regime_detail(Regime r) {
  switch (r) {
  case Regime::SubRayleigh: return "sub-Rayleigh";
  case Regime::TransonicRayleighShear: return "transonic (cR..c2)";
  case Regime::TransonicShearDilatational: return "transonic (c2..c1)";
  case Regime::Supersonic: return "supersonic";
  }
  return "";
}

// Ordinary least squares y = a + s t, centred sums for accuracy.
double fit_slope(const std::vector<double>& t, const std::vector<double>& y, double t_from) {
  double n = 0, mt = 0, my = 0;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_from && std::isfinite(y[k])) {
      n += 1;
      mt += t[k];
      my += y[k];
    }
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  mt /= n;
  my /= n;
  double stt = 0, sty = 0;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_from && std::isfinite(y[k])) {
      stt += (t[k] - mt) * (t[k] - mt);
      sty += (t[k] - mt) * (y[k] - my);
    }
  return stt > 0 ? sty / stt : std::numeric_limits<double>::quiet_NaN();
}

namespace {

/// The analytic references of one geometry for a smooth contact (the callers
/// below refuse the others): the contact speed that applies, its source's
/// name, the regime they predict and whether the load fit applies.
struct References {
  std::optional<double> (*contact_speed)(const Scene&);
  const char* (*contact_speed_source)(const Scene&); ///< called only where contact_speed has a value
  const char* (*predicted_regime)(const Scene&);
  bool (*load_fit_applies)(const Scene&);
};

// Plane strain (docs/method.md sections 2 and 4): the wedge at constant V,
// the parabola at constant acceleration.

std::optional<double> plane_contact_speed(const Scene& s) {
  const double kappa = s.material.kappa;
  if (s.punch.shape == PunchShape::Wedge && s.motion.kind == MotionKind::Velocity) {
    if (auto a = analytic::wedge_alpha(kappa, s.punch.tan_theta, s.motion.V)) return a;
    const double a0 = analytic::wedge_alpha0(s.punch.tan_theta, s.motion.V);
    if (a0 >= 1.0) return a0;
    return std::nullopt;
  }
  if (s.punch.shape == PunchShape::Parabola && s.motion.kind == MotionKind::Acceleration) {
    if (auto r = analytic::parabola_reference(kappa, s.punch.b, s.motion.a)) return r->alpha;
  }
  return std::nullopt;
}

const char* plane_contact_speed_source(const Scene& s) {
  if (s.punch.shape == PunchShape::Parabola) return "relation (P)";
  if (analytic::wedge_alpha(s.material.kappa, s.punch.tan_theta, s.motion.V)) return "relation (19)";
  return "alpha0";
}

const char* plane_predicted_regime(const Scene& s) {
  const double kappa = s.material.kappa;
  if (s.punch.shape == PunchShape::Wedge && s.motion.kind == MotionKind::Velocity) {
    // docs/method.md section 6.1: sub-Rayleigh below V_R, supersonic from c1 tan(theta).
    if (s.motion.V >= s.punch.tan_theta) return "supersonic";
    if (s.motion.V < analytic::wedge_speed_limit(kappa, s.punch.tan_theta)) return "sub-Rayleigh";
    return "transonic";
  }
  if (s.punch.shape == PunchShape::Parabola && s.motion.kind == MotionKind::Acceleration) {
    if (analytic::parabola_reference(kappa, s.punch.b, s.motion.a)) return "sub-Rayleigh";
    const double alpha0 = std::sqrt(s.motion.a / (2.0 * s.punch.b));
    return alpha0 >= 1.0 ? "supersonic" : "transonic";
  }
  return "unknown";
}

bool plane_load_fit_applies(const Scene& s) {
  return s.punch.shape == PunchShape::Wedge && s.motion.kind == MotionKind::Velocity &&
         analytic::wedge_alpha(s.material.kappa, s.punch.tan_theta, s.motion.V).has_value();
}

// Axisymmetric (docs/axisymmetric.md): only the supersonic cone has a
// closed-form edge speed, a = V t / tan(theta); no regime prediction, no load fit.

std::optional<double> axisym_contact_speed(const Scene& s) {
  const bool cone = s.punch.shape == PunchShape::Cone || s.punch.shape == PunchShape::Wedge;
  if (cone && s.motion.kind == MotionKind::Velocity && s.motion.V >= s.punch.tan_theta)
    return analytic::wedge_alpha0(s.punch.tan_theta, s.motion.V);
  return std::nullopt;
}

const char* axisym_contact_speed_source(const Scene&) {
  return "alpha0";
}
const char* axisym_predicted_regime(const Scene&) {
  return "unknown";
}
bool axisym_load_fit_applies(const Scene&) {
  return false;
}

constexpr References kPlaneReferences{plane_contact_speed, plane_contact_speed_source, plane_predicted_regime,
                                      plane_load_fit_applies};
constexpr References kAxisymReferences{axisym_contact_speed, axisym_contact_speed_source,
                                       axisym_predicted_regime, axisym_load_fit_applies};

const References& references(const Scene& s) {
  return for_geometry(s.geometry, kPlaneReferences, kAxisymReferences);
}

// The references are those of a punch pressed in place: a sliding punch
// (U > 0, or a table of U(t) with a U > 0) has none of them (docs/sliding.md).
bool slides(const Scene& s) {
  if (s.motion.U) return *s.motion.U != 0.0;
  const auto& table = s.motion.U_table;
  return std::any_of(table.begin(), table.end(), [](const auto& point) { return point.second != 0.0; });
}

} // namespace

std::optional<double> reference_contact_speed(const Scene& s) {
  if (s.contact != ContactKind::Smooth || slides(s)) return std::nullopt;
  return references(s).contact_speed(s);
}

std::string reference_contact_speed_source(const Scene& s) {
  if (!reference_contact_speed(s)) return "";
  return references(s).contact_speed_source(s);
}

std::string predicted_regime(const Scene& s) {
  if (s.contact != ContactKind::Smooth || slides(s)) return "unknown";
  return references(s).predicted_regime(s);
}

bool load_fit_applies(const Scene& s) {
  return s.contact == ContactKind::Smooth && !slides(s) && references(s).load_fit_applies(s);
}

} // namespace indentlab
