/// @file reads.cpp
/// Which keys a scene reads (scene.hpp): a punch key belongs to its shapes,
/// a motion key to its kind (motion.U to all), the damping layer's thickness to an absorbing
/// far boundary; every other key is read by every scene.

#include <string>
#include <vector>

#include "indentlab/scene.hpp"
#include "schema.hpp"

namespace indentlab {

namespace {

/// The punch keys a shape reads (besides punch.shape).
std::vector<std::string> punch_keys(PunchShape shape) {
  switch (shape) {
  case PunchShape::Wedge:
  case PunchShape::Cone: return {"punch.tan_theta"};
  case PunchShape::Parabola: return {"punch.b"};
  case PunchShape::Profile: return {"punch.points"};
  case PunchShape::Power: return {"punch.k", "punch.n"};
  case PunchShape::Sphere: return {"punch.radius"};
  }
  return {};
}

/// The motion keys a kind reads (besides motion.kind).
std::vector<std::string> motion_keys(MotionKind kind) {
  switch (kind) {
  case MotionKind::Velocity: return {"motion.V"};
  case MotionKind::Acceleration: return {"motion.a"};
  case MotionKind::Table: return {"motion.points"};
  case MotionKind::Impact: return {"motion.mass", "motion.V0", "motion.force"};
  }
  return {};
}

bool listed(const std::vector<std::string>& keys, const std::string& key) {
  for (const auto& k : keys)
    if (k == key) return true;
  return false;
}

} // namespace

std::string unread_key_reason(const Scene& s, const std::string& key) {
  const auto section_of = [&](const char* prefix) { return key.rfind(prefix, 0) == 0; };
  if (section_of("punch.") && key != "punch.shape") {
    const auto keys = punch_keys(s.punch.shape);
    if (!listed(keys, key))
      return key + " is not read by punch.shape = " + to_string(s.punch.shape) + " (it reads " +
             scene_detail::join(keys) + ")";
  }
  // motion.U (the sliding speed, docs/sliding.md) goes with every kind.
  if (section_of("motion.") && key != "motion.kind" && key != "motion.U") {
    const auto keys = motion_keys(s.motion.kind);
    if (!listed(keys, key))
      return key + " is not read by motion.kind = " + to_string(s.motion.kind) + " (it reads " +
             scene_detail::join(keys) + ")";
  }
  if (key == "boundary.layer_cells" && s.boundary.far == FarBoundary::Fixed)
    return key + " is not read by boundary.far = fixed (no damping layer)";
  return "";
}

} // namespace indentlab
