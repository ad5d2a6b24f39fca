#include "indentlab/replay.hpp"

#include <algorithm>
#include <cmath>

#include "indentlab/punch.hpp"

namespace indentlab {

namespace {

bool stores_snapshots_of(const RunFile& file, FieldKind field) {
  const auto& names = file.snapshot_fields;
  return std::find(names.begin(), names.end(), to_string(field)) != names.end();
}

/// A friction run's stored step `row`: each node's state, the surface shear
/// and the stick zone's edge (the file's /friction group).
void fill_friction(const RunFile& file, std::size_t row, Frame& f) {
  const std::size_t nx = static_cast<std::size_t>(file.nx), off = row * nx;
  f.stick_edge = file.stick_edge[row];
  f.sigma_xy.assign(file.sigma_xy.begin() + static_cast<long>(off),
                    file.sigma_xy.begin() + static_cast<long>(off + nx));
  f.contact_state.resize(nx);
  for (std::size_t i = 0; i < nx; ++i) {
    const double s = file.state[off + i];
    f.contact_state[i] = s == 1.0 ? NodeContact::Stick : s == 2.0 ? NodeContact::Slip : NodeContact::Free;
  }
}

} // namespace

std::vector<std::size_t> replay_rows(std::size_t stored_steps, std::size_t count) {
  const std::size_t n = stored_steps;
  count = std::min(n, count);
  std::vector<std::size_t> rows;
  rows.reserve(count);
  // Row k of count: k (n - 1) / (count - 1), rounded.
  for (std::size_t k = 0; k < count; ++k)
    rows.push_back(count == 1 ? n - 1
                              : static_cast<std::size_t>(std::llround(static_cast<double>(k * (n - 1)) /
                                                                      static_cast<double>(count - 1))));
  return rows;
}

FieldKind replay_field(const RunFile& file, FieldKind wanted) {
  if (file.snapshot_fields.empty() || stores_snapshots_of(file, wanted)) return wanted;
  return field_from_string(file.snapshot_fields.front());
}

Frame replay_frame(const RunFile& file, const Scene& scene, std::size_t row, FieldKind field) {
  const Punch punch(scene);
  const int nx = file.nx;
  Frame f;
  f.t = file.t[row];
  f.step = static_cast<int>(std::lround(f.t / scene.dt()));
  f.nx = nx;
  f.ny = static_cast<int>(file.y.size());
  f.h = nx > 1 ? file.x[1] - file.x[0] : scene.grid.dx;
  f.x0 = file.x.empty() ? 0.0 : file.x[0];
  const bool slides = row < file.slide_x_p.size();
  f.punch_x = slides ? file.slide_x_p[row] : punch.position(f.t);
  f.punch_speed = punch.sliding_speed(f.t);
  f.kappa = scene.material.kappa;
  f.geometry = scene.geometry;
  f.field = field;
  const auto off = static_cast<long>(row * nx);
  f.sigma_yy.assign(file.sigma_yy.begin() + off, file.sigma_yy.begin() + off + nx);
  f.v.assign(file.v.begin() + off, file.v.begin() + off + nx);
  f.u.assign(file.u.begin() + off, file.u.begin() + off + nx);
  f.edge = file.X[row];
  f.edge_subgrid = file.X_subgrid[row];
  // The contact region: a sliding run's own ends (its /sliding group), else
  // the region about the punch's axis of half-width X_subgrid.
  const double half = std::max(0.0, f.edge_subgrid);
  f.contact_left = slides ? file.slide_left[row] : f.punch_x - half;
  f.contact_right = slides ? file.slide_right[row] : f.punch_x + half;
  if (row < file.stick_edge.size()) fill_friction(file, row, f);
  f.load = file.P[row];
  f.penetration = file.p[row];
  // The face f(x, t) = p(t) - h(x) at the stored p: for an impact p(t) is the
  // punch's equation of motion's, not a prescribed one.
  f.face.resize(nx);
  for (int i = 0; i < nx; ++i)
    f.face[i] = f.penetration - punch.profile(file.x[i] - f.punch_x);
  return f;
}

void replay_fill_field(const RunFile& file, const std::string& path, std::size_t row, FieldKind field,
                       Frame& frame) {
  frame.field = field;
  frame.values.assign(static_cast<std::size_t>(frame.nx) * frame.ny, 0.0f);
  if (file.snapshot_t.empty() || !stores_snapshots_of(file, field)) return;
  // The last snapshot at or before the stored step.
  const double t = file.t[row];
  auto it = std::upper_bound(file.snapshot_t.begin(), file.snapshot_t.end(), t + 1e-9);
  if (it == file.snapshot_t.begin()) return;
  const int index = static_cast<int>(it - file.snapshot_t.begin()) - 1;
  frame.values = file.read_snapshot(path, to_string(field), index);
}

} // namespace indentlab
