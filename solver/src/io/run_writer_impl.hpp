#pragma once
/// @file io/run_writer_impl.hpp
/// The state of a RunWriter (internal to io/) and the steps its public
/// methods are made of: the file's creation (run_writer_create.cpp), the
/// guards that come before every HDF5 call and the parking after a failed
/// one (write_guards.cpp), the appends (run_writer.cpp).

#include "indentlab/run_writer.hpp"
#include "io/hdf5.hpp"
#include "io/run_layout.hpp"

#include <cstddef>
#include <cstdint>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace indentlab {

struct RunWriter::Impl {
  std::string path, partial;
  std::vector<double> x, y;
  hsize_t nx = 0, ny = 0;
  bool deflate = false;
  bool created = false; ///< the partial file exists on disk
  bool closed = false;  ///< finish() ran (successfully or not)
  bool broken = false;  ///< an HDF5 call failed: parked, nothing touches the file again
  bool swmr = false;    ///< in SWMR write mode (from the first flush on, see run_writer.cpp)
  std::string broken_message;
  int fd = -1; ///< the sec2 driver's descriptor of the partial file (for park())
  // Disk reserve (see write_guards.cpp); offsets in bytes.
  bool reserve_supported = true;
  std::uint64_t reserved_end = 0; ///< space is allocated up to here
  std::uint64_t known_size = 0;   ///< file size at the last fstat
  std::uint64_t since_fstat = 0;  ///< bytes appended since then
  std::uint64_t since_flush = 0;  ///< bytes appended since the last flush
  long steps_done = 0;
  hsize_t n_steps = 0, n_snaps = 0; ///< rows of the step datasets in the file; snapshots
  /// Stored steps given to append_step and not yet in the file, row after
  /// row: the surface rows (nx values each) and the series' values. Written
  /// together when they fill a block (block_rows) and before every flush,
  /// finish and close (write_pending_steps), so that a flushed file holds
  /// every step given.
  std::vector<double> pending_surface[3];
  std::vector<double> pending_series[layout::kSeries];
  hsize_t pending_steps = 0;
  /// Address space held back for closing the file after an allocation
  /// failure (release_memory_reserve): a mapping never touched, so it costs
  /// no resident memory. Sized in create() from the largest chunk.
  void* memory_reserve = nullptr;
  std::size_t memory_reserve_bytes = 0;
  bool memory_released = false;
  std::size_t largest_chunk = 0;  ///< bytes of the largest chunk but a snapshot's
  std::size_t snapshot_chunk = 0; ///< bytes of one snapshot chunk (one field, ny x nx floats)

  // Declared after `file` so that they are destroyed (closed) before it.
  h5::Hid file;
  h5::Hid series[layout::kSeries]; ///< t, X, X_subgrid, P, p, p_dot, t_P
  h5::Hid surface[3];              ///< sigma_yy, v, u
  h5::Hid snap_t;
  std::vector<std::string> field_names;
  std::vector<h5::Hid> snap_fields;
  std::vector<double> snap_times;
  hsize_t n_receivers = 0, n_receiver_samples = 0;
  h5::Hid receiver_t;
  std::vector<std::string> receiver_names;
  std::vector<h5::Hid> receiver_fields;
  std::string step_group; ///< add_step_series' group ("" if none)
  std::vector<std::string> step_names;
  std::vector<h5::Hid> step_series;
  hsize_t n_step_series = 0;
  /// Friction runs only (add_friction): the stick edge series and the
  /// surface shear and state rows, appended with the surface.
  h5::Hid friction_edge;
  h5::Hid friction_rows[2]; ///< sigma_xy, state
  hsize_t n_friction = 0;

  ~Impl() { release_memory(); }

  // --- the file (run_writer_create.cpp)
  /// File access of the writer: metadata cache that does not evict, 1.10 format.
  h5::Hid file_access() const;
  /// Creates the partial file with its root attributes, grid and every
  /// group and row dataset, flushed; throws IoError or std::bad_alloc.
  void create(const std::string& scene_json, const std::vector<std::pair<std::string, double>>& flat);
  /// Creates the snapshot datasets (one per field, m x ny x nx floats,
  /// shuffled and deflated at level 1, one chunk per snapshot, no chunk cache).
  void create_snapshot_fields(const std::vector<std::string>& names);

  // --- appends (run_writer.cpp)
  /// One snapshot: the fields' names and values (ny*nx each); chunks, when
  /// given, the values already shuffled and deflated (compress_snapshot),
  /// written as they are.
  void append_snapshot(double t, const std::vector<std::string>& names,
                       const std::vector<const std::vector<float>*>& values,
                       const std::vector<std::vector<unsigned char>>* chunks);

  /// Rows of the step datasets written at once: a surface chunk's (at
  /// least 1, at most 1024, the series' chunk).
  hsize_t block_rows() const;
  /// Writes the pending steps (surface first, t last), if any; parks the
  /// writer if HDF5 fails.
  void write_pending_steps();

  // --- guards (write_guards.cpp)
  void release_memory() noexcept;
  /// Free address space an HDF5 call may need: the call's own chunk buffers
  /// (`chunks` of the largest size: the chunk itself and the deflate output)
  /// plus 4 MiB for HDF5's small allocations and the C++ run time.
  std::size_t headroom(std::size_t chunks, std::size_t chunk) const { return (4u << 20) + chunks * chunk; }
  std::size_t headroom(std::size_t chunks) const { return headroom(chunks, largest_chunk); }
  /// Throws std::bad_alloc, before HDF5 is called, when `bytes` of address
  /// space cannot be had now. Nothing is checked once the reserve has been
  /// released: the file is being closed with it.
  void require_memory(std::size_t bytes) const;
  /// Makes sure the disk holds `bytes` more beyond what the file needs
  /// already (plus the slack); throws IoError (not parked) when it cannot.
  void reserve(std::uint64_t bytes);
  /// Throws IoError when the writer is parked or finished.
  void require_open(const char* fn) const;
  /// After a failed HDF5 call: drops every identifier without closing it and
  /// points the file's descriptor at /dev/null.
  void park(const std::string& why);
  /// Closes every handle; returns false if any close failed. A failed
  /// H5Fclose leaves nothing to touch (every identifier is forgotten).
  bool close_all();
  /// After a failure behind a closed file (fsync, rename): reopens the
  /// partial file and sets complete = 0 in place, best effort, so that no
  /// file claims to be complete without its final name.
  void mark_incomplete() noexcept;

  /// Runs `body` (HDF5 writes); an IoError from it parks the writer.
  template <class Body> void guarded(Body&& body) {
    try {
      body();
    } catch (const IoError& e) {
      park(e.what());
      throw;
    } catch (const std::bad_alloc&) {
      park("'" + partial + "': out of memory while writing");
      throw;
    }
  }
};

} // namespace indentlab
