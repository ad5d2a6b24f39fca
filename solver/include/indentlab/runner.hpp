#pragma once
/// @file runner.hpp
/// A headless run of a scene: steps the Simulation, records the time series
/// (docs/method.md section 4 diagnostics), writes the HDF5 run file, and makes the
/// summary. Used by indentlab-batch and by the GUI's worker thread.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "indentlab/events.hpp"
#include "indentlab/receivers.hpp"
#include "indentlab/simulation.hpp"

namespace indentlab {

class RunMemory;
class RunWriter;
class SnapshotCompressor;
struct RunFile;

/// Final figures of a run (the batch runner's --summary).
struct RunSummary {
  double contact_speed = 0;                 ///< alpha/c1, slope of the sub-grid X(t) over the second half
  double contact_speed_grid = 0;            ///< the same from the grid-node edge
  std::optional<double> contact_speed_load; ///< subsonic wedge: slope of P over (pi A)
  std::optional<double> contact_speed_reference; ///< (19), (P) or alpha0 where one applies
  std::string reference_source;
  std::string regime, regime_detail;
  double cR = 0, c2 = 0;
  double edge = 0, edge_subgrid = 0, load = 0, t_end = 0;
  int steps = 0, nx = 0, ny = 0;
  double dx = 0, dt = 0;
  double wall_seconds = 0;            ///< the whole run: setup and steps (s)
  double setup_seconds = 0;           ///< validation, allocation, file creation (s)
  double cell_updates_per_second = 0; ///< over the steps: cell updates / (wall - setup)
  bool complete = false;
  std::string scheme, precision;
  /// With an accuracy target: which precision was chosen and why (precision_choice.hpp); else "".
  std::string precision_choice;
  std::vector<std::string> warnings;
  std::string output;             ///< path of the HDF5 file written, or ""
  PointTable receivers;           ///< receiver positions (d)
  std::vector<Arrivals> arrivals; ///< predicted arrivals at each receiver (d/c1)
  std::vector<Event> events;      ///< run events (events.hpp): edge speed crossings, layer reached
  // Receding contact and impact (docs/impact.md).
  double max_load = 0, max_penetration = 0;
  std::optional<double> contact_time; ///< first time the load is zero after contact; none if still in contact
  std::optional<double> rebound_speed; ///< impact: -p' when contact ends (c1), positive away from the solid
  std::optional<double> restitution;   ///< impact: rebound_speed / V0
  std::optional<double> energy_radiated_fraction; ///< impact: 1 - K_sep / (M V0^2/2 + F p_sep)
  std::optional<double> energy_balance_error;     ///< impact, SBP: relative error of the energy identity
  std::optional<double> energy_contact_loss;      ///< impact, SBP: contact loss over the energy put in
  std::optional<double> energy_absorbed;          ///< impact, SBP: damping layer's share of the energy put in
  // The sliding punch (docs/sliding.md); sliding_speed unset when it does not slide.
  std::optional<double> sliding_speed;               ///< U/c1
  std::string sliding_regime, sliding_regime_detail; ///< U against cR, c2, c1 (as the edge's regime)
  double punch_position = 0;                         ///< x_p(t_end) (d)
  double contact_left = 0, contact_right = 0;        ///< the contact region in x at t_end (d)
  /// Sliding with friction (docs/friction.md): the stick zone's ends in x at
  /// t_end (d, Simulation::stick_left/right); unset when no node sticks then.
  std::optional<double> stick_left, stick_right;
  bool sliding_friction = false; ///< the run slides with friction: the summary has stick_left, stick_right
};

nlohmann::json summary_to_json(const RunSummary& s);

/// Where a recorder compresses its snapshots. The file's data are the same
/// whichever (tests/test_snapshot_writer.cpp).
enum class SnapshotCompression {
  /// By the record() that makes them, which also writes them.
  InCaller,
  /// On threads of their own while the caller steps on; written (then
  /// flushed) by the record() of the next snapshot, or by finish() (or the
  /// destructor). indentlab-batch and sweeps.
  Apart,
  /// Apart, on threads of idle priority (indentlab/idle_priority.hpp), so
  /// that the solver's and the GUI's threads come first: the window's runs
  /// (docs/engineering/output.md, "Who compresses").
  ApartAtIdlePriority,
};

/// Records a run as it goes: time series in memory, the HDF5 file on disk,
/// and on request what the file holds in a RunFile in memory.
class RunRecorder {
public:
  /// output_path empty: no file. Throws IoError if the file cannot be created.
  /// compression: where snapshots are compressed (SnapshotCompression).
  /// results (not owned; null: none): filled, file or not, with what
  /// read_run_file would read from the run's file, the snapshots' values
  /// included (RunFile::snapshot_values); the summary, complete and
  /// steps_done by finish(). Snapshots are then made without a file too.
  RunRecorder(const Simulation& sim, const std::string& output_path,
              SnapshotCompression compression = SnapshotCompression::Apart, RunFile* results = nullptr);
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  /// Call after every step: appends X, P, p; the surface every
  /// output.surface_every steps; snapshots at output.snapshot_interval;
  /// flushes the file every few seconds.
  void record(const Simulation& sim);
  /// Figures of the run so far.
  RunSummary summary(const Simulation& sim, double wall_seconds) const;
  /// Write the summary, close and rename the file (complete or not).
  void finish(const RunSummary& summary);
  /// After std::bad_alloc: frees the writer's memory reserve (RunWriter).
  void release_memory_reserve() noexcept;

  const std::vector<double>& t() const { return t_; }
  const std::vector<double>& edge() const { return X_; }
  const std::vector<double>& edge_grid() const { return Xg_; }
  const std::vector<double>& load() const { return P_; }
  /// Friction runs: the stick zone's edge at each step (Simulation::stick_edge;
  /// a sliding punch: half the stick zone's length, stick_right - stick_left
  /// over 2), -1 without a stick zone; empty otherwise. The friction events
  /// (stick zone, full slip, stick again) are read from it.
  const std::vector<double>& stick_edge() const { return C_; }
  /// The receivers' traces (every step; empty without receivers).
  const ReceiverTraces& receivers() const { return receivers_; }
  const std::vector<double>& penetration() const { return p_; }
  const std::vector<double>& punch_velocity() const { return V_; }
  double load_lag() const { return load_lag_; }
  /// Steps between field snapshots (0: none, also without an output file
  /// unless the results are kept in memory).
  int snapshot_every() const { return snapshot_every_; }

private:
  void impact_summary(const Simulation& sim, RunSummary& r) const;
  void sliding_summary(const Simulation& sim, RunSummary& r) const;
  ReceiverTraces receivers_;
  std::vector<double> t_, X_, Xg_, P_, p_, V_;
  bool friction_ = false;
  std::vector<double> C_;         ///< friction: stick edge (a slider: half the zone) per step
  std::vector<double> state_row_; ///< friction: the state row being written (0 free, 1 stick, 2 slip)
  double load_lag_ = 0;           ///< time() - stress_time(): the load refers to t - lag
  /// Writes the snapshot being compressed, if any, once it is done; true if
  /// one was written.
  bool write_compressed_snapshot();
  /// A stored step (every output.surface_every steps and the last): the
  /// file's rows and the results' (state_row_ made first with friction).
  void record_stored_step(const Simulation& sim);
  /// A snapshot made, kept and written (or handed to the compressor); true
  /// if a snapshot reached the file (then flushed).
  bool record_snapshot(const Simulation& sim);
  /// finish() of the file: the last snapshot, the summary, closed and renamed.
  void finish_file(const RunSummary& summary);
  std::unique_ptr<RunWriter> writer_;
  std::unique_ptr<SnapshotCompressor> compressor_; ///< after writer_: stopped before it closes
  std::unique_ptr<RunMemory> memory_;              ///< with results: the RunFile filled as the file is
  std::vector<FieldKind> snapshot_fields_;
  std::vector<std::string> snapshot_names_;
  int snapshot_every_ = 0;
  double last_flush_ = 0;
  std::string path_;
};

/// Options of run_scene.
struct RunOptions {
  std::string output;                        ///< HDF5 path, or "" for none
  const std::atomic<bool>* cancel = nullptr; ///< checked once per step
  /// Called after every step (progress lines, frame export).
  std::function<void(const Simulation&, const RunRecorder&)> after_step;
  /// Steps at which after_step reads fields (compute_field) or changes the
  /// state: every fields_every-th step (and the last); 0: never. Between
  /// them, and between snapshots, the run advances several steps per pass
  /// over the grid (temporal blocking, docs/engineering/performance.md); after_step then
  /// still sees every step's time, surface, edge and load. 1 (default):
  /// one step at a time; so too with receivers (they read the field every step).
  int fields_every = 1;
  /// Copied into the summary (RunSummary::precision_choice) and so into the run file.
  std::string precision_choice;
  /// Not owned; null: none. Filled with what the run file holds (output or
  /// not), as read_run_file would read it, and the snapshots' values
  /// (RunRecorder): a run's results without a file. The steps go as with a
  /// file: passes end at the snapshots either way.
  RunFile* results = nullptr;
};

/// Run a validated scene to t_end (or until cancelled: complete = false).
/// Throws InputError (scene), IoError (output), RunError (divergence; the
/// file keeps the steps done so far).
RunSummary run_scene(const Scene& scene, const RunOptions& options);

} // namespace indentlab
