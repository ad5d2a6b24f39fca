/// @file recorder.cpp
/// RunRecorder (runner.hpp): a run's time series in memory and its HDF5
/// file on disk, written as the run goes.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>
#include <optional>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "indentlab/frame.hpp"
#include "indentlab/output.hpp"
#include "indentlab/runner.hpp"
#include "run_memory.hpp"
#include "snapshot_compressor.hpp"

namespace indentlab {

namespace {

void flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::pair<std::string, double>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object())
      flatten(*it, key, out);
    else if (it->is_number())
      out.emplace_back(key, it->get<double>());
    else if (it->is_boolean())
      out.emplace_back(key, it->get<bool>() ? 1.0 : 0.0);
  }
}

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

} // namespace

RunRecorder::RunRecorder(const Simulation& sim, const std::string& output_path,
                         SnapshotCompression compression, RunFile* results)
    : receivers_(sim.scene()), path_(output_path) {
  const Scene& s = sim.scene();
  // Snapshots are written or kept, so only made with an output file or results.
  if (s.output.snapshot_interval > 0 && (!output_path.empty() || results != nullptr)) {
    snapshot_every_ = std::max(1, static_cast<int>(std::lround(s.output.snapshot_interval / sim.dt())));
    if (s.output.fields.empty())
      snapshot_fields_ = {FieldKind::U, FieldKind::V, FieldKind::SigmaXX, FieldKind::SigmaYY,
                          FieldKind::SigmaXY};
    else
      for (const auto& name : s.output.fields)
        snapshot_fields_.push_back(field_from_string(name));
  }
  load_lag_ = s.scheme.surface == SurfaceScheme::Sbp ? sim.dt() : 0.0;
  friction_ = s.contact == ContactKind::Friction;
  for (FieldKind f : snapshot_fields_)
    snapshot_names_.emplace_back(to_string(f));
  if (results != nullptr)
    memory_ = std::make_unique<RunMemory>(*results, sim, receivers_, snapshot_names_, snapshot_every_);
  if (output_path.empty()) return;
  std::vector<std::pair<std::string, double>> flat;
  flatten(scene_to_json(s), "", flat);
  flat.emplace_back("sigma_yy_time_lag", s.scheme.surface == SurfaceScheme::Sbp ? sim.dt() : 0.0);
  std::vector<double> x(sim.nx()), y(sim.ny());
  for (int i = 0; i < sim.nx(); ++i)
    x[i] = sim.node_x(i);
  for (int j = 0; j < sim.ny(); ++j)
    y[j] = j * sim.h();
  writer_ = std::make_unique<RunWriter>(output_path, scene_to_json_text(s), flat, x, y);
  if (receivers_.count() > 0) {
    std::vector<std::string> names;
    for (FieldKind f : receivers_.fields())
      names.emplace_back(to_string(f));
    std::vector<double> ap, as, ar;
    for (const Arrivals& a : receivers_.arrivals()) {
      ap.push_back(a.p);
      as.push_back(a.s);
      ar.push_back(a.rayleigh);
    }
    writer_->add_receivers(receivers_.positions(), names, ap, as, ar);
  }
  // The sliding punch (docs/sliding.md): its axis and both contact edges, in
  // x; with friction also both ends of the stick zone (docs/friction.md).
  if (s.sliding() && friction_)
    writer_->add_step_series("sliding", {"x_p", "X_left", "X_right", "stick_left", "stick_right"});
  else if (s.sliding())
    writer_->add_step_series("sliding", {"x_p", "X_left", "X_right"});
  if (snapshot_every_ > 0 && !snapshot_fields_.empty()) {
    writer_->declare_snapshot_fields(snapshot_names_);
    if (compression != SnapshotCompression::InCaller) {
      try {
        // One worker per core and one more, up to the fields: a snapshot's
        // fields are compressed side by side (docs/engineering/output.md).
        const std::size_t cores = std::thread::hardware_concurrency();
        compressor_ = std::make_unique<SnapshotCompressor>(
            std::min(snapshot_fields_.size(), cores + 1), SnapshotCompressor::plain_codec,
            compression == SnapshotCompression::ApartAtIdlePriority ? SnapshotCompressor::Priority::Idle
                                                                    : SnapshotCompressor::Priority::Normal);
      } catch (const std::system_error&) {
        // No thread to be had (a process or thread limit): compressed here.
      }
    }
  }
  if (friction_) writer_->add_friction();
  // The structure is complete: the first flush puts the file in SWMR mode,
  // safe against a kill at any moment (output.hpp).
  writer_->flush(0);
  last_flush_ = wall_now();
}

RunRecorder::~RunRecorder() {
  // Not finished (an error on the way out): the snapshot compressing is
  // written if the file still takes it, as it would have been without the
  // compressor; the writer's destructor then flushes and closes.
  if (!compressor_ || !writer_) return;
  try {
    write_compressed_snapshot();
  } catch (...) {
  }
}

bool RunRecorder::write_compressed_snapshot() {
  if (!compressor_ || !writer_) return false;
  std::optional<CompressedSnapshot> done = compressor_->take();
  if (!done) return false;
  writer_->append_snapshot(*done);
  return true;
}

void RunRecorder::record(const Simulation& sim) {
  t_.push_back(sim.time());
  X_.push_back(sim.edge_subgrid());
  Xg_.push_back(sim.edge_grid());
  P_.push_back(sim.load());
  p_.push_back(sim.penetration());
  receivers_.record(sim);
  V_.push_back(sim.punch_velocity());
  // A slider's stick zone need not hold x = 0: its half-length, -1 without one.
  if (friction_)
    C_.push_back(!sim.scene().sliding()            ? sim.stick_edge()
                 : std::isfinite(sim.stick_left()) ? 0.5 * (sim.stick_right() - sim.stick_left())
                                                   : -1.0);
  if (!writer_ && !memory_) return;
  if (writer_ && receivers_.count() > 0) {
    std::vector<std::vector<double>> values;
    for (std::size_t f = 0; f < receivers_.fields().size(); ++f)
      values.push_back(receivers_.last(f));
    writer_->append_receivers(sim.time(), values);
  }
  const int n = sim.step_index();
  if (n % sim.scene().output.surface_every == 0 || sim.finished()) record_stored_step(sim);
  const bool snapshot_written = snapshot_every_ > 0 && n % snapshot_every_ == 0 && record_snapshot(sim);
  if (!writer_) return;
  const double now = wall_now();
  // Flushed after each snapshot written too: a fault later keeps it.
  if (snapshot_written || now - last_flush_ > 2.0) {
    writer_->flush(n);
    last_flush_ = now;
  }
}

void RunRecorder::record_stored_step(const Simulation& sim) {
  const auto& surf = sim.surface();
  if (friction_) {
    // State: in contact where the contact stress is compressive (< 0) (node_contact).
    state_row_.resize(surf.sigma_yy.size());
    for (size_t i = 0; i < state_row_.size(); ++i)
      state_row_[i] = static_cast<double>(node_contact(surf.sigma_yy[i], surf.stick[i] != 0));
  }
  if (memory_) memory_->stored_step(sim, friction_ ? &state_row_ : nullptr);
  if (!writer_) return;
  if (sim.scene().sliding() && friction_)
    writer_->append_step_series(
        {sim.punch_position(), sim.contact_left(), sim.contact_right(), sim.stick_left(), sim.stick_right()});
  else if (sim.scene().sliding())
    writer_->append_step_series({sim.punch_position(), sim.contact_left(), sim.contact_right()});
  if (friction_) writer_->append_friction(sim.stick_edge(), surf.sigma_xy, state_row_);
  writer_->append_step(sim.time(), sim.edge_grid(), sim.edge_subgrid(), sim.load(), sim.penetration(),
                       surf.sigma_yy, surf.v, surf.u, sim.punch_velocity(), sim.stress_time());
}

bool RunRecorder::record_snapshot(const Simulation& sim) {
  // The one before goes first, once compressed (waiting for it only if
  // its compression took longer than the steps since): a snapshot reaches
  // the file at the next snapshot's step or at the end, so the file is
  // written and flushed at the same steps whatever the timing; and its
  // memory is freed before the new fields are made (one snapshot held).
  const bool written_before = compressor_ && write_compressed_snapshot();
  std::vector<std::vector<float>> data(snapshot_fields_.size());
  for (size_t k = 0; k < snapshot_fields_.size(); ++k)
    sim.compute_field(snapshot_fields_[k], data[k]);
  if (memory_) memory_->snapshot(sim.time(), data);
  if (!writer_) return false;
  if (compressor_) {
    compressor_->submit(sim.time(), snapshot_names_, std::move(data));
    return written_before;
  }
  // No compressor threads: compressed here, into the same chunks.
  writer_->append_snapshot(compress_snapshot(sim.time(), snapshot_names_, std::move(data)));
  return true;
}

void RunRecorder::finish(const RunSummary& summary) {
  if (writer_) finish_file(summary);
  // After the file: a failure here leaves the file as closed.
  if (memory_) memory_->finish(receivers_, summary);
}

void RunRecorder::finish_file(const RunSummary& summary) {
  try {
    // Flushed after it, as every snapshot is.
    if (write_compressed_snapshot()) writer_->flush(summary.steps);
  } catch (const std::bad_alloc&) {
    // The last snapshot could not be compressed: the file is closed
    // without it, complete = 0, and the caller sees the error.
    writer_->release_memory_reserve();
    RunSummary partial = summary;
    partial.complete = false;
    writer_->finish(summary_to_json(partial).dump(), false, partial.steps);
    writer_.reset();
    throw;
  }
  writer_->finish(summary_to_json(summary).dump(), summary.complete, summary.steps);
  writer_.reset();
}

void RunRecorder::release_memory_reserve() noexcept {
  if (writer_) writer_->release_memory_reserve();
}

} // namespace indentlab
