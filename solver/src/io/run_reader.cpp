/// @file io/run_reader.cpp
/// read_run_file (run_reader.hpp): a run file read back whole, but the snapshots
/// (RunFile::read_snapshot reads one at a time).
///
/// A file in SWMR mode carries "open for SWMR write" in its superblock until
/// it is closed: open_run opens such a file as an SWMR reader when a plain
/// open is refused (h5py: swmr=True), and a file killed before its first
/// flush (marked "open for write") read-only with the status flags ignored
/// (h5clear -s clears them for other readers). A kill that tears one metadata
/// write between two of its pages leaves a block whose checksum fails: in a
/// file with complete = 0 the reader then reads everything but the object
/// that block describes and names that object in RunFile::lost
/// (docs/engineering/reliability.md).

#include "indentlab/run_reader.hpp"
#include "indentlab/error.hpp"
#include "io/hdf5_read.hpp"
#include "io/run_layout.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace indentlab {
using namespace h5;
using layout::kSeries;
using layout::kSeriesRequired;
using layout::series_names;
using layout::surface_names;

namespace {

/// Opens a run file read-only after the existence / format checks.
Hid open_run(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw IoError("cannot open '" + path + "': no such file");
  if (std::filesystem::is_directory(st)) throw IoError("cannot open '" + path + "': is a directory");
  const htri_t is = is_hdf5_file(path.c_str());
  if (is == 0) {
    H5Eclear2(h5e_default());
    throw IoError("'" + path + "' is not an HDF5 file");
  }
  if (is < 0) {
    // H5Fis_hdf5 fails both for unreadable files and for files without an
    // HDF5 signature in some versions: tell them apart with a plain open.
    std::ifstream probe(path, std::ios::binary);
    if (!probe) {
      H5Eclear2(h5e_default());
      throw IoError("cannot open '" + path + "': " + std::strerror(errno));
    }
    H5Eclear2(h5e_default());
    throw IoError("'" + path + "' is not an HDF5 file");
  }
  hid_t fid = H5Fopen(path.c_str(), H5F_ACC_RDONLY, h5_default());
  if (fid < 0) {
    // A partial file being written, or left by a killed run, is marked
    // "open for (SWMR) write" in its superblock: open it as an SWMR reader,
    // which reads a consistent state (see the file comment).
    H5Eclear2(h5e_default());
    // Few read attempts: an SWMR reader retries a metadata block whose
    // checksum fails (a write in progress), 100 times by default with a
    // sleep that doubles from 1 ns each time (2^k ns before attempt k+1),
    // so a block a kill left torn between two pages of one write is never
    // given up on (h5py, at the default, was still retrying after 8 minutes);
    // 10 attempts give up within about a microsecond.
    Hid swmr_fapl = make(H5Pcreate(file_access_class()), H5Pclose, path, "H5Pcreate(file access)");
    check(H5Pset_metadata_read_attempts(swmr_fapl.get(), 10), path, "H5Pset_metadata_read_attempts");
    fid = H5Fopen(path.c_str(), acc_swmr_read(), swmr_fapl.get());
  }
  if (fid < 0) {
    // Marked "open for write" without SWMR: a run killed before its first
    // flush of rows. Read it as it is on disk, without writing the mark
    // away (what h5clear -s would do).
    H5Eclear2(h5e_default());
    Hid fapl = make(H5Pcreate(file_access_class()), H5Pclose, path, "H5Pcreate(file access)");
    hbool_t clear = true;
    if (H5Pexist(fapl.get(), "clear_status_flags") > 0 &&
        H5Pset(fapl.get(), "clear_status_flags", &clear) >= 0)
      fid = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
  }
  if (fid < 0) {
    const std::string detail = h5_detail();
    // HDF5 1.10.7+ locks a file it writes (flock): a run still being written.
    if (detail.find("unable to lock file") != std::string::npos)
      throw IoError("cannot open '" + path +
                    "': it is being written by another process (HDF5 file lock); open it when that run "
                    "has finished or stopped");
    throw IoError("HDF5 error on '" + path + "': H5Fopen failed" +
                  (detail.empty() ? "" : " (" + detail + ")"));
  }
  Hid file(fid, H5Fclose);
  if (!has_attr(file.get(), "format", path))
    throw IoError("'" + path + "' is an HDF5 file but not an IndentLab run (no format attribute)");
  const std::string format = read_attr_string(file.get(), "format", path);
  if (format != "indentlab-run")
    throw IoError("'" + path + "' is an HDF5 file but not an IndentLab run (format is '" + format + "')");
  return file;
}

/// In a file with complete = 0, an object whose HDF5 call fails (a kill
/// that tore one metadata write between two pages leaves a block whose
/// checksum fails: docs/engineering/reliability.md) is lost on its own: it is named in
/// RunFile::lost with what it costs and the rest is read. In a complete file
/// the error refuses the file.
class Salvage {
public:
  explicit Salvage(RunFile& r) : r_(r) {}
  /// Runs read(); false (and `name: <call>; <cost>` in lost) when it failed.
  template <class Read> bool operator()(const std::string& name, const std::string& cost, const Read& read) {
    try {
      read();
      return true;
    } catch (const H5CallError& e) {
      if (r_.complete) throw;
      H5Eclear2(h5e_default());
      r_.lost.push_back(name + ": " + e.call() + "; " + cost);
      return false;
    }
  }

private:
  RunFile& r_;
};

/// The root's attributes (version, complete, steps_done) and the scene.
void read_root(hid_t f, const std::string& path, RunFile& r) {
  if (has_attr(f, "version", path)) {
    const int version = read_attr_number<int>(f, "version", native_int(), path);
    if (version > 1)
      throw IoError("'" + path + "': run file version " + std::to_string(version) +
                    " is newer than this build reads (1)");
  }
  r.complete = has_attr(f, "complete", path) && read_attr_number<int>(f, "complete", native_int(), path) != 0;
  if (has_attr(f, "steps_done", path))
    r.steps_done = static_cast<long>(read_attr_number<std::int64_t>(f, "steps_done", native_int64(), path));
  if (link_exists(f, "scene_json", path)) {
    Hid d = open_dataset(f, "scene_json", path);
    r.scene_json = read_string(d.get(), false, path, "dataset 'scene_json'");
  } else if (has_attr(f, "scene_json", path)) {
    r.scene_json = read_attr_string(f, "scene_json", path);
  }
}

/// The summary. A kill inside finish()'s flush can leave the summary's
/// attributes half written in a file that is not complete: its data stay
/// readable, its summary is then dropped (a complete file's is read or an
/// error).
void read_summary(hid_t f, const std::string& path, RunFile& r) {
  if (!link_exists(f, "summary", path)) return;
  try {
    Hid g = make(H5Gopen2(f, "summary", h5_default()), H5Gclose, path, "H5Gopen2 'summary'");
    if (has_attr(g.get(), "summary_json", path))
      r.summary_json = read_attr_string(g.get(), "summary_json", path);
  } catch (const IoError& e) {
    if (r.complete) throw;
    H5Eclear2(h5e_default());
    r.summary_json.clear();
    const auto* call = dynamic_cast<const H5CallError*>(&e);
    r.lost.push_back(std::string("summary: ") + (call != nullptr ? call->call() : std::string(e.what())) +
                     "; the run's summary is lost");
  }
}

/// The series and the surface histories, cut to the rows all of them hold
/// (a run interrupted inside append_step may leave them one row apart); a
/// lost one (but series/t) is NaN.
void read_rows(hid_t f, const std::string& path, RunFile& r, Salvage& salvage) {
  const std::size_t nx = r.x.size();
  std::vector<double>* series[kSeries] = {&r.t, &r.X, &r.X_subgrid, &r.P, &r.p, &r.p_dot, &r.t_P};
  std::vector<double>* surface[3] = {&r.sigma_yy, &r.v, &r.u};
  bool series_lost[kSeries] = {}, surface_lost[3] = {};
  std::size_t n = std::numeric_limits<std::size_t>::max();
  for (int i = 0; i < kSeries; ++i) {
    const std::string name = std::string("series/") + series_names[i];
    if (i >= kSeriesRequired && !link_exists(f, name, path)) continue;
    const auto read = [&] { *series[i] = read_doubles_1d(f, name, path); };
    if (i == 0)
      read(); // the time axis: without it no row means anything
    else if (!salvage(name, "its values are NaN", read)) {
      series_lost[i] = true;
      continue;
    }
    n = std::min(n, series[i]->size());
  }
  for (int i = 0; i < 3; ++i) {
    const std::string name = std::string("surface/") + surface_names[i];
    std::vector<hsize_t> dims;
    if (!salvage(name, "its values are NaN", [&] { *surface[i] = read_doubles(f, name, 2, dims, path); })) {
      surface_lost[i] = true;
      continue;
    }
    if (dims[1] != nx)
      throw IoError("'" + path + "': dataset '" + name + "' has " + std::to_string(dims[1]) +
                    " columns, expected nx = " + std::to_string(nx));
    n = std::min(n, static_cast<std::size_t>(dims[0]));
  }
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < kSeries; ++i)
    if (series_lost[i])
      series[i]->assign(n, nan);
    else if (i < kSeriesRequired || !series[i]->empty())
      series[i]->resize(n);
  for (int i = 0; i < 3; ++i)
    if (surface_lost[i])
      surface[i]->assign(n * nx, nan);
    else
      surface[i]->resize(n * nx);
}

/// The snapshot times and the fields that hold them (not their values),
/// cut to the snapshots every field holds; a lost field is left out.
void read_snapshot_index(hid_t f, const std::string& path, RunFile& r, Salvage& salvage) {
  if (!link_exists(f, "snapshots/t", path)) return;
  r.snapshot_t = read_doubles_1d(f, "snapshots/t", path);
  Hid g = make(H5Gopen2(f, "snapshots", h5_default()), H5Gclose, path, "H5Gopen2 'snapshots'");
  H5G_info_t info{};
  check(H5Gget_info(g.get(), &info), path, "H5Gget_info 'snapshots'");
  for (const std::string& name : link_names(g.get(), path, "snapshots")) {
    if (name == "t") continue;
    std::vector<hsize_t> dims;
    if (!salvage("snapshots/" + name, "the field is left out of the snapshots", [&] {
          Hid d = open_dataset(g.get(), name, path);
          dims = dataset_dims(d.get(), path, "snapshots/" + name);
        }))
      continue;
    if (dims.size() != 3 || dims[1] != r.y.size() || dims[2] != r.x.size())
      throw IoError("'" + path + "': dataset 'snapshots/" + name + "' does not have shape [m x ny x nx]");
    if (dims[0] < r.snapshot_t.size()) r.snapshot_t.resize(static_cast<std::size_t>(dims[0]));
    r.snapshot_fields.push_back(name);
  }
}

/// The receivers: positions, predicted arrivals, sample times and each
/// field's samples, cut to the samples every field holds; a lost field is
/// left out.
void read_receivers(hid_t f, const std::string& path, RunFile& r, Salvage& salvage) {
  if (!link_exists(f, "receivers/positions", path)) return;
  std::vector<hsize_t> dims;
  const auto xy = read_doubles(f, "receivers/positions", 2, dims, path);
  if (dims[1] != 2)
    throw IoError("'" + path + "': dataset 'receivers/positions' does not have shape [r x 2]");
  const std::size_t nr = static_cast<std::size_t>(dims[0]);
  for (std::size_t k = 0; k < nr; ++k)
    r.receiver_positions.emplace_back(xy[2 * k], xy[2 * k + 1]);
  r.receiver_arrival_p = read_doubles_1d(f, "receivers/arrival_P", path);
  r.receiver_arrival_s = read_doubles_1d(f, "receivers/arrival_S", path);
  r.receiver_arrival_r = read_doubles_1d(f, "receivers/arrival_R", path);
  r.receiver_t = read_doubles_1d(f, "receivers/t", path);
  Hid g = make(H5Gopen2(f, "receivers", h5_default()), H5Gclose, path, "H5Gopen2 'receivers'");
  std::size_t m = r.receiver_t.size();
  for (const std::string& name : link_names(g.get(), path, "receivers")) {
    if (name == "t" || name == "positions" || name.rfind("arrival_", 0) == 0) continue;
    std::vector<hsize_t> fd;
    std::vector<double> values;
    if (!salvage("receivers/" + name, "the field is left out of the receivers",
                 [&] { values = read_doubles(f, "receivers/" + name, 2, fd, path); }))
      continue;
    if (fd[1] != nr)
      throw IoError("'" + path + "': dataset 'receivers/" + name + "' does not have shape [m x r]");
    m = std::min(m, static_cast<std::size_t>(fd[0]));
    r.receiver_fields.push_back(name);
    r.receiver_values.push_back(std::move(values));
  }
  r.receiver_t.resize(m);
  for (auto& v : r.receiver_values)
    v.resize(m * nr);
}

/// The /friction group of a friction run (none otherwise), cut to the
/// stored steps of the series.
void read_friction(hid_t f, const std::string& path, RunFile& r) {
  if (!link_exists(f, "friction/stick_edge", path)) return;
  const std::size_t n = r.t.size(), nx = r.x.size();
  r.stick_edge = read_doubles_1d(f, "friction/stick_edge", path);
  std::vector<double>* rows[2] = {&r.sigma_xy, &r.state};
  const char* names[2] = {"friction/sigma_xy", "friction/state"};
  std::size_t m = std::min(n, r.stick_edge.size());
  for (int i = 0; i < 2; ++i) {
    std::vector<hsize_t> dims;
    *rows[i] = read_doubles(f, names[i], 2, dims, path);
    if (dims[1] != nx)
      throw IoError("'" + path + "': dataset '" + names[i] + "' has " + std::to_string(dims[1]) +
                    " columns, expected nx = " + std::to_string(nx));
    m = std::min(m, static_cast<std::size_t>(dims[0]));
  }
  r.stick_edge.resize(m);
  for (auto* row : rows)
    row->resize(m * nx);
}

/// The /sliding group of a sliding run (none otherwise), with a sliding
/// friction run's stick zone ends, cut to the stored steps of the series.
void read_sliding(hid_t f, const std::string& path, RunFile& r) {
  if (!link_exists(f, "sliding/x_p", path)) return;
  std::vector<std::vector<double>*> series = {&r.slide_x_p, &r.slide_left, &r.slide_right};
  std::vector<const char*> names = {"sliding/x_p", "sliding/X_left", "sliding/X_right"};
  if (link_exists(f, "sliding/stick_left", path)) {
    series.insert(series.end(), {&r.slide_stick_left, &r.slide_stick_right});
    names.insert(names.end(), {"sliding/stick_left", "sliding/stick_right"});
  }
  std::size_t m = r.t.size();
  for (std::size_t i = 0; i < series.size(); ++i) {
    *series[i] = read_doubles_1d(f, names[i], path);
    m = std::min(m, series[i]->size());
  }
  for (auto* s : series)
    s->resize(m);
}

} // namespace

RunFile read_run_file(const std::string& path) {
  H5Scope scope;
  Hid file = open_run(path);
  const hid_t f = file.get();
  RunFile r;
  Salvage salvage(r);
  read_root(f, path, r);
  read_summary(f, path, r);
  // Without the root, the grid or series/t nothing is usable: their errors
  // refuse the file whatever its complete flag.
  r.x = read_doubles_1d(f, "grid/x", path);
  r.y = read_doubles_1d(f, "grid/y", path);
  r.nx = static_cast<int>(r.x.size());
  read_rows(f, path, r, salvage);
  if (!salvage("snapshots", "no snapshots are read", [&] { read_snapshot_index(f, path, r, salvage); })) {
    r.snapshot_t.clear();
    r.snapshot_fields.clear();
  }
  if (!salvage("friction", "no friction rows are read", [&] { read_friction(f, path, r); })) {
    r.stick_edge.clear();
    r.sigma_xy.clear();
    r.state.clear();
  }
  if (!salvage("sliding", "the contact's ends are not read", [&] { read_sliding(f, path, r); })) {
    r.slide_x_p.clear();
    r.slide_left.clear();
    r.slide_right.clear();
    r.slide_stick_left.clear();
    r.slide_stick_right.clear();
  }
  if (!salvage("receivers", "no receivers are read", [&] { read_receivers(f, path, r, salvage); })) {
    r.receiver_positions.clear();
    r.receiver_arrival_p.clear();
    r.receiver_arrival_s.clear();
    r.receiver_arrival_r.clear();
    r.receiver_t.clear();
    r.receiver_fields.clear();
    r.receiver_values.clear();
  }
  return r;
}

std::vector<float> RunFile::read_snapshot(const std::string& path, const std::string& field,
                                          int index) const {
  H5Scope scope;
  if (std::find(snapshot_fields.begin(), snapshot_fields.end(), field) == snapshot_fields.end())
    throw IoError("'" + path + "': no snapshot field '" + field + "'");
  if (index < 0 || static_cast<std::size_t>(index) >= snapshot_t.size())
    throw IoError("'" + path + "': snapshot index " + std::to_string(index) + " out of range [0, " +
                  std::to_string(snapshot_t.size()) + ")");
  Hid file = open_run(path);
  const std::string name = "snapshots/" + field;
  Hid d = open_dataset(file.get(), name, path);
  const auto dims = dataset_dims(d.get(), path, name);
  // The file may have been replaced since it was read (a replay): refuse
  // another grid rather than hand back data of the wrong shape.
  if (dims.size() == 3 && (dims[1] != y.size() || dims[2] != x.size()))
    throw IoError("'" + path + "': dataset '" + name + "' has shape " + std::to_string(dims[1]) + " x " +
                  std::to_string(dims[2]) + ", expected " + std::to_string(y.size()) + " x " +
                  std::to_string(x.size()) + " (was the file replaced?)");
  if (dims.size() != 3 || dims[0] <= static_cast<hsize_t>(index))
    throw IoError("'" + path + "': dataset '" + name + "' has no snapshot " + std::to_string(index));
  Hid fspace = make(H5Dget_space(d.get()), H5Sclose, path, "H5Dget_space '" + name + "'");
  const hsize_t start[3] = {static_cast<hsize_t>(index), 0, 0};
  const hsize_t count[3] = {1, dims[1], dims[2]};
  check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), path,
        "H5Sselect_hyperslab '" + name + "'");
  Hid mspace = make(H5Screate_simple(3, count, nullptr), H5Sclose, path, "H5Screate_simple '" + name + "'");
  std::vector<float> out(static_cast<std::size_t>(dims[1] * dims[2]));
  if (!out.empty())
    check(H5Dread(d.get(), native_float(), mspace.get(), fspace.get(), h5_default(), out.data()), path,
          "H5Dread '" + name + "'");
  return out;
}

} // namespace indentlab
