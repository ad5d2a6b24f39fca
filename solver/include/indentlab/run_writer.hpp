#pragma once
/// @file run_writer.hpp
/// RunWriter: one run's HDF5 file, written as the run goes (layout in output.hpp).

#include "indentlab/snapshot_codec.hpp"

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace indentlab {

/// Writes one run. Not thread-safe; owned by the thread that runs the solver.
class RunWriter {
public:
  /// Creates "<path>.partial" (truncating). Throws IoError if the path
  /// cannot be created (the message names the path and the reason).
  /// scene_json: the validated scene; flat_attributes: (key, number) pairs
  /// written as root attributes. x: nx node abscissae, y: ny depths.
  RunWriter(const std::string& path, const std::string& scene_json,
            const std::vector<std::pair<std::string, double>>& flat_attributes, const std::vector<double>& x,
            const std::vector<double>& y);
  ~RunWriter(); ///< if finish() was not called: flushes and closes, keeps ".partial"
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  /// Append one stored step. sigma_yy, v, u: nx values each (surface, x >= 0).
  /// p_dot: punch velocity; t_P: time the load refers to (NaN: t).
  void append_step(double t, double X, double X_subgrid, double P, double p,
                   const std::vector<double>& sigma_yy, const std::vector<double>& v,
                   const std::vector<double>& u, double p_dot = 0.0,
                   double t_P = std::numeric_limits<double>::quiet_NaN());
  /// Append one snapshot at time t: fields as (name, ny*nx values, x fastest).
  /// Every snapshot must carry the same field names.
  void append_snapshot(double t,
                       const std::vector<std::pair<std::string, const std::vector<float>*>>& fields);
  /// The same from a snapshot compressed beforehand (compress_snapshot):
  /// its chunks are written as they are (H5Dwrite_chunk), so this thread
  /// does no compression; the file holds the same floats as append_snapshot's
  /// (HDF5's own deflate makes other bytes of them). In a file whose HDF5
  /// has no deflate encoder, the values are written instead.
  void append_snapshot(const CompressedSnapshot& snapshot);
  /// Create the snapshot datasets now (the names the snapshots will carry),
  /// before the first flush (see flush()). Optional: append_snapshot()
  /// creates them at the first snapshot otherwise.
  void declare_snapshot_fields(const std::vector<std::string>& names);
  /// Create the /receivers group: positions (r pairs), predicted arrivals
  /// (r each) and the names of the sampled fields. Call once, before
  /// append_receivers().
  void add_receivers(const std::vector<std::pair<double, double>>& positions,
                     const std::vector<std::string>& fields, const std::vector<double>& arrival_p,
                     const std::vector<double>& arrival_s, const std::vector<double>& arrival_r);
  /// Append one sample time: values[f] holds r values of field f (in the
  /// order given to add_receivers).
  void append_receivers(double t, const std::vector<std::vector<double>>& values);
  /// More per-step series in group `group` (one double a row each, named
  /// `names`), written at the rows of append_step (append_step_series first,
  /// then append_step); before the first flush, once. The sliding punch's
  /// /sliding/x_p, X_left, X_right (docs/sliding.md).
  void add_step_series(const std::string& group, const std::vector<std::string>& names);
  /// One row of the series of add_step_series, in its order.
  void append_step_series(const std::vector<double>& values);
  /// Friction runs (docs/friction.md): create the /friction group,
  /// stick_edge [n] and sigma_xy, state [n x nx], before the first flush.
  /// Call once; then append_friction() before each append_step().
  void add_friction();
  /// One stored step of a friction run: the stick zone's edge (d, -1 if the
  /// centre does not stick), the surface shear sigma_xy (nx values, lam +
  /// 2 mu) and each node's state (nx values: 0 free, 1 stick, 2 slip).
  void append_friction(double stick_edge, const std::vector<double>& sigma_xy,
                       const std::vector<double>& state);
  /// Update steps_done and flush to disk (H5Fflush). Between flushes the
  /// file on disk stays as of the last one (metadata is written only here).
  /// The first flush puts the file in HDF5's SWMR write mode (1.10 file
  /// format): from then on a kill at any moment, inside a flush included,
  /// leaves a file that reads back at least as of the last completed flush
  /// (read_run_file; h5py with swmr=True, since a killed writer leaves the
  /// file marked "open for SWMR write"; h5clear -s clears the mark).
  /// Declare the snapshot fields and add the receivers before it: objects
  /// created in SWMR mode are not kill-safe.
  void flush(long steps_done);
  /// Write summary attributes (name, number or string as JSON text), mark
  /// complete = 1 (or 0 with status when !complete), flush, close, rename
  /// ".partial" to the final path, and write the XDMF sidecar
  /// ("<path without .h5>.xdmf") when snapshots exist.
  void finish(const std::string& summary_json, bool complete, long steps_done);

  /// Frees the address space the writer holds back from the start (4 MiB
  /// plus two surface chunks), so that after an allocation failure
  /// (std::bad_alloc) there is memory left to write the summary and close
  /// the file.
  ///
  /// Memory: every method that calls HDF5 first checks that 4 MiB plus two
  /// chunks (four snapshot chunks for append_snapshot: the chunk, the shuffle and deflate outputs, slack) of
  /// address space are free, and throws std::bad_alloc before touching the file when they are not; HDF5
  /// itself is never left to fail an allocation. After that exception the file is intact: release the reserve
  /// and finish() (or destroy the writer) to close it with complete = 0.
  void release_memory_reserve() noexcept;

  const std::string& final_path() const;
  const std::string& partial_path() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace indentlab
