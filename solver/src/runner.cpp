#include "indentlab/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <new>
#include <numbers>
#include <optional>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "indentlab/analytic.hpp"
#include "indentlab/diagnostics.hpp"
#include "indentlab/error.hpp"
#include "indentlab/frame.hpp"
#include "indentlab/output.hpp"

namespace indentlab {

namespace {

using Clock = std::chrono::steady_clock;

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
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

} // namespace

void fill_frame(const Simulation& sim, FieldKind field, Frame& f) {
  f.step = sim.step_index();
  f.t = sim.time();
  f.nx = sim.nx();
  f.ny = sim.ny();
  f.h = sim.h();
  f.kappa = sim.scene().material.kappa;
  f.geometry = sim.scene().geometry;
  f.field = field;
  sim.compute_field(field, f.values);
  f.sigma_yy = sim.surface().sigma_yy;
  f.v = sim.surface().v;
  f.u = sim.surface().u;
  f.face = sim.punch_face();
  f.edge = sim.edge_grid();
  f.edge_subgrid = sim.edge_subgrid();
  f.load = sim.load();
  f.penetration = sim.penetration();
  f.active_columns = sim.active_columns();
  f.active_rows = sim.active_rows();
}

nlohmann::json summary_to_json(const RunSummary& s) {
  nlohmann::json j;
  j["contact_speed"] = s.contact_speed;
  j["contact_speed_reference"] = optional_json(s.contact_speed_reference);
  j["contact_speed_reference_source"] =
      s.reference_source.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.reference_source);
  j["contact_speed_error"] =
      s.contact_speed_reference
          ? nlohmann::json((s.contact_speed - *s.contact_speed_reference) / *s.contact_speed_reference)
          : nlohmann::json(nullptr);
  j["contact_speed_grid"] = s.contact_speed_grid;
  j["contact_speed_load"] = optional_json(s.contact_speed_load);
  j["regime"] = s.regime;
  j["regime_detail"] = s.regime_detail;
  j["rayleigh_speed"] = s.cR;
  j["shear_speed"] = s.c2;
  j["edge"] = s.edge;
  j["edge_subgrid"] = s.edge_subgrid;
  j["load"] = s.load;
  j["t_end"] = s.t_end;
  j["steps"] = s.steps;
  j["nx"] = s.nx;
  j["ny"] = s.ny;
  j["dx"] = s.dx;
  j["dt"] = s.dt;
  j["wall_seconds"] = s.wall_seconds;
  j["setup_seconds"] = s.setup_seconds;
  j["cell_updates_per_second"] = s.cell_updates_per_second;
  j["complete"] = s.complete;
  j["scheme"] = s.scheme;
  j["precision"] = s.precision;
  j["warnings"] = s.warnings;
  j["output"] = s.output.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.output);
  nlohmann::json rec = nlohmann::json::array();
  for (std::size_t k = 0; k < s.receivers.size(); ++k) {
    nlohmann::json r;
    r["x"] = s.receivers[k].first;
    r["y"] = s.receivers[k].second;
    if (k < s.arrivals.size()) {
      r["arrival_P"] = s.arrivals[k].p;
      r["arrival_S"] = s.arrivals[k].s;
      r["arrival_R"] = s.arrivals[k].rayleigh;
    }
    rec.push_back(r);
  }
  j["receivers"] = rec;
  nlohmann::json ev = nlohmann::json::array();
  for (const Event& e : s.events)
    ev.push_back({{"kind", to_string(e.kind)}, {"t", e.t}, {"label", e.label}});
  j["events"] = ev;
  j["max_load"] = s.max_load;
  j["max_penetration"] = s.max_penetration;
  j["contact_time"] = optional_json(s.contact_time);
  j["rebound_speed"] = optional_json(s.rebound_speed);
  j["restitution"] = optional_json(s.restitution);
  j["energy_radiated_fraction"] = optional_json(s.energy_radiated_fraction);
  j["energy_balance_error"] = optional_json(s.energy_balance_error);
  j["energy_contact_loss"] = optional_json(s.energy_contact_loss);
  j["energy_absorbed"] = optional_json(s.energy_absorbed);
  return j;
}

/// Compresses one snapshot at a time on a thread of its own (RunRecorder),
/// so that the solver's thread steps on while zlib runs; the writing stays
/// on the solver's thread (RunWriter is not thread-safe, and its checks of
/// disk and memory come before every HDF5 call: docs/reliability.md).
class SnapshotCompressor {
public:
  SnapshotCompressor() : thread_([this] { run(); }) {}
  ~SnapshotCompressor() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  SnapshotCompressor(const SnapshotCompressor&) = delete;
  SnapshotCompressor& operator=(const SnapshotCompressor&) = delete;

  /// Hands one snapshot over; the one before must have been taken.
  void submit(double t, std::vector<std::string> names, std::vector<std::vector<float>> values) {
    {
      std::lock_guard lock(mutex_);
      job_t_ = t;
      job_names_ = std::move(names);
      job_values_ = std::move(values);
      pending_ = true;
      started_ = false;
      done_ = false;
    }
    cv_.notify_all();
  }
  /// The compressed snapshot, once done (waits for it); nothing if none is
  /// pending. Rethrows what the compression threw (std::bad_alloc), once.
  std::optional<CompressedSnapshot> take() {
    std::unique_lock lock(mutex_);
    if (!pending_) return std::nullopt;
    cv_.wait(lock, [&] { return done_; });
    pending_ = false;
    done_ = false;
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    return std::exchange(result_, std::nullopt);
  }

private:
  void run() {
    std::unique_lock lock(mutex_);
    for (;;) {
      cv_.wait(lock, [&] { return stop_ || (pending_ && !started_); });
      if (stop_) return;
      started_ = true;
      const double t = job_t_;
      std::vector<std::string> names = std::move(job_names_);
      std::vector<std::vector<float>> values = std::move(job_values_);
      lock.unlock();
      std::optional<CompressedSnapshot> result;
      std::exception_ptr error;
      try {
        result = compress_snapshot(t, std::move(names), std::move(values));
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      result_ = std::move(result);
      error_ = error;
      done_ = true;
      cv_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false, pending_ = false, started_ = false, done_ = false;
  double job_t_ = 0;
  std::vector<std::string> job_names_;
  std::vector<std::vector<float>> job_values_;
  std::optional<CompressedSnapshot> result_;
  std::exception_ptr error_;
  std::thread thread_; ///< last: starts once the members above exist
};

RunRecorder::RunRecorder(const Simulation& sim, const std::string& output_path, bool compress_apart)
    : receivers_(sim.scene()), path_(output_path) {
  const Scene& s = sim.scene();
  // Snapshots are written, so only made with an output file.
  if (s.output.snapshot_interval > 0 && !output_path.empty()) {
    snapshot_every_ = std::max(1, static_cast<int>(std::lround(s.output.snapshot_interval / sim.dt())));
    if (s.output.fields.empty())
      snapshot_fields_ = {FieldKind::U, FieldKind::V, FieldKind::SigmaXX, FieldKind::SigmaYY,
                          FieldKind::SigmaXY};
    else
      for (const auto& name : s.output.fields)
        snapshot_fields_.push_back(field_from_string(name));
  }
  load_lag_ = s.scheme.surface == SurfaceScheme::Sbp ? sim.dt() : 0.0;
  if (output_path.empty()) return;
  std::vector<std::pair<std::string, double>> flat;
  flatten(scene_to_json(s), "", flat);
  flat.emplace_back("sigma_yy_time_lag", s.scheme.surface == SurfaceScheme::Sbp ? sim.dt() : 0.0);
  std::vector<double> x(sim.nx()), y(sim.ny());
  for (int i = 0; i < sim.nx(); ++i)
    x[i] = i * sim.h();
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
  if (snapshot_every_ > 0 && !snapshot_fields_.empty()) {
    std::vector<std::string> names;
    for (FieldKind f : snapshot_fields_)
      names.emplace_back(to_string(f));
    writer_->declare_snapshot_fields(names);
    snapshot_names_ = names;
    if (compress_apart) {
      try {
        compressor_ = std::make_unique<SnapshotCompressor>();
      } catch (const std::system_error&) {
        // No thread to be had (a process or thread limit): compressed here.
      }
    }
  }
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
  if (!writer_) return;
  if (receivers_.count() > 0) {
    std::vector<std::vector<double>> values;
    for (std::size_t f = 0; f < receivers_.fields().size(); ++f)
      values.push_back(receivers_.last(f));
    writer_->append_receivers(sim.time(), values);
  }
  const int n = sim.step_index();
  if (n % sim.scene().output.surface_every == 0 || sim.finished()) {
    const auto& surf = sim.surface();
    writer_->append_step(sim.time(), sim.edge_grid(), sim.edge_subgrid(), sim.load(), sim.penetration(),
                         surf.sigma_yy, surf.v, surf.u, sim.punch_velocity(), sim.stress_time());
  }
  bool snapshot_written = false;
  if (snapshot_every_ > 0 && n % snapshot_every_ == 0) {
    // The one before goes first, once compressed (waiting for it only if
    // its compression took longer than the steps since): a snapshot reaches
    // the file at the next snapshot's step or at the end, so the file is
    // written and flushed at the same steps whatever the timing; and its
    // memory is freed before the new fields are made (one snapshot held).
    if (compressor_) snapshot_written = write_compressed_snapshot();
    std::vector<std::vector<float>> data(snapshot_fields_.size());
    for (size_t k = 0; k < snapshot_fields_.size(); ++k)
      sim.compute_field(snapshot_fields_[k], data[k]);
    if (compressor_) {
      compressor_->submit(sim.time(), snapshot_names_, std::move(data));
    } else {
      std::vector<std::pair<std::string, const std::vector<float>*>> named;
      for (size_t k = 0; k < snapshot_fields_.size(); ++k)
        named.emplace_back(snapshot_names_[k], &data[k]);
      writer_->append_snapshot(sim.time(), named);
      snapshot_written = true;
    }
  }
  const double now = wall_now();
  // Flushed after each snapshot written too: a fault later keeps it.
  if (snapshot_written || now - last_flush_ > 2.0) {
    writer_->flush(n);
    last_flush_ = now;
  }
}

// Receding contact and impact figures (docs/impact.md).
void RunRecorder::impact_summary(const Simulation& sim, RunSummary& r) const {
  const Scene& s = sim.scene();
  for (size_t k = 0; k < P_.size(); ++k) {
    r.max_load = std::max(r.max_load, P_[k]);
    r.max_penetration = std::max(r.max_penetration, p_[k]);
  }
  // Contact ends at the first load of zero after a positive one.
  std::optional<size_t> sep;
  bool touched = false;
  for (size_t k = 0; k < P_.size() && !sep; ++k) {
    if (P_[k] > 0.0)
      touched = true;
    else if (touched)
      sep = k;
  }
  if (sep) r.contact_time = t_[*sep] - load_lag_;
  if (s.motion.kind != MotionKind::Impact) return;
  const double M = s.motion.mass, V0 = s.motion.V0, F = s.motion.force;
  if (sep) {
    const double V = V_[*sep];
    r.rebound_speed = -V;
    r.restitution = -V / V0;
    const double put_in = 0.5 * M * V0 * V0 + F * p_[*sep];
    r.energy_radiated_fraction = 1.0 - 0.5 * M * V * V / put_in;
  }
  const Simulation::EnergyBudget b = sim.energy_budget();
  if (b.available) {
    const double put_in = b.initial_kinetic + b.force_work;
    r.energy_balance_error = (b.elastic + b.absorbed + b.contact_loss + b.punch_kinetic - put_in) / put_in;
    r.energy_contact_loss = b.contact_loss / put_in;
    r.energy_absorbed = b.absorbed / put_in;
  }
}

RunSummary RunRecorder::summary(const Simulation& sim, double wall_seconds) const {
  const Scene& s = sim.scene();
  RunSummary r;
  const double t_from = 0.5 * sim.time();
  r.contact_speed = fit_slope(t_, X_, t_from);
  r.contact_speed_grid = fit_slope(t_, Xg_, t_from);
  if (s.geometry == Geometry::Plane && s.punch.shape == PunchShape::Wedge &&
      s.motion.kind == MotionKind::Velocity && s.contact == ContactKind::Smooth &&
      analytic::wedge_alpha(s.material.kappa, s.punch.tan_theta, s.motion.V)) {
    // Subsonic wedge: P = pi A alpha t (docs/method.md section 4.2).
    const double A = analytic::wedge_stress_amplitude(s.material.kappa, s.punch.tan_theta);
    r.contact_speed_load = fit_slope(t_, P_, t_from) / (std::numbers::pi * A);
  }
  r.contact_speed_reference = reference_contact_speed(s);
  r.reference_source = reference_contact_speed_source(s);
  const Regime regime =
      classify_speed(std::isfinite(r.contact_speed) ? r.contact_speed : 0.0, s.material.kappa);
  r.regime = regime_name(regime);
  r.regime_detail = regime_detail(regime);
  r.cR = analytic::rayleigh_speed(s.material.kappa);
  r.c2 = std::sqrt(s.material.kappa);
  r.edge = sim.edge_grid();
  r.edge_subgrid = sim.edge_subgrid();
  r.load = sim.load();
  r.t_end = sim.time();
  r.steps = sim.step_index();
  r.nx = sim.nx();
  r.ny = sim.ny();
  r.dx = sim.h();
  r.dt = sim.dt();
  r.wall_seconds = wall_seconds;
  r.cell_updates_per_second = wall_seconds > 0 ? sim.cell_updates() / wall_seconds : 0.0;
  r.complete = sim.finished();
  r.scheme = to_string(s.scheme.surface);
  r.precision = to_string(s.scheme.precision);
  r.output = writer_ ? path_ : "";
  r.receivers = receivers_.positions();
  r.arrivals = receivers_.arrivals();
  ContactHistory punch{t_, p_, {}, P_};
  punch.t_P.reserve(t_.size());
  for (const double t : t_)
    punch.t_P.push_back(t - load_lag_);
  for (const Event& e : run_events(s, t_, X_, &punch))
    if (e.t <= sim.time()) r.events.push_back(e);
  impact_summary(sim, r);
  return r;
}

void RunRecorder::finish(const RunSummary& summary) {
  if (!writer_) return;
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

RunSummary run_scene(const Scene& scene, const RunOptions& options) {
  const auto start = Clock::now();
  const auto warnings = validate(scene);
  Simulation sim(scene);
  RunRecorder recorder(sim, options.output);
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  // Validation, allocation and the file's creation are timed apart from the
  // stepping: the stepping rate is that of the steps (with their recording).
  const double setup = elapsed();
  auto with_rate = [&](RunSummary r) {
    r.setup_seconds = setup;
    const double stepping = r.wall_seconds - setup;
    r.cell_updates_per_second = stepping > 0 ? sim.cell_updates() / stepping : 0.0;
    return r;
  };
  try {
    // Steps between the points where fields are read (snapshots, and
    // after_step when it asks for fields) go in one pass of temporal
    // blocking (Simulation::advance); fields_every = 1 steps one by one.
    auto on_step = [&] {
      recorder.record(sim);
      if (options.after_step) options.after_step(sim, recorder);
    };
    // Receivers read the field at their nodes every step: no blocking then.
    const bool fields_each_step = options.fields_every == 1 || recorder.receivers().count() > 0;
    const int block = fields_each_step ? 1 : sim.time_block();
    auto until_multiple = [&](int every) { return every > 0 ? every - sim.step_index() % every : block; };
    while (!sim.finished()) {
      if (options.cancel && options.cancel->load(std::memory_order_relaxed)) break;
      const int n = std::min({block, until_multiple(recorder.snapshot_every()),
                              until_multiple(std::max(0, options.fields_every))});
      if (n <= 1) {
        sim.step();
        on_step();
      } else {
        sim.advance(n, on_step);
      }
    }
  } catch (const RunError&) {
    RunSummary partial = with_rate(recorder.summary(sim, elapsed()));
    partial.complete = false;
    // The step that diverged counts in sim.step_index() but was not recorded.
    partial.steps = static_cast<int>(recorder.t().size());
    recorder.finish(partial);
    throw;
  } catch (const std::bad_alloc&) {
    // Out of memory mid-run: keep what was recorded, marked incomplete, if
    // that can still be done; the original error is what the caller sees.
    recorder.release_memory_reserve();
    try {
      RunSummary partial = recorder.summary(sim, elapsed());
      partial.complete = false;
      partial.steps = static_cast<int>(recorder.t().size());
      recorder.finish(partial);
    } catch (...) {
    }
    throw;
  }
  RunSummary summary = with_rate(recorder.summary(sim, elapsed()));
  summary.warnings = warnings;
  recorder.finish(summary);
  return summary;
}

} // namespace indentlab
