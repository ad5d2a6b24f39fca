#pragma once
/// @file output.hpp
/// HDF5 run file (one per run) with an XDMF sidecar for ParaView.
///
/// Layout (documented in README.md):
///   /                      attributes: format = "indentlab-run", version = 1,
///                          complete (0/1), steps_done, scene_json (string),
///                          and scene keys flattened ("material.kappa", ...)
///   /scene_json            string dataset, the validated scene
///   /grid/x  [nx]          node abscissae (d), /grid/y [ny] depths (d)
///   /series/t        [n]   time of each stored step (d/c1)
///   /series/X        [n]   contact edge, grid point (d)
///   /series/X_subgrid[n]   contact edge, sub-grid estimate (d)
///   /series/P        [n]   load on the punch (lam+2mu) d
///   /series/p        [n]   punch penetration p(t) (d)
///   /series/p_dot    [n]   punch velocity over the last step (c1)
///   /series/t_P      [n]   time the load P refers to (t - dt for the SBP closure)
///   /surface/sigma_yy [n x nx]  surface histories (time x points), row-major
///   /surface/v        [n x nx]
///   /surface/u        [n x nx]
///   /snapshots/t      [m]
///   /snapshots/<field> [m x ny x nx]  field snapshots, y slowest... x fastest
///   /receivers/positions [r x 2]  receiver (x, y) (d), when the scene has receivers
///   /receivers/arrival_P, arrival_S, arrival_R [r]  predicted arrivals (d/c1)
///   /receivers/t      [m]   time of each sample (every step)
///   /receivers/<field> [m x r]  u, v and output.receiver_fields at the receivers
///   /summary               attributes of the final summary (when complete)
/// All extendible datasets are chunked and grow as the run goes; the file is
/// written to "<path>.partial" and renamed to <path> by finish(). flush()
/// is called periodically so that a killed run leaves a readable partial
/// file whose root attribute complete = 0 and steps_done tell how far it got.

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace indentlab {

/// One snapshot made ready for the file away from the writer's thread
/// (compress_snapshot): each field's ny*nx floats, and the same bytes as
/// the snapshot datasets' filters store them (HDF5's shuffle, then zlib's
/// compress2 at level 1, what HDF5's deflate filter calls).
struct CompressedSnapshot {
  double t = 0;
  std::vector<std::string> names;
  std::vector<std::vector<float>> values;         ///< the fields as given
  std::vector<std::vector<unsigned char>> chunks; ///< values[k] shuffled and deflated
};

/// Shuffles and deflates each field (no HDF5 call: safe on any thread).
/// Throws std::bad_alloc when zlib or the buffers cannot get memory.
CompressedSnapshot compress_snapshot(double t, std::vector<std::string> names,
                                     std::vector<std::vector<float>> values);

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
  /// does no compression; the file is the same as append_snapshot's. In a
  /// file whose HDF5 has no deflate encoder, the values are written instead.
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

/// Contents of a run file read back (for the GUI's replay and for tests).
struct RunFile {
  std::string scene_json;
  std::string summary_json; ///< text given to finish(); empty if none (partial file)
  bool complete = false;
  long steps_done = 0;
  std::vector<double> x, y;
  std::vector<double> t, X, X_subgrid, P, p;
  std::vector<double> p_dot, t_P; ///< empty in files written before they existed
  int nx = 0;
  std::vector<double> sigma_yy, v, u; ///< t.size() x nx, row-major
  std::vector<double> snapshot_t;
  /// Receivers (empty without): positions, predicted arrivals, sample times,
  /// and per field (receiver_fields) receiver_t.size() x r values, row-major.
  std::vector<std::pair<double, double>> receiver_positions;
  std::vector<double> receiver_arrival_p, receiver_arrival_s, receiver_arrival_r;
  std::vector<double> receiver_t;
  std::vector<std::string> receiver_fields;
  std::vector<std::vector<double>> receiver_values;
  std::vector<std::string> snapshot_fields;
  /// What could not be read from a file with complete = 0, one line each:
  /// "surface/v: <the HDF5 error>; its values are NaN". A kill that tears
  /// a metadata write between two pages (a block whose checksum then
  /// fails: docs/reliability.md) loses the object that block describes;
  /// the rest of the file is read. A lost snapshot field or receiver field
  /// is left out of snapshot_fields / receiver_fields, a lost row series
  /// (but t) or surface dataset is NaN, a lost summary is empty. Empty for a
  /// complete file: any error there refuses the file.
  std::vector<std::string> lost;
  /// Read one snapshot of one field (ny*nx values).
  std::vector<float> read_snapshot(const std::string& path, const std::string& field, int index) const;
};

/// Open a run file. Throws IoError with a clear message if the file is
/// missing, not HDF5, or not an IndentLab run ("foreign file"), or if its
/// root, grid or series/t cannot be read; other objects of a file with
/// complete = 0 that cannot be read are listed in RunFile::lost.
RunFile read_run_file(const std::string& path);

} // namespace indentlab
