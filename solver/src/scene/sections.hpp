#pragma once
/// @file sections.hpp
/// The scene's keys, once (internal to solver/src/scene/): visit_scene hands
/// every key of a Scene with its member to a visitor, in schema order. The
/// reader (read.cpp) reads each member with it, the writer (write.cpp) writes
/// each one, and the schema (schema.cpp) lists the allowed keys with it, so a
/// new key is one line here.

#include <type_traits>

#include "schema.hpp"

namespace indentlab::scene_detail {

/// Visits the keys of `s` (a Scene, const or not) in schema order. `v` has
///   v.value(key, member)         a top-level key holding a value,
///   v.choice(key, names, member) a top-level key holding an enum named by `names`,
///   v.section(name, fill)        a section: fill(f) visits its keys through f,
///   v.section_if(name, present, fill)  a section that belongs to the scene only
///                                when `present` (written only then; read only
///                                then, refused otherwise; always listed),
/// and the section's visitor f has value(key, member) and choice(key, names, member).
template <class SceneT, class Visitor> void visit_scene(SceneT& s, Visitor& v) {
  v.choice("geometry", kGeometries, s.geometry);
  v.section("material", [&](auto& m) { m.value("kappa", s.material.kappa); });
  v.section("punch", [&](auto& p) {
    p.choice("shape", kShapes, s.punch.shape);
    p.value("tan_theta", s.punch.tan_theta);
    p.value("b", s.punch.b);
    p.value("points", s.punch.points);
    p.value("k", s.punch.k);
    p.value("n", s.punch.n);
    p.value("radius", s.punch.radius);
  });
  v.section("motion", [&](auto& m) {
    m.choice("kind", kMotions, s.motion.kind);
    m.value("V", s.motion.V);
    m.value("a", s.motion.a);
    m.value("points", s.motion.points);
    m.value("mass", s.motion.mass);
    m.value("V0", s.motion.V0);
    m.value("force", s.motion.force);
    SlidingSpeedKey<std::remove_reference_t<decltype((s.motion))>> speed{s.motion};
    m.value("U", speed);
  });
  v.choice("contact", kContacts, s.contact);
  v.section_if("friction", s.contact == ContactKind::Friction,
               [&](auto& f) { f.value("mu", s.friction.mu); });
  v.section("grid", [&](auto& g) {
    g.value("dx", s.grid.dx);
    g.value("courant", s.grid.courant);
    g.value("width", s.grid.width);
    g.value("depth", s.grid.depth);
  });
  v.section("time", [&](auto& t) { t.value("t_end", s.time.t_end); });
  v.section("scheme", [&](auto& c) {
    c.choice("surface", kSurfaces, s.scheme.surface);
    c.choice("precision", kPrecisions, s.scheme.precision);
    c.value("threads", s.scheme.threads);
    c.value("active_region", s.scheme.active_region);
  });
  v.section("boundary", [&](auto& b) {
    b.choice("far", kFars, s.boundary.far);
    b.value("layer_cells", s.boundary.layer_cells);
  });
  v.section("output", [&](auto& o) {
    o.value("snapshot_interval", s.output.snapshot_interval);
    o.value("fields", s.output.fields);
    o.value("surface_every", s.output.surface_every);
    o.value("receiver_fields", s.output.receiver_fields);
  });
  v.section("units", [&](auto& u) {
    u.value("material", s.units.material);
    u.value("d", s.units.d);
  });
  v.value("receivers", s.receivers);
  v.value("name", s.name);
  v.value("lesson", s.lesson);
  v.value("claims", s.claims);
}

} // namespace indentlab::scene_detail
