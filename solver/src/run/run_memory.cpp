/// @file run_memory.cpp
/// RunMemory (run_memory.hpp): a run's stored data kept in a RunFile, the
/// values RunWriter writes (run_writer.cpp, append_step and the others).

#include "run_memory.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "indentlab/field_kind.hpp"
#include "indentlab/runner.hpp"

namespace indentlab {

namespace {

void append(std::vector<double>& rows, const std::vector<double>& row) {
  rows.insert(rows.end(), row.begin(), row.end());
}

} // namespace

RunMemory::RunMemory(RunFile& out, const Simulation& sim, const ReceiverTraces& receivers,
                     const std::vector<std::string>& snapshot_names, int snapshot_every)
    : out_(out) {
  out_ = RunFile{};
  out_.scene_json = scene_to_json_text(sim.scene());
  out_.nx = sim.nx();
  out_.x.resize(sim.nx());
  out_.y.resize(sim.ny());
  for (int i = 0; i < sim.nx(); ++i)
    out_.x[i] = sim.node_x(i);
  for (int j = 0; j < sim.ny(); ++j)
    out_.y[j] = j * sim.h();
  if (receivers.count() > 0) {
    out_.receiver_positions = receivers.positions();
    for (const Arrivals& a : receivers.arrivals()) {
      out_.receiver_arrival_p.push_back(a.p);
      out_.receiver_arrival_s.push_back(a.s);
      out_.receiver_arrival_r.push_back(a.rayleigh);
    }
    for (FieldKind f : receivers.fields())
      out_.receiver_fields.emplace_back(to_string(f));
  }
  out_.snapshot_fields = snapshot_names;
  out_.snapshot_values.resize(snapshot_names.size());
  reserve(sim, snapshot_every);
}

void RunMemory::reserve(const Simulation& sim, int snapshot_every) {
  // Stored steps: every surface_every-th of steps 1..steps, and the last.
  const auto steps = static_cast<std::size_t>(sim.steps());
  const auto every = static_cast<std::size_t>(sim.scene().output.surface_every);
  const std::size_t rows = steps / every + (steps % every != 0 ? 1 : 0);
  const std::size_t nx = out_.x.size();
  for (auto* series : {&out_.t, &out_.X, &out_.X_subgrid, &out_.P, &out_.p, &out_.p_dot, &out_.t_P})
    series->reserve(rows);
  for (auto* surface : {&out_.sigma_yy, &out_.v, &out_.u})
    surface->reserve(rows * nx);
  const bool friction = sim.scene().contact == ContactKind::Friction;
  if (friction) {
    out_.stick_edge.reserve(rows);
    out_.sigma_xy.reserve(rows * nx);
    out_.state.reserve(rows * nx);
  }
  if (sim.scene().sliding())
    for (auto* series : {&out_.slide_x_p, &out_.slide_left, &out_.slide_right})
      series->reserve(rows);
  if (sim.scene().sliding() && friction)
    for (auto* series : {&out_.slide_stick_left, &out_.slide_stick_right})
      series->reserve(rows);
  const std::size_t frames = snapshot_every > 0 ? steps / static_cast<std::size_t>(snapshot_every) : 0;
  out_.snapshot_t.reserve(frames);
  for (auto& values : out_.snapshot_values)
    values.reserve(frames * nx * out_.y.size());
}

void RunMemory::stored_step(const Simulation& sim, const std::vector<double>* state_row) {
  const double t = sim.time();
  const double t_P = sim.stress_time();
  out_.t.push_back(t);
  out_.X.push_back(sim.edge_grid());
  out_.X_subgrid.push_back(sim.edge_subgrid());
  out_.P.push_back(sim.load());
  out_.p.push_back(sim.penetration());
  out_.p_dot.push_back(sim.punch_velocity());
  out_.t_P.push_back(std::isnan(t_P) ? t : t_P);
  const auto& surf = sim.surface();
  append(out_.sigma_yy, surf.sigma_yy);
  append(out_.v, surf.v);
  append(out_.u, surf.u);
  if (sim.scene().sliding()) {
    out_.slide_x_p.push_back(sim.punch_position());
    out_.slide_left.push_back(sim.contact_left());
    out_.slide_right.push_back(sim.contact_right());
  }
  if (sim.scene().sliding() && state_row != nullptr) {
    out_.slide_stick_left.push_back(sim.stick_left());
    out_.slide_stick_right.push_back(sim.stick_right());
  }
  if (state_row != nullptr) {
    out_.stick_edge.push_back(sim.stick_edge());
    append(out_.sigma_xy, surf.sigma_xy);
    append(out_.state, *state_row);
  }
}

void RunMemory::snapshot(double t, const std::vector<std::vector<float>>& fields) {
  out_.snapshot_t.push_back(t);
  for (std::size_t k = 0; k < fields.size(); ++k)
    out_.snapshot_values[k].insert(out_.snapshot_values[k].end(), fields[k].begin(), fields[k].end());
}

void RunMemory::finish(const ReceiverTraces& receivers, const RunSummary& summary) {
  if (receivers.count() > 0) {
    out_.receiver_t = receivers.t();
    out_.receiver_values.clear();
    for (std::size_t f = 0; f < receivers.fields().size(); ++f)
      out_.receiver_values.push_back(receivers.values(f));
  }
  out_.summary_json = summary_to_json(summary).dump();
  out_.complete = summary.complete;
  out_.steps_done = summary.steps;
}

} // namespace indentlab
