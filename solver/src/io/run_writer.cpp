/// @file io/run_writer.cpp
/// RunWriter (run_writer.hpp): one run's HDF5 file, appended step by step,
/// flushed now and then, finished by a rename.
///
/// Before every HDF5 call the writer checks the disk reserve and free
/// address space, and a writer whose call failed is parked
/// (write_guards.cpp). A kill (SIGKILL) can come inside a flush, where the
/// plain writer left a mix of old and new metadata (an object header pointing
/// past the superblock's end of file: 2 of 160 kills of a soak, and most
/// kills inside a flush at the killwrite shim's points, test_kill_points).
/// So the file uses the 1.10 format (checksummed metadata) and goes into SWMR
/// write mode at its first flush (H5Fstart_swmr_write): metadata is then
/// written without the accumulator and in dependency order (a chunk index
/// before the object header whose extent covers it), which keeps the file on
/// disk readable at every write. Objects created in SWMR mode are not covered
/// by that order (measured: a group's link reached the file before the new
/// dataset's header), so every object is created before the first flush:
/// RunRecorder declares the snapshot fields, and the /summary group is
/// created empty with the file; finish() only adds attributes to it (a kill
/// inside that last flush can leave them half written in a file with
/// complete = 0, whose data stay readable; read_run_file then drops the
/// summary). docs/engineering/reliability.md tells the whole story.

#include "indentlab/files.hpp"
#include "io/hdf5_write.hpp"
#include "io/run_writer_impl.hpp"
#include "io/xdmf.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <unistd.h>

namespace indentlab {
using namespace h5;
using layout::kSeries;
using layout::series_names;
using layout::surface_names;

void RunWriter::Impl::append_snapshot(double t, const std::vector<std::string>& names,
                                      const std::vector<const std::vector<float>*>& values,
                                      const std::vector<std::vector<unsigned char>>* chunks) {
  require_open("append_snapshot");
  const std::size_t size = static_cast<std::size_t>(nx * ny);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    const std::vector<float>* data = values[i];
    if (name.empty() || name == "t" || name.find('/') != std::string::npos || name == ".")
      throw IoError("'" + partial + "': append_snapshot: invalid field name '" + name + "'");
    if (data == nullptr || data->size() != size)
      throw IoError("'" + partial + "': append_snapshot: field '" + name + "' has " +
                    std::to_string(data ? data->size() : 0) +
                    " values, expected ny*nx = " + std::to_string(size));
  }
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (names[i] == names[j])
        throw IoError("'" + partial + "': append_snapshot: duplicate field '" + names[i] + "'");
  const bool first = n_snaps == 0 && field_names.empty();
  if (first && names.empty()) throw IoError("'" + partial + "': append_snapshot: no fields");
  if (!first) {
    bool same = names.size() == field_names.size();
    for (std::size_t i = 0; same && i < names.size(); ++i)
      same = std::find(field_names.begin(), field_names.end(), names[i]) != field_names.end();
    if (!same)
      throw IoError("'" + partial + "': append_snapshot: field names differ from the first snapshot");
  }
  // One chunk per snapshot and field; snapshots/t in chunks of 256.
  reserve(4 * nx * ny * (first ? names.size() : field_names.size()) + (n_snaps % 256 == 0 ? 8 * 256 : 0) +
          256);
  // The chunk, the shuffle filter's output, the deflate output, slack
  // (a chunk compressed beforehand needs none of them, but its copy).
  require_memory(headroom(chunks != nullptr ? 2 : 4, snapshot_chunk));
  guarded([&] {
    if (first) create_snapshot_fields(names);
    for (std::size_t k = 0; k < field_names.size(); ++k) {
      const auto i =
          static_cast<std::size_t>(std::find(names.begin(), names.end(), field_names[k]) - names.begin());
      const std::string name = "snapshots/" + field_names[k];
      if (chunks != nullptr)
        append_chunk(snap_fields[k].get(), {ny, nx}, n_snaps, (*chunks)[i], partial, name);
      else
        append_row(snap_fields[k].get(), {ny, nx}, n_snaps, native_float(), values[i]->data(), partial, name);
    }
    // t last: it is what marks the snapshot as complete for a reader.
    append_row(snap_t.get(), {}, n_snaps, native_double(), &t, partial, "snapshots/t");
  });
  ++n_snaps;
  snap_times.push_back(t);
}

RunWriter::RunWriter(const std::string& path, const std::string& scene_json,
                     const std::vector<std::pair<std::string, double>>& flat_attributes,
                     const std::vector<double>& x, const std::vector<double>& y)
    : impl_(std::make_unique<Impl>()) {
  H5Scope scope;
  if (path.empty()) throw IoError("cannot create run file: empty path");
  impl_->path = path;
  impl_->partial = path + ".partial";
  impl_->x = x;
  impl_->y = y;
  impl_->nx = x.size();
  impl_->ny = y.size();
  impl_->deflate = deflate_available();
  try {
    impl_->create(scene_json, flat_attributes);
  } catch (...) {
    // Nothing of this run is worth keeping: park (never close a file whose
    // writes may have failed) and remove the partial file.
    impl_->park("");
    H5Eclear2(h5e_default());
    if (impl_->created) ::unlink(impl_->partial.c_str());
    throw;
  }
}

RunWriter::~RunWriter() {
  if (!impl_ || impl_->closed) return;
  try {
    H5Scope scope;
    Impl& m = *impl_;
    m.release_memory(); // closing: what the reserve held is for this
    try {
      if (!m.broken) m.write_pending_steps();
      const std::int64_t done = m.steps_done;
      update_attr(m.file.get(), "steps_done", native_int64(), &done, m.partial);
      check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), m.partial, "H5Fflush");
    } catch (...) {
      m.park("");
      return;
    }
    m.closed = true;
    m.close_all();
    H5Eclear2(h5e_default());
  } catch (...) {
  }
}

void RunWriter::append_step(double t, double X, double X_subgrid, double P, double p,
                            const std::vector<double>& sigma_yy, const std::vector<double>& v,
                            const std::vector<double>& u, double p_dot, double t_P) {
  H5Scope scope;
  Impl& m = *impl_;
  m.require_open("append_step");
  const std::vector<double>* surf[3] = {&sigma_yy, &v, &u};
  for (int i = 0; i < 3; ++i)
    if (surf[i]->size() != m.nx)
      throw IoError("'" + m.partial + "': append_step: " + surface_names[i] + " has " +
                    std::to_string(surf[i]->size()) + " values, expected nx = " + std::to_string(m.nx));
  // Room for a whole block first (what can throw, before any buffer
  // changes): the appends below then never reallocate.
  if (m.pending_steps == 0) {
    for (auto& rows : m.pending_surface)
      rows.reserve(m.block_rows() * m.nx);
    for (auto& values : m.pending_series)
      values.reserve(m.block_rows());
  }
  for (int i = 0; i < 3; ++i)
    m.pending_surface[i].insert(m.pending_surface[i].end(), surf[i]->begin(), surf[i]->end());
  const double vals[kSeries] = {t, X, X_subgrid, P, p, p_dot, std::isnan(t_P) ? t : t_P};
  for (int i = 0; i < kSeries; ++i)
    m.pending_series[i].push_back(vals[i]);
  ++m.pending_steps;
  if (m.pending_steps >= m.block_rows()) m.write_pending_steps();
}

hsize_t RunWriter::Impl::block_rows() const {
  return std::clamp<hsize_t>(layout::surface_chunk_rows(nx), 1, 1024);
}

void RunWriter::Impl::write_pending_steps() {
  if (pending_steps == 0) return;
  // HDF5 writes a whole chunk the first time a row lands in it; later rows
  // of that chunk are rewritten in place (no new space). Chunks begun by
  // rows n .. n + k - 1: those whose first row c j lies in that range.
  const hsize_t n = n_steps, k = pending_steps;
  const auto begun = [n, k](hsize_t c) { return (n + k + c - 1) / c - (n + c - 1) / c; };
  const hsize_t surface_rows = layout::surface_chunk_rows(nx);
  const hsize_t surface_chunks = begun(surface_rows), series_chunks = begun(1024);
  reserve(surface_chunks * 3 * 8 * surface_rows * nx + series_chunks * kSeries * 8 * 1024 + 256 * k);
  // HDF5 allocates when a row starts a new chunk; the rows after it are
  // copied into the cached chunk, so the check (an mmap) is made then.
  if (surface_chunks + series_chunks > 0) require_memory(headroom(2));
  guarded([&] {
    // Surface first and t last: a reader truncates to the shortest series.
    for (int i = 0; i < 3; ++i)
      append_rows(surface[i].get(), {nx}, n, k, native_double(), pending_surface[i].data(), partial,
                  std::string("surface/") + surface_names[i]);
    for (int i = kSeries - 1; i >= 0; --i)
      append_rows(series[i].get(), {}, n, k, native_double(), pending_series[i].data(), partial,
                  std::string("series/") + series_names[i]);
  });
  n_steps += k;
  pending_steps = 0;
  for (auto& v : pending_surface)
    v.clear();
  for (auto& v : pending_series)
    v.clear();
}

void RunWriter::append_snapshot(
    double t, const std::vector<std::pair<std::string, const std::vector<float>*>>& fields) {
  H5Scope scope;
  std::vector<std::string> names;
  std::vector<const std::vector<float>*> values;
  for (const auto& [name, data] : fields) {
    names.push_back(name);
    values.push_back(data);
  }
  impl_->append_snapshot(t, names, values, nullptr);
}

void RunWriter::append_snapshot(const CompressedSnapshot& snapshot) {
  H5Scope scope;
  if (snapshot.values.size() != snapshot.names.size() || snapshot.chunks.size() != snapshot.names.size())
    throw IoError("'" + impl_->partial + "': append_snapshot: a compressed snapshot with " +
                  std::to_string(snapshot.names.size()) + " names, " +
                  std::to_string(snapshot.values.size()) + " fields and " +
                  std::to_string(snapshot.chunks.size()) + " chunks");
  std::vector<const std::vector<float>*> values;
  for (const auto& v : snapshot.values)
    values.push_back(&v);
  impl_->append_snapshot(snapshot.t, snapshot.names, values, impl_->deflate ? &snapshot.chunks : nullptr);
}

void RunWriter::declare_snapshot_fields(const std::vector<std::string>& names) {
  H5Scope scope;
  Impl& m = *impl_;
  m.require_open("declare_snapshot_fields");
  if (!m.field_names.empty() || m.n_snaps > 0)
    throw IoError("'" + m.partial + "': declare_snapshot_fields after the first snapshot");
  if (names.empty()) throw IoError("'" + m.partial + "': declare_snapshot_fields: no fields");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    if (name.empty() || name == "t" || name.find('/') != std::string::npos || name == ".")
      throw IoError("'" + m.partial + "': declare_snapshot_fields: invalid field name '" + name + "'");
    for (std::size_t j = 0; j < i; ++j)
      if (names[j] == name)
        throw IoError("'" + m.partial + "': declare_snapshot_fields: duplicate field '" + name + "'");
  }
  m.reserve(16 * 1024 * names.size());
  m.require_memory(m.headroom(2));
  m.guarded([&] { m.create_snapshot_fields(names); });
}

void RunWriter::add_receivers(const std::vector<std::pair<double, double>>& positions,
                              const std::vector<std::string>& fields, const std::vector<double>& arrival_p,
                              const std::vector<double>& arrival_s, const std::vector<double>& arrival_r) {
  H5Scope scope;
  Impl& m = *impl_;
  m.require_open("add_receivers");
  const std::string& pp = m.partial;
  if (m.receiver_t.valid()) throw IoError("'" + pp + "': add_receivers called twice");
  const std::size_t r = positions.size();
  if (r == 0 || fields.empty()) throw IoError("'" + pp + "': add_receivers: no receivers or no fields");
  if (arrival_p.size() != r || arrival_s.size() != r || arrival_r.size() != r)
    throw IoError("'" + pp + "': add_receivers: arrivals do not match the receivers");
  for (const auto& f : fields)
    if (f.empty() || f == "t" || f == "positions" || f.rfind("arrival_", 0) == 0 ||
        f.find('/') != std::string::npos)
      throw IoError("'" + pp + "': add_receivers: invalid field name '" + f + "'");
  m.require_memory(m.headroom(2));
  m.reserve(16 * 1024 + 8 * 5 * r);
  m.guarded([&] {
    Hid g = make_group(m.file.get(), "receivers", pp, true);
    {
      std::vector<double> xy;
      for (const auto& [x, y] : positions) {
        xy.push_back(x);
        xy.push_back(y);
      }
      const hsize_t dims[2] = {r, 2};
      Hid space = make(H5Screate_simple(2, dims, nullptr), H5Sclose, pp, "H5Screate_simple positions");
      Hid d = make(
          H5Dcreate2(g.get(), "positions", ieee_f64(), space.get(), h5_default(), h5_default(), h5_default()),
          H5Dclose, pp, "H5Dcreate2 'receivers/positions'");
      check(H5Dwrite(d.get(), native_double(), h5_all(), h5_all(), h5_default(), xy.data()), pp,
            "H5Dwrite 'receivers/positions'");
    }
    write_vector(g.get(), "arrival_P", arrival_p, pp);
    write_vector(g.get(), "arrival_S", arrival_s, pp);
    write_vector(g.get(), "arrival_R", arrival_r, pp);
    m.n_receivers = r;
    for (const auto& f : fields) {
      m.receiver_fields.push_back(make_extendible(g.get(), f, ieee_f64(), {r}, 1024, false, pp));
      m.receiver_names.push_back(f);
    }
    m.receiver_t = make_extendible(g.get(), "t", ieee_f64(), {}, 1024, false, pp);
  });
}

void RunWriter::append_receivers(double t, const std::vector<std::vector<double>>& values) {
  H5Scope scope;
  Impl& m = *impl_;
  m.require_open("append_receivers");
  if (!m.receiver_t.valid()) throw IoError("'" + m.partial + "': append_receivers before add_receivers");
  if (values.size() != m.receiver_fields.size())
    throw IoError("'" + m.partial + "': append_receivers: " + std::to_string(values.size()) +
                  " fields, expected " + std::to_string(m.receiver_fields.size()));
  for (std::size_t f = 0; f < values.size(); ++f)
    if (values[f].size() != m.n_receivers)
      throw IoError("'" + m.partial + "': append_receivers: field '" + m.receiver_names[f] + "' has " +
                    std::to_string(values[f].size()) + " values, expected " + std::to_string(m.n_receivers));
  m.reserve(8 * (values.size() * m.n_receivers + 1));
  if (m.n_receiver_samples % 1024 == 0) m.require_memory(m.headroom(2)); // a new chunk (append_step)
  m.guarded([&] {
    for (std::size_t f = 0; f < values.size(); ++f)
      append_row(m.receiver_fields[f].get(), {m.n_receivers}, m.n_receiver_samples, native_double(),
                 values[f].data(), m.partial, "receivers/" + m.receiver_names[f]);
    // t last: a reader truncates to the shortest dataset.
    append_row(m.receiver_t.get(), {}, m.n_receiver_samples, native_double(), &t, m.partial, "receivers/t");
  });
  ++m.n_receiver_samples;
}

void RunWriter::flush(long steps_done) {
  H5Scope scope;
  Impl& m = *impl_;
  m.require_open("flush");
  m.write_pending_steps();
  m.require_memory(m.headroom(2));
  m.guarded([&] {
    const std::int64_t v = steps_done;
    update_attr(m.file.get(), "steps_done", native_int64(), &v, m.partial);
    if (m.swmr) {
      check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), m.partial, "H5Fflush");
    } else {
      // The structure is complete: SWMR mode from here on (it flushes).
      check(H5Fstart_swmr_write(m.file.get()), m.partial, "H5Fstart_swmr_write");
      m.swmr = true;
    }
  });
  m.steps_done = steps_done;
  m.since_flush = 0;
}

void RunWriter::finish(const std::string& summary_json, bool complete, long steps_done) {
  H5Scope scope;
  Impl& m = *impl_;
  m.require_open("finish");
  m.write_pending_steps();
  // 1. Everything but the complete flag, flushed: a failure here leaves the
  //    partial file with complete = 0 (the writer is parked).
  // 2. complete written in place (no allocation), then the file closed.
  // 3. fsync, rename over a regular file or nothing, fsync of the directory.
  //    A failure here sets complete = 0 again in the partial file.
  m.reserve(16 * summary_json.size() + (64u << 10)); // the summary group: dense attribute storage
  m.require_memory(m.headroom(2) + 16 * summary_json.size());
  m.guarded([&] {
    const hid_t root = m.file.get();
    if (!summary_json.empty()) {
      Hid g = make(H5Gopen2(root, "summary", h5_default()), H5Gclose, m.partial, "H5Gopen2 'summary'");
      write_attr_string(g.get(), "summary_json", summary_json, m.partial);
      nlohmann::json j = nlohmann::json::parse(summary_json, nullptr, false);
      if (j.is_object()) {
        for (const auto& [key, value] : j.items()) {
          if (key.empty() || key == "summary_json") continue;
          if (value.is_number())
            write_attr_double(g.get(), key, value.get<double>(), m.partial);
          else if (value.is_boolean())
            write_attr_int(g.get(), key, value.get<bool>() ? 1 : 0, m.partial);
          else if (value.is_string())
            write_attr_string(g.get(), key, value.get<std::string>(), m.partial);
          else
            write_attr_string(g.get(), key, value.dump(), m.partial);
        }
      }
    }
    const std::int64_t done = steps_done;
    update_attr(root, "steps_done", native_int64(), &done, m.partial);
    check(H5Fflush(root, H5F_SCOPE_GLOBAL), m.partial, "H5Fflush");
    m.steps_done = steps_done;
    const int flag = complete ? 1 : 0;
    update_attr(root, "complete", native_int(), &flag, m.partial);
    m.closed = true;
    if (!m.close_all()) fail(m.partial, "closing the file");
  });
  auto fail_after_close = [&](const std::string& what) {
    if (path_kind(m.partial) != PathKind::Regular)
      throw IoError(what + "; '" + m.partial + "' is gone (was its directory removed?)");
    if (complete) m.mark_incomplete();
    throw IoError(what + "; the run is kept in '" + m.partial + "' (complete = 0)");
  };
  try {
    sync_file(m.partial);
  } catch (const IoError& e) {
    fail_after_close(e.what());
  }
  const PathKind k = path_kind(m.path);
  if (k != PathKind::Missing && k != PathKind::Regular)
    fail_after_close("cannot write '" + m.path + "': it became " + describe(k) +
                     " during the run; left as it is");
  if (std::rename(m.partial.c_str(), m.path.c_str()) != 0)
    fail_after_close("cannot rename '" + m.partial + "' to '" + m.path + "': " + std::strerror(errno));
  sync_parent_dir(m.path);
  if (m.n_snaps > 0) write_xdmf(m.path, m.x, m.y, m.snap_times, m.field_names);
}

void RunWriter::release_memory_reserve() noexcept {
  impl_->release_memory();
}

const std::string& RunWriter::final_path() const {
  return impl_->path;
}
const std::string& RunWriter::partial_path() const {
  return impl_->partial;
}

} // namespace indentlab
