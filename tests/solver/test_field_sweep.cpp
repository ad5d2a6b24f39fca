/// @file test_field_sweep.cpp
/// Simulation::compute_field (the whole grid, row by row: frames and
/// snapshots) against Simulation::node_value (one node, every one-sided
/// difference and closure case chosen at the node) at every node, bit for
/// bit, for every field: plane strain (smooth, adhesive, friction, the
/// paper's closure), the r-z half-space and the sliding punch's whole width,
/// in double and float, with the active region part of the grid and, later,
/// all of it (the last row and column).

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "indentlab/field_kind.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"

using namespace indentlab;

namespace {

constexpr FieldKind kFields[] = {FieldKind::U,        FieldKind::V,          FieldKind::Displacement,
                                 FieldKind::Speed,    FieldKind::Divergence, FieldKind::Curl,
                                 FieldKind::SigmaXX,  FieldKind::SigmaYY,    FieldKind::SigmaXY,
                                 FieldKind::MaxShear, FieldKind::SigmaTT};

struct SweepCase {
  const char* name;
  const char* preset;
  ContactKind contact;
  SurfaceScheme surface;
};

constexpr SweepCase kCases[] = {
    {"plane_smooth", "fig2", ContactKind::Smooth, SurfaceScheme::Sbp},
    {"plane_adhesive", "fig2", ContactKind::Adhesive, SurfaceScheme::Sbp},
    {"plane_friction", "fig2", ContactKind::Friction, SurfaceScheme::Sbp},
    {"plane_paper_closure", "fig2", ContactKind::Smooth, SurfaceScheme::Paper},
    {"axisymmetric", "indent_cone", ContactKind::Smooth, SurfaceScheme::Sbp},
    {"sliding_whole_width", "slide_subrayleigh", ContactKind::Smooth, SurfaceScheme::Sbp},
};

/// The preset on a coarse grid (2 wide and deep at d/20, a layer of 4
/// cells): the active region (the front and 16 cells) reaches the far side
/// at t = 1.5.
Scene coarse_scene(const SweepCase& c, Precision precision) {
  Scene s = scene_from_preset(c.preset);
  s.contact = c.contact;
  s.scheme.surface = c.surface;
  s.scheme.precision = precision;
  s.grid.dx = 0.05;
  s.grid.width = 2.0;
  s.grid.depth = 2.0;
  s.boundary.layer_cells = 4;
  s.time.t_end = 1.5;
  validate(s);
  return s;
}

/// Nodes where compute_field differs from node_value in its bits.
long nodes_off(const Simulation& sim, FieldKind kind) {
  std::vector<float> swept;
  sim.compute_field(kind, swept);
  long off = 0;
  for (int j = 0; j < sim.ny(); ++j)
    for (int i = 0; i < sim.nx(); ++i) {
      const float one = static_cast<float>(sim.node_value(kind, i, j));
      const float got = swept[static_cast<size_t>(j) * sim.nx() + i];
      off += std::memcmp(&one, &got, sizeof(float)) != 0;
    }
  return off;
}

TEST(FieldSweep, EveryFieldIsNodeValueAtEveryNode) {
  for (const SweepCase& c : kCases)
    for (Precision precision : {Precision::Double, Precision::Float}) {
      const Scene scene = coarse_scene(c, precision);
      Simulation sim(scene);
      bool partial = false, whole = false;
      // Compared after 6 steps (the active region the rows near the surface)
      // and at the end (all of it).
      for (int target : {6, scene.steps()}) {
        while (sim.step_index() < target)
          sim.step();
        partial |= sim.active_rows() + 1 < sim.ny();
        whole |= sim.active_columns() + 1 >= sim.nx() && sim.active_rows() + 1 >= sim.ny();
        for (FieldKind kind : kFields)
          EXPECT_EQ(nodes_off(sim, kind), 0)
              << c.name << " " << to_string(precision) << " " << to_string(kind) << " at step " << target;
      }
      EXPECT_TRUE(partial) << c.name << ": compared with the active region a part of the grid";
      EXPECT_TRUE(whole) << c.name << ": compared with the active region the whole grid";
    }
}

} // namespace
