/// @file output.cpp
/// HDF5 run file and XDMF sidecar (see output.hpp for the layout).
///
/// Uses the HDF5 C API only. Every call is checked; failures become IoError
/// naming the file and what failed, with the cause condensed from the
/// innermost entry of HDF5's error stack into one line (its minor message
/// and the errno text, e.g. "write failed: No space left on device").
/// HDF5's automatic error printing is switched off for the duration of each
/// public entry point and restored afterwards, so other users of HDF5 in the
/// process (VTK readers) keep their own setting.
///
/// Faults of the machine (docs/reliability.md): HDF5 1.10 cannot close a file
/// whose writes failed: H5Fclose frees the file but leaves its identifier
/// registered, and the library's exit handler then closes it again (the
/// disk-full segfault of issue 10). So a writer whose HDF5 call failed is
/// "parked": its identifiers are dropped without being closed, its file
/// descriptor is pointed at /dev/null (the space is released, nothing more
/// reaches the file), and the library's exit handler is disabled
/// (H5dont_atexit, before the library starts) so that nothing touches the
/// dropped identifiers again. The file on disk keeps its last flushed state.
///
/// A full file system is caught before HDF5 writes: the writer keeps disk
/// space allocated beyond the end of the file (fallocate with
/// FALLOC_FL_KEEP_SIZE, freed by the truncation at close) for everything it
/// has appended since the last flush plus a slack for metadata. When that
/// reserve cannot be grown, append_* throws IoError before touching HDF5, and
/// the file is then flushed and closed into the reserve: a consistent,
/// readable partial file with complete = 0. Where fallocate is not supported
/// the writer still never crashes, but the partial file may be unreadable.
///
/// Memory is treated the same way (docs/reliability.md). HDF5 1.10 does not
/// survive an allocation failure inside it (seen: a half-written flush that
/// leaves the file unreadable, a heap corrupted a few calls later). So HDF5
/// is never asked to work without memory: before each call into it, the
/// writer maps (and unmaps at once) enough fresh address space for what the
/// call may allocate, headroom() bytes; when that fails it throws
/// std::bad_alloc before touching HDF5. The caller then frees the writer's
/// memory reserve (a mapping held from the start, release_memory_reserve())
/// and closes the file with it: a readable file with complete = 0. The
/// metadata cache does not evict (it writes metadata only when the file is
/// flushed), and snapshot chunks bypass the chunk cache (each snapshot is
/// written whole by its own H5Dwrite), so between two flushes the file on
/// disk is the last flushed one plus data no flushed metadata points to: a
/// writer parked after a failure leaves a readable file.
///
/// A kill (SIGKILL) can come inside a flush, where the plain writer left a
/// mix of old and new metadata (an object header pointing past the
/// superblock's end of file: 2 of 160 kills of a soak, and most kills inside
/// a flush at the killwrite shim's points, test_kill_points). So the file
/// uses the 1.10 format (checksummed metadata) and goes into SWMR write mode
/// at its first flush (H5Fstart_swmr_write): metadata is then written
/// without the accumulator and in dependency order (a chunk index before
/// the object header whose extent covers it), which keeps the file on disk
/// readable at every write. Objects created in SWMR mode are not covered by
/// that order (measured: a group's link reached the file before the new
/// dataset's header), so every object is created before the first flush:
/// RunRecorder declares the snapshot fields, and the /summary group is
/// created empty with the file; finish() only adds attributes to it (a kill
/// inside that last flush can leave them half written in a file with
/// complete = 0, whose data stay readable; read_run_file then drops the
/// summary). A kill that tears one metadata write between two of its pages
/// leaves a block whose checksum fails: in a file with complete = 0,
/// read_run_file then reads everything but the object that block describes
/// and names that object in RunFile::lost. A file in SWMR mode carries "open for SWMR write" in its
/// superblock until it is closed: read_run_file opens such a file as an
/// SWMR reader when a plain open is refused (h5py: swmr=True), and a file
/// killed before its first flush (marked "open for write") read-only with
/// the status flags ignored (h5clear -s clears them for other readers).

#include "indentlab/output.hpp"

#include "indentlab/error.hpp"
#include "indentlab/files.hpp"
#include "indentlab/xml.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <utility>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

// <hdf5.h> macros (H5P_DEFAULT, H5S_ALL, H5S_UNLIMITED, H5T_NATIVE_*) expand
// to C casts; they are only used inside the pragma region below, wrapped in
// small functions, so the rest of the file compiles with -Wold-style-cast.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <hdf5.h>

namespace indentlab {
namespace {
hid_t h5_default() {
  return H5P_DEFAULT;
}
hid_t h5e_default() {
  return H5E_DEFAULT;
}
hid_t h5_all() {
  return H5S_ALL;
}
hsize_t h5_unlimited() {
  return H5S_UNLIMITED;
}
hid_t native_double() {
  return H5T_NATIVE_DOUBLE;
}
hid_t native_float() {
  return H5T_NATIVE_FLOAT;
}
hid_t native_int() {
  return H5T_NATIVE_INT;
}
hid_t native_int64() {
  return H5T_NATIVE_INT64;
}
hid_t ieee_f64() {
  return H5T_IEEE_F64LE;
}
hid_t ieee_f32() {
  return H5T_IEEE_F32LE;
}
hid_t std_i32() {
  return H5T_STD_I32LE;
}
hid_t std_i64() {
  return H5T_STD_I64LE;
}
hid_t c_s1() {
  return H5T_C_S1;
}
hid_t group_create_class() {
  return H5P_GROUP_CREATE;
}
hid_t dataset_create_class() {
  return H5P_DATASET_CREATE;
}
hid_t file_access_class() {
  return H5P_FILE_ACCESS;
}
hid_t dataset_access_class() {
  return H5P_DATASET_ACCESS;
}
unsigned acc_swmr_read() {
  return H5F_ACC_RDONLY | H5F_ACC_SWMR_READ;
}
/// Runs before main, so before any HDF5 call starts the library (see the
/// file comment): without the exit handler, identifiers dropped after a
/// failed write are never closed again.
const bool g_no_exit_handler = [] { return H5dont_atexit() >= 0; }();
htri_t is_hdf5_file(const char* name) {
#if H5_VERSION_GE(1, 12, 0)
  return H5Fis_accessible(name, H5P_DEFAULT);
#else
  return H5Fis_hdf5(name);
#endif
}
} // namespace
} // namespace indentlab
#pragma GCC diagnostic pop

namespace indentlab {
namespace {

// ---------------------------------------------------------------------------
// Plumbing: serialisation, error silencing, error text, RAII handles.

/// All HDF5 work in this module is serialised (the library may be built
/// without thread safety; H5Eset_auto2 is global in that case).
std::recursive_mutex& h5_mutex() {
  static std::recursive_mutex m;
  return m;
}

/// Locks the module mutex and turns off HDF5's automatic error printing
/// for the current thread, restoring the previous handler on exit.
class H5Scope {
public:
  H5Scope() : lock_(h5_mutex()) {
    if (H5Eget_auto2(h5e_default(), &func_, &data_) < 0) {
      func_ = nullptr;
      data_ = nullptr;
    }
    H5Eset_auto2(h5e_default(), nullptr, nullptr);
  }
  ~H5Scope() { H5Eset_auto2(h5e_default(), func_, data_); }
  H5Scope(const H5Scope&) = delete;
  H5Scope& operator=(const H5Scope&) = delete;

private:
  std::lock_guard<std::recursive_mutex> lock_;
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// The innermost entry of an HDF5 error stack: its minor message and its
/// description (which, for the POSIX drivers, holds "errno = N").
struct H5Cause {
  std::string minor, desc;
};

herr_t innermost_error(unsigned n, const H5E_error2_t* err, void* client) {
  if (n != 0 || err == nullptr) return 0;
  auto* c = static_cast<H5Cause*>(client);
  char buf[256] = {};
  if (H5Eget_msg(err->min_num, nullptr, buf, sizeof buf) > 0) c->minor = buf;
  if (err->desc != nullptr) c->desc = err->desc;
  return 0;
}

/// The cause on the current HDF5 error stack in one line (then cleared):
/// "<minor message>: <strerror(errno)>" when the description carries an
/// errno, else the description's first line, else the minor message.
std::string h5_detail() {
  H5Cause c;
  H5Ewalk2(h5e_default(), H5E_WALK_UPWARD, innermost_error, &c);
  H5Eclear2(h5e_default());
  std::string out;
  const auto pos = c.desc.find("errno = ");
  int err = 0;
  if (pos != std::string::npos) {
    const char* first = c.desc.data() + pos + 8;
    std::from_chars(first, c.desc.data() + c.desc.size(), err);
  }
  if (err > 0) {
    std::string minor = c.minor.empty() ? std::string("I/O failed") : c.minor;
    if (!minor.empty()) minor[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(minor[0])));
    out = minor + ": " + std::strerror(err);
  } else if (!c.desc.empty()) {
    out = c.desc.substr(0, c.desc.find('\n'));
  } else {
    out = c.minor;
  }
  for (char& ch : out)
    if (ch == '\n' || ch == '\r') ch = ' ';
  return out;
}

/// A failed HDF5 call (not one of this module's own checks of a shape or a
/// type): `call` is "<what> failed (<cause>)", without the path.
class H5CallError : public IoError {
public:
  H5CallError(const std::string& path, std::string call)
      : IoError("HDF5 error on '" + path + "': " + call), call_(std::move(call)) {}
  const std::string& call() const { return call_; }

private:
  std::string call_;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  const std::string detail = h5_detail();
  throw H5CallError(path, what + " failed" + (detail.empty() ? std::string() : " (" + detail + ")"));
}

void check(herr_t status, const std::string& path, const std::string& what) {
  if (status < 0) fail(path, what);
}

/// Owning HDF5 identifier.
class Hid {
public:
  using Closer = herr_t (*)(hid_t);
  Hid() = default;
  Hid(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Hid() { reset(); }
  Hid(Hid&& o) noexcept : id_(std::exchange(o.id_, -1)), closer_(o.closer_) {}
  Hid& operator=(Hid&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, -1);
      closer_ = o.closer_;
    }
    return *this;
  }
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Forgets the identifier without closing it (a parked writer, see above).
  void drop() { id_ = -1; }
  /// Closes; returns the closer's status (0 if nothing was open).
  herr_t reset() {
    herr_t status = 0;
    if (id_ >= 0 && closer_ != nullptr) status = closer_(id_);
    id_ = -1;
    return status;
  }

private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

Hid make(hid_t id, Hid::Closer closer, const std::string& path, const std::string& what) {
  if (id < 0) fail(path, what);
  return Hid(id, closer);
}

// p_dot: the punch's velocity over the last step; t_P: the time the load
// refers to (the SBP closure's nodal reaction is the force of the step
// ending at t, i.e. at t - dt: docs/impact.md).
constexpr int kSeries = 7;
constexpr const char* series_names[kSeries] = {"t", "X", "X_subgrid", "P", "p", "p_dot", "t_P"};
constexpr int kSeriesRequired = 5; // files written before p_dot and t_P existed lack them
constexpr const char* surface_names[3] = {"sigma_yy", "v", "u"};

// ---------------------------------------------------------------------------
// Writing helpers.

/// Fixed-length UTF-8 string type of exactly `size` bytes (null padded).
Hid string_type(std::size_t size, const std::string& path) {
  Hid type = make(H5Tcopy(c_s1()), H5Tclose, path, "H5Tcopy(string type)");
  check(H5Tset_size(type.get(), std::max<std::size_t>(size, 1)), path, "H5Tset_size");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), path, "H5Tset_strpad");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), path, "H5Tset_cset");
  return type;
}

Hid scalar_space(const std::string& path) {
  return make(H5Screate(H5S_SCALAR), H5Sclose, path, "H5Screate(scalar)");
}

/// Writes (creating or overwriting) a scalar attribute.
void write_attr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, const void* value,
                const std::string& path) {
  const std::string what = "attribute '" + name + "'";
  const htri_t exists = H5Aexists(obj, name.c_str());
  if (exists < 0) fail(path, "H5Aexists " + what);
  if (exists > 0) check(H5Adelete(obj, name.c_str()), path, "H5Adelete " + what);
  Hid space = scalar_space(path);
  Hid attr = make(H5Acreate2(obj, name.c_str(), file_type, space.get(), h5_default(), h5_default()), H5Aclose,
                  path, "H5Acreate2 " + what);
  check(H5Awrite(attr.get(), mem_type, value), path, "H5Awrite " + what);
  check(attr.reset(), path, "H5Aclose " + what);
}

void write_attr_double(hid_t obj, const std::string& name, double v, const std::string& path) {
  write_attr(obj, name, ieee_f64(), native_double(), &v, path);
}
void write_attr_int(hid_t obj, const std::string& name, int v, const std::string& path) {
  write_attr(obj, name, std_i32(), native_int(), &v, path);
}
void write_attr_int64(hid_t obj, const std::string& name, long v, const std::string& path) {
  const std::int64_t v64 = v;
  write_attr(obj, name, std_i64(), native_int64(), &v64, path);
}
/// Overwrites an existing scalar attribute of the same type in place: no
/// space is allocated, so a full file system cannot fail it half-way.
void update_attr(hid_t obj, const std::string& name, hid_t mem_type, const void* value,
                 const std::string& path) {
  const std::string what = "attribute '" + name + "'";
  Hid attr = make(H5Aopen(obj, name.c_str(), h5_default()), H5Aclose, path, "H5Aopen " + what);
  check(H5Awrite(attr.get(), mem_type, value), path, "H5Awrite " + what);
  check(attr.reset(), path, "H5Aclose " + what);
}

void write_attr_string(hid_t obj, const std::string& name, const std::string& v, const std::string& path) {
  Hid type = string_type(v.size(), path);
  std::string buf = v;
  if (buf.empty()) buf.push_back('\0');
  write_attr(obj, name, type.get(), type.get(), buf.data(), path);
}

/// Scalar fixed-length string dataset.
void write_string_dataset(hid_t loc, const std::string& name, const std::string& v, const std::string& path) {
  const std::string what = "dataset '" + name + "'";
  Hid type = string_type(v.size(), path);
  Hid space = scalar_space(path);
  Hid dset =
      make(H5Dcreate2(loc, name.c_str(), type.get(), space.get(), h5_default(), h5_default(), h5_default()),
           H5Dclose, path, "H5Dcreate2 " + what);
  std::string buf = v;
  if (buf.empty()) buf.push_back('\0');
  check(H5Dwrite(dset.get(), type.get(), h5_all(), h5_all(), h5_default(), buf.data()), path,
        "H5Dwrite " + what);
}

/// Fixed-size 1-D float64 dataset.
void write_vector(hid_t loc, const std::string& name, const std::vector<double>& v, const std::string& path) {
  const std::string what = "dataset '" + name + "'";
  const hsize_t dims[1] = {v.size()};
  Hid space = make(H5Screate_simple(1, dims, nullptr), H5Sclose, path, "H5Screate_simple " + what);
  Hid dset =
      make(H5Dcreate2(loc, name.c_str(), ieee_f64(), space.get(), h5_default(), h5_default(), h5_default()),
           H5Dclose, path, "H5Dcreate2 " + what);
  if (!v.empty())
    check(H5Dwrite(dset.get(), native_double(), h5_all(), h5_all(), h5_default(), v.data()), path,
          "H5Dwrite " + what);
}

Hid make_group(hid_t loc, const std::string& name, const std::string& path, bool track_order) {
  Hid gcpl = make(H5Pcreate(group_create_class()), H5Pclose, path, "H5Pcreate(group)");
  if (track_order)
    check(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED), path,
          "H5Pset_link_creation_order");
  return make(H5Gcreate2(loc, name.c_str(), h5_default(), gcpl.get(), h5_default()), H5Gclose, path,
              "H5Gcreate2 group '" + name + "'");
}

/// Extendible dataset: first dimension unlimited (initially 0), the others
/// given by `row` (may be empty for 1-D). Chunk: `chunk_rows` x row.
/// cache_chunks = false: no chunk cache, each H5Dwrite writes (and
/// compresses) its chunks before it returns.
Hid make_extendible(hid_t loc, const std::string& name, hid_t file_type, const std::vector<hsize_t>& row,
                    hsize_t chunk_rows, bool deflate, const std::string& path, bool cache_chunks = true) {
  const std::string what = "dataset '" + name + "'";
  std::vector<hsize_t> dims{0}, maxdims{h5_unlimited()}, chunk{std::max<hsize_t>(chunk_rows, 1)};
  for (hsize_t d : row) {
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(std::max<hsize_t>(d, 1));
  }
  const int rank = static_cast<int>(dims.size());
  Hid space =
      make(H5Screate_simple(rank, dims.data(), maxdims.data()), H5Sclose, path, "H5Screate_simple " + what);
  Hid dcpl = make(H5Pcreate(dataset_create_class()), H5Pclose, path, "H5Pcreate(dataset)");
  check(H5Pset_chunk(dcpl.get(), rank, chunk.data()), path, "H5Pset_chunk " + what);
  if (deflate) {
    // Shuffle (bytes of equal significance together) before deflate at
    // level 1: for the float snapshots 20 % smaller and 30 % less CPU than
    // deflate alone (docs/performance.md, "The cost of the output").
    check(H5Pset_shuffle(dcpl.get()), path, "H5Pset_shuffle " + what);
    check(H5Pset_deflate(dcpl.get(), 1), path, "H5Pset_deflate " + what);
  }
  Hid dapl = make(H5Pcreate(dataset_access_class()), H5Pclose, path, "H5Pcreate(dataset access)");
  if (!cache_chunks) check(H5Pset_chunk_cache(dapl.get(), 1, 0, 1.0), path, "H5Pset_chunk_cache " + what);
  return make(H5Dcreate2(loc, name.c_str(), file_type, space.get(), h5_default(), dcpl.get(), dapl.get()),
              H5Dclose, path, "H5Dcreate2 " + what);
}

/// Appends one row (row_size values of mem_type) at index `rows` of an
/// extendible dataset of rank `rank` (row dims = `row`).
void append_row(hid_t dset, const std::vector<hsize_t>& row, hsize_t rows, hid_t mem_type, const void* data,
                const std::string& path, const std::string& name) {
  const std::string what = "dataset '" + name + "'";
  std::vector<hsize_t> ext{rows + 1}, start{rows}, count{1};
  for (hsize_t d : row) {
    ext.push_back(d);
    start.push_back(0);
    count.push_back(d);
  }
  const int rank = static_cast<int>(ext.size());
  check(H5Dset_extent(dset, ext.data()), path, "H5Dset_extent " + what);
  Hid fspace = make(H5Dget_space(dset), H5Sclose, path, "H5Dget_space " + what);
  check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), path,
        "H5Sselect_hyperslab " + what);
  Hid mspace =
      make(H5Screate_simple(rank, count.data(), nullptr), H5Sclose, path, "H5Screate_simple " + what);
  check(H5Dwrite(dset, mem_type, mspace.get(), fspace.get(), h5_default(), data), path, "H5Dwrite " + what);
}

/// Appends one row, already filtered (all of the dataset's filters applied),
/// as the chunk at index `rows` (the chunk holds exactly one row).
void append_chunk(hid_t dset, const std::vector<hsize_t>& row, hsize_t rows,
                  const std::vector<unsigned char>& bytes, const std::string& path, const std::string& name) {
  const std::string what = "dataset '" + name + "'";
  std::vector<hsize_t> ext{rows + 1}, offset{rows};
  for (hsize_t d : row) {
    ext.push_back(d);
    offset.push_back(0);
  }
  check(H5Dset_extent(dset, ext.data()), path, "H5Dset_extent " + what);
  check(H5Dwrite_chunk(dset, h5_default(), 0, offset.data(), bytes.size(), bytes.data()), path,
        "H5Dwrite_chunk " + what);
}

bool deflate_available() {
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0 || H5Zfilter_avail(H5Z_FILTER_SHUFFLE) <= 0) return false;
  unsigned config = 0;
  if (H5Zget_filter_info(H5Z_FILTER_DEFLATE, &config) < 0) return false;
  return (config & H5Z_FILTER_CONFIG_ENCODE_ENABLED) != 0;
}

// ---------------------------------------------------------------------------
// XDMF sidecar.

/// Shortest text that reads back as exactly v ("0.1", not "0.10000000000000001").
std::string num(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

/// True if v is uniformly spaced (relative tolerance 1e-9 of the spacing).
bool uniform(const std::vector<double>& v) {
  if (v.size() < 3) return true;
  const double h = v[1] - v[0];
  for (std::size_t i = 2; i < v.size(); ++i)
    if (std::abs((v[i] - v[i - 1]) - h) > 1e-9 * std::abs(h)) return false;
  return true;
}

std::string xdmf_path_for(const std::string& h5_path) {
  const std::string ext = ".h5";
  if (h5_path.size() > ext.size() && h5_path.compare(h5_path.size() - ext.size(), ext.size(), ext) == 0)
    return h5_path.substr(0, h5_path.size() - ext.size()) + ".xdmf";
  return h5_path + ".xdmf";
}

void write_xdmf(const std::string& h5_path, const std::vector<double>& x, const std::vector<double>& y,
                const std::vector<double>& times, const std::vector<std::string>& fields) {
  const std::string xdmf = xdmf_path_for(h5_path);
  const std::string base = xml_escape(std::filesystem::path(h5_path).filename().string());
  const std::size_t nx = x.size(), ny = y.size(), m = times.size();
  const std::string dims2 = std::to_string(ny) + " " + std::to_string(nx);
  const bool corect = uniform(x) && uniform(y);
  const double dx = nx > 1 ? x[1] - x[0] : 1.0, dy = ny > 1 ? y[1] - y[0] : 1.0;
  const double x0 = nx > 0 ? x[0] : 0.0, y0 = ny > 0 ? y[0] : 0.0;

  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << "<?xml version=\"1.0\" ?>\n"
     << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
     << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
     << "  <Domain>\n"
     << "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < m; ++k) {
    os << "      <Grid Name=\"snapshot_" << k << "\" GridType=\"Uniform\">\n"
       << "        <Time Value=\"" << num(times[k]) << "\"/>\n";
    if (corect) {
      // A 3-D mesh one node thick, so that ParaView puts x along X and the
      // depth y along Y (a 2DCoRectMesh lands in the Y-Z plane); z, y, x order.
      os << "        <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"1 " << dims2 << "\"/>\n"
         << "        <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
         << "          <DataItem Name=\"Origin\" Dimensions=\"3\" NumberType=\"Float\" "
            "Precision=\"8\" Format=\"XML\">0 "
         << num(y0) << " " << num(x0) << "</DataItem>\n"
         << "          <DataItem Name=\"Spacing\" Dimensions=\"3\" NumberType=\"Float\" "
            "Precision=\"8\" Format=\"XML\">1 "
         << num(dy) << " " << num(dx) << "</DataItem>\n"
         << "        </Geometry>\n";
    } else {
      os << "        <Topology TopologyType=\"2DRectMesh\" Dimensions=\"" << dims2 << "\"/>\n"
         << "        <Geometry GeometryType=\"VXVY\">\n"
         << "          <DataItem Dimensions=\"" << nx
         << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << base << ":/grid/x</DataItem>\n"
         << "          <DataItem Dimensions=\"" << ny
         << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << base << ":/grid/y</DataItem>\n"
         << "        </Geometry>\n";
    }
    for (const std::string& f : fields) {
      const std::string name = xml_escape(f);
      os << "        <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\">\n"
         << "          <DataItem ItemType=\"HyperSlab\" Dimensions=\"1 " << dims2
         << "\" Type=\"HyperSlab\">\n"
         << "            <DataItem Dimensions=\"3 3\" Format=\"XML\">" << k << " 0 0  1 1 1  1 " << dims2
         << "</DataItem>\n"
         << "            <DataItem Dimensions=\"" << m << " " << dims2
         << "\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">" << base << ":/snapshots/" << name
         << "</DataItem>\n"
         << "          </DataItem>\n"
         << "        </Attribute>\n";
    }
    os << "      </Grid>\n";
  }
  os << "    </Grid>\n"
     << "  </Domain>\n"
     << "</Xdmf>\n";

  std::ofstream out(xdmf, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError("cannot write '" + xdmf + "': " + std::strerror(errno));
  out << os.str();
  out.close();
  if (!out) throw IoError("cannot write '" + xdmf + "': write failed");
}

// ---------------------------------------------------------------------------
// Reading helpers.

std::string read_string(hid_t obj, bool is_attr, const std::string& path, const std::string& what) {
  Hid type = is_attr ? make(H5Aget_type(obj), H5Tclose, path, "H5Aget_type " + what)
                     : make(H5Dget_type(obj), H5Tclose, path, "H5Dget_type " + what);
  if (H5Tget_class(type.get()) != H5T_STRING) throw IoError("'" + path + "': " + what + " is not a string");
  Hid space = is_attr ? make(H5Aget_space(obj), H5Sclose, path, "H5Aget_space " + what)
                      : make(H5Dget_space(obj), H5Sclose, path, "H5Dget_space " + what);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw IoError("'" + path + "': " + what + " is not a scalar string");
  // The file's own string type serves as memory type (same cset/padding).
  const htri_t vlen = H5Tis_variable_str(type.get());
  if (vlen < 0) fail(path, "H5Tis_variable_str " + what);
  if (vlen > 0) {
    char* buf = nullptr;
    const herr_t st = is_attr ? H5Aread(obj, type.get(), &buf)
                              : H5Dread(obj, type.get(), h5_all(), h5_all(), h5_default(), &buf);
    check(st, path, "reading " + what);
    std::string s = buf != nullptr ? std::string(buf) : std::string();
    H5free_memory(buf);
    return s;
  }
  const std::size_t size = H5Tget_size(type.get());
  if (size == 0) fail(path, "H5Tget_size " + what);
  std::string s(size, '\0');
  const herr_t st = is_attr ? H5Aread(obj, type.get(), s.data())
                            : H5Dread(obj, type.get(), h5_all(), h5_all(), h5_default(), s.data());
  check(st, path, "reading " + what);
  const auto end = s.find('\0');
  if (end != std::string::npos) s.resize(end);
  if (H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD) {
    const auto last = s.find_last_not_of(' ');
    s.resize(last == std::string::npos ? 0 : last + 1);
  }
  return s;
}

bool has_attr(hid_t obj, const std::string& name, const std::string& path) {
  const htri_t e = H5Aexists(obj, name.c_str());
  if (e < 0) fail(path, "H5Aexists '" + name + "'");
  return e > 0;
}

Hid open_attr(hid_t obj, const std::string& name, const std::string& path) {
  return make(H5Aopen(obj, name.c_str(), h5_default()), H5Aclose, path, "H5Aopen attribute '" + name + "'");
}

std::string read_attr_string(hid_t obj, const std::string& name, const std::string& path) {
  Hid a = open_attr(obj, name, path);
  return read_string(a.get(), true, path, "attribute '" + name + "'");
}

template <class T>
T read_attr_number(hid_t obj, const std::string& name, hid_t mem_type, const std::string& path) {
  Hid a = open_attr(obj, name, path);
  Hid space = make(H5Aget_space(a.get()), H5Sclose, path, "H5Aget_space '" + name + "'");
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw IoError("'" + path + "': attribute '" + name + "' is not a scalar");
  T v{};
  check(H5Aread(a.get(), mem_type, &v), path, "H5Aread attribute '" + name + "'");
  return v;
}

bool link_exists(hid_t loc, const std::string& name, const std::string& path) {
  // Check each component so that "a/b" does not fail when "a" is missing.
  std::string prefix;
  std::size_t pos = 0;
  while (true) {
    const std::size_t next = name.find('/', pos);
    prefix = name.substr(0, next);
    const htri_t e = H5Lexists(loc, prefix.c_str(), h5_default());
    if (e < 0) fail(path, "H5Lexists '" + prefix + "'");
    if (e == 0) return false;
    if (next == std::string::npos) return true;
    pos = next + 1;
  }
}

Hid open_dataset(hid_t loc, const std::string& name, const std::string& path) {
  return make(H5Dopen2(loc, name.c_str(), h5_default()), H5Dclose, path, "H5Dopen2 dataset '" + name + "'");
}

std::vector<hsize_t> dataset_dims(hid_t dset, const std::string& path, const std::string& name) {
  Hid space = make(H5Dget_space(dset), H5Sclose, path, "H5Dget_space '" + name + "'");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(path, "H5Sget_simple_extent_ndims '" + name + "'");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) < 0)
    fail(path, "H5Sget_simple_extent_dims '" + name + "'");
  return dims;
}

/// Reads a float64 dataset of the given rank (whole) into a vector.
std::vector<double> read_doubles(hid_t file, const std::string& name, std::size_t rank,
                                 std::vector<hsize_t>& dims, const std::string& path) {
  Hid d = open_dataset(file, name, path);
  dims = dataset_dims(d.get(), path, name);
  if (dims.size() != rank)
    throw IoError("'" + path + "': dataset '" + name + "' has rank " + std::to_string(dims.size()) +
                  ", expected " + std::to_string(rank));
  std::size_t n = 1;
  for (hsize_t v : dims)
    n *= static_cast<std::size_t>(v);
  std::vector<double> out(n);
  if (n > 0)
    check(H5Dread(d.get(), native_double(), h5_all(), h5_all(), h5_default(), out.data()), path,
          "H5Dread '" + name + "'");
  return out;
}

std::vector<double> read_doubles_1d(hid_t file, const std::string& name, const std::string& path) {
  std::vector<hsize_t> dims;
  return read_doubles(file, name, 1, dims, path);
}

herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* client) {
  static_cast<std::vector<std::string>*>(client)->emplace_back(name);
  return 0;
}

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

} // namespace

// ===========================================================================
// Snapshots compressed away from the writer

CompressedSnapshot compress_snapshot(double t, std::vector<std::string> names,
                                     std::vector<std::vector<float>> values) {
  CompressedSnapshot out;
  out.t = t;
  out.names = std::move(names);
  out.values = std::move(values);
  out.chunks.reserve(out.values.size());
  std::vector<unsigned char> shuffled;
  for (const auto& v : out.values) {
    // HDF5's shuffle filter (H5Zshuffle.c) for 4-byte elements: byte j of
    // element i goes to j * n + i.
    const std::size_t n = v.size();
    shuffled.resize(4 * n);
    const auto* src = reinterpret_cast<const unsigned char*>(v.data());
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < 4; ++j)
        shuffled[j * n + i] = src[4 * i + j];
    // HDF5's deflate filter (H5Zdeflate.c): compress2 at the dataset's level.
    uLongf size = compressBound(static_cast<uLong>(shuffled.size()));
    std::vector<unsigned char> chunk(size);
    const int status =
        compress2(chunk.data(), &size, shuffled.data(), static_cast<uLong>(shuffled.size()), 1);
    if (status == Z_MEM_ERROR) throw std::bad_alloc();
    if (status != Z_OK) throw IoError("compressing a snapshot: zlib error " + std::to_string(status));
    chunk.resize(size);
    chunk.shrink_to_fit();
    out.chunks.push_back(std::move(chunk));
  }
  return out;
}

// ===========================================================================
// RunWriter

struct RunWriter::Impl {
  std::string path, partial;
  std::vector<double> x, y;
  hsize_t nx = 0, ny = 0;
  bool deflate = false;
  bool created = false; ///< the partial file exists on disk
  bool closed = false;  ///< finish() ran (successfully or not)
  bool broken = false;  ///< an HDF5 call failed: parked, nothing touches the file again
  bool swmr = false;    ///< in SWMR write mode (from the first flush on, see the file comment)
  std::string broken_message;
  int fd = -1; ///< the sec2 driver's descriptor of the partial file (for park())
  // Disk reserve (see the file comment); offsets in bytes.
  bool reserve_supported = true;
  std::uint64_t reserved_end = 0; ///< space is allocated up to here
  std::uint64_t known_size = 0;   ///< file size at the last fstat
  std::uint64_t since_fstat = 0;  ///< bytes appended since then
  std::uint64_t since_flush = 0;  ///< bytes appended since the last flush
  long steps_done = 0;
  hsize_t n_steps = 0, n_snaps = 0;
  /// Address space held back for closing the file after an allocation
  /// failure (release_memory_reserve): a mapping never touched, so it costs
  /// no resident memory. Sized in create() from the largest chunk.
  void* memory_reserve = nullptr;
  std::size_t memory_reserve_bytes = 0;
  bool memory_released = false;
  std::size_t largest_chunk = 0;  ///< bytes of the largest chunk but a snapshot's
  std::size_t snapshot_chunk = 0; ///< bytes of one snapshot chunk (one field, ny x nx floats)

  ~Impl() { release_memory(); }
  void release_memory() noexcept {
    if (memory_reserve != nullptr) ::munmap(memory_reserve, memory_reserve_bytes);
    memory_reserve = nullptr;
    memory_released = true;
  }
  /// Free address space an HDF5 call may need: the call's own chunk buffers
  /// (`chunks` of the largest size: the chunk itself and the deflate output)
  /// plus 4 MiB for HDF5's small allocations and the C++ run time.
  std::size_t headroom(std::size_t chunks, std::size_t chunk) const { return (4u << 20) + chunks * chunk; }
  std::size_t headroom(std::size_t chunks) const { return headroom(chunks, largest_chunk); }
  /// Throws std::bad_alloc, before HDF5 is called, when `bytes` of address
  /// space cannot be had now (see the file comment). Nothing is checked once
  /// the reserve has been released: the file is being closed with it.
  void require_memory(std::size_t bytes) const {
    if (memory_released) return;
    void* probe = ::mmap(nullptr, bytes, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (probe == MAP_FAILED) throw std::bad_alloc();
    ::munmap(probe, bytes);
  }

  // Declared after `file` so that they are destroyed (closed) before it.
  Hid file;
  Hid series[kSeries]; ///< t, X, X_subgrid, P, p, p_dot, t_P
  Hid surface[3];      ///< sigma_yy, v, u
  Hid snap_t;
  std::vector<std::string> field_names;
  std::vector<Hid> snap_fields;
  std::vector<double> snap_times;
  hsize_t n_receivers = 0, n_receiver_samples = 0;
  Hid receiver_t;
  std::vector<std::string> receiver_names;
  std::vector<Hid> receiver_fields;

  /// File access of the writer: metadata reaches the file only when it is
  /// flushed (see the file comment; the cache then holds the file's
  /// metadata, a few hundred bytes per chunk), and the 1.10 file format,
  /// which SWMR needs (checksummed metadata; attributes larger than 64 KiB,
  /// a big scene_json, go to dense storage). h5py and ParaView read it.
  Hid file_access() const {
    const std::string& pp = partial;
    Hid fapl = make(H5Pcreate(file_access_class()), H5Pclose, pp, "H5Pcreate(file access)");
    H5AC_cache_config_t mdc{};
    mdc.version = H5AC__CURR_CACHE_CONFIG_VERSION;
    check(H5Pget_mdc_config(fapl.get(), &mdc), pp, "H5Pget_mdc_config");
    mdc.evictions_enabled = false;
    mdc.incr_mode = H5C_incr__off;
    mdc.flash_incr_mode = H5C_flash_incr__off;
    mdc.decr_mode = H5C_decr__off;
    check(H5Pset_mdc_config(fapl.get(), &mdc), pp, "H5Pset_mdc_config");
    check(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110), pp, "H5Pset_libver_bounds");
    return fapl;
  }

  /// Creates the snapshot datasets (one per field, m x ny x nx floats,
  /// shuffled and deflated at level 1, one chunk per snapshot, no chunk cache).
  void create_snapshot_fields(const std::vector<std::string>& names) {
    Hid sn = make(H5Gopen2(file.get(), "snapshots", h5_default()), H5Gclose, partial, "H5Gopen2 'snapshots'");
    for (const auto& name : names) {
      snap_fields.push_back(
          make_extendible(sn.get(), name, ieee_f32(), {ny, nx}, 1, deflate, partial, false));
      field_names.push_back(name);
    }
  }

  void create(const std::string& scene_json, const std::vector<std::pair<std::string, double>>& flat) {
    const std::string& pp = partial;
    const hsize_t surface_rows = std::max<hsize_t>(1, 8192 / std::max<hsize_t>(nx, 1));
    largest_chunk = static_cast<std::size_t>(std::max<hsize_t>(8 * 1024, 8 * surface_rows * nx));
    snapshot_chunk = static_cast<std::size_t>(4 * nx * ny);
    memory_reserve_bytes = headroom(2);
    memory_reserve =
        ::mmap(nullptr, memory_reserve_bytes, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (memory_reserve == MAP_FAILED) {
      memory_reserve = nullptr;
      throw std::bad_alloc();
    }
    require_memory(headroom(2));
    Hid fapl = file_access();
    // The final rename would fail (or replace a device) after the whole run:
    // refuse now. A regular partial file left by an earlier run is removed
    // first, so that the new one is a new inode (HDF5 refuses to truncate a
    // file it still holds open, e.g. one parked after an error).
    check_replaceable(path);
    ::unlink(pp.c_str());
    const hid_t fid = H5Fcreate(pp.c_str(), H5F_ACC_EXCL, h5_default(), fapl.get());
    if (fid < 0) {
      const std::string detail = h5_detail();
      ::unlink(pp.c_str()); // created by this call (EXCL after the unlink above), or nothing
      throw IoError("cannot create '" + pp + "': " + (detail.empty() ? "H5Fcreate failed" : detail));
    }
    file = Hid(fid, H5Fclose);
    created = true;
    void* handle = nullptr;
    if (H5Fget_vfd_handle(fid, h5_default(), &handle) >= 0 && handle != nullptr)
      fd = *static_cast<int*>(handle);
    H5Eclear2(h5e_default());
    reserve(2 * scene_json.size() + 16 * flat.size() + 8 * (x.size() + y.size()));
    const hid_t root = file.get();

    const std::string format = "indentlab-run";
    write_attr_string(root, "format", format, pp);
    write_attr_int(root, "version", 1, pp);
    write_attr_int(root, "complete", 0, pp);
    write_attr_int64(root, "steps_done", 0, pp);
    write_attr_string(root, "scene_json", scene_json, pp);
    for (const auto& [key, value] : flat) {
      if (key.empty()) throw IoError("'" + pp + "': empty flat attribute name");
      write_attr_double(root, key, value, pp);
    }
    write_string_dataset(root, "scene_json", scene_json, pp);

    {
      Hid grid = make_group(root, "grid", pp, false);
      write_vector(grid.get(), "x", x, pp);
      write_vector(grid.get(), "y", y, pp);
    }
    Hid sg = make_group(root, "series", pp, true);
    for (int i = 0; i < kSeries; ++i)
      series[i] = make_extendible(sg.get(), series_names[i], ieee_f64(), {}, 1024, false, pp);
    Hid su = make_group(root, "surface", pp, true);
    const hsize_t rows = std::max<hsize_t>(1, 8192 / std::max<hsize_t>(nx, 1));
    for (int i = 0; i < 3; ++i)
      surface[i] = make_extendible(su.get(), surface_names[i], ieee_f64(), {nx}, rows, false, pp);
    Hid sn = make_group(root, "snapshots", pp, true);
    snap_t = make_extendible(sn.get(), "t", ieee_f64(), {}, 256, false, pp);
    // Empty until finish(): created now, before SWMR mode (see the file comment).
    make_group(root, "summary", pp, true);
    check(H5Fflush(root, H5F_SCOPE_GLOBAL), pp, "H5Fflush");
  }

  /// One snapshot: the fields' names and values (ny*nx each); chunks, when
  /// given, the values already shuffled and deflated (compress_snapshot),
  /// written as they are.
  void append_snapshot(double t, const std::vector<std::string>& names,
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
          append_row(snap_fields[k].get(), {ny, nx}, n_snaps, native_float(), values[i]->data(), partial,
                     name);
      }
      // t last: it is what marks the snapshot as complete for a reader.
      append_row(snap_t.get(), {}, n_snaps, native_double(), &t, partial, "snapshots/t");
    });
    ++n_snaps;
    snap_times.push_back(t);
  }

  /// Makes sure the disk holds `bytes` more beyond what the file needs
  /// already (plus the slack); throws IoError (not parked) when it cannot.
  void reserve(std::uint64_t bytes) {
    // slack: the metadata a flush and the close may still write (a few KiB
    // for these files, measured); headroom: grown in steps, not every call.
    constexpr std::uint64_t slack = 64u << 10, headroom = 4u << 20;
    since_fstat += bytes;
    since_flush += bytes;
    if (fd < 0 || !reserve_supported) return;
    if (known_size + since_fstat + since_flush + slack <= reserved_end) return;
    for (int attempt = 0;; ++attempt) {
      struct stat st {};
      if (::fstat(fd, &st) != 0) return;
      known_size = static_cast<std::uint64_t>(st.st_size);
      since_fstat = 0;
      const std::uint64_t minimum = since_flush + slack;
      for (const std::uint64_t need : {minimum + headroom + since_flush / 4, minimum}) {
        if (::fallocate(fd, FALLOC_FL_KEEP_SIZE, static_cast<off_t>(known_size), static_cast<off_t>(need)) ==
            0) {
          reserved_end = known_size + need;
          return;
        }
        const int err = errno;
        if (err == EOPNOTSUPP || err == ENOSYS || err == EINVAL) {
          reserve_supported = false;
          return;
        }
        if (need != minimum) continue;
        if (attempt == 0 && since_flush > bytes && file.valid()) {
          // Part of what is pending may sit in HDF5's caches, the rest is in
          // the file already: flush (into the reserve held so far) and ask
          // again for this call's bytes only.
          guarded([&] { check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), partial, "H5Fflush"); });
          since_flush = bytes;
          break;
        }
        throw IoError("cannot write '" + partial + "': " + std::strerror(err) +
                      "; the file keeps what was written before, complete = 0");
      }
    }
  }

  void require_open(const char* fn) const {
    if (broken) throw IoError(broken_message);
    if (closed || !file.valid())
      throw IoError("'" + partial + "': RunWriter::" + fn + " called after finish()");
  }

  /// After a failed HDF5 call: drops every identifier without closing it and
  /// points the file's descriptor at /dev/null (see the file comment).
  void park(const std::string& why) {
    if (!broken) broken_message = why;
    broken = true;
    closed = true;
    for (auto& h : receiver_fields)
      h.drop();
    receiver_t.drop();
    for (auto& h : snap_fields)
      h.drop();
    snap_t.drop();
    for (auto& h : surface)
      h.drop();
    for (auto& h : series)
      h.drop();
    file.drop();
    if (fd >= 0) {
      const int null = ::open("/dev/null", O_RDWR | O_CLOEXEC);
      if (null >= 0) {
        ::dup2(null, fd);
        ::close(null);
      }
      fd = -1;
    }
    H5Eclear2(h5e_default());
  }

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

  /// Closes every handle; returns false if any close failed. A failed
  /// H5Fclose leaves nothing to touch (every identifier is forgotten).
  bool close_all() {
    bool ok = true;
    for (auto& h : receiver_fields)
      ok = h.reset() >= 0 && ok;
    receiver_fields.clear();
    ok = receiver_t.reset() >= 0 && ok;
    for (auto& h : snap_fields)
      ok = h.reset() >= 0 && ok;
    snap_fields.clear();
    ok = snap_t.reset() >= 0 && ok;
    for (auto& h : surface)
      ok = h.reset() >= 0 && ok;
    for (auto& h : series)
      ok = h.reset() >= 0 && ok;
    ok = file.reset() >= 0 && ok;
    fd = -1;
    return ok;
  }

  /// After a failure behind a closed file (fsync, rename): reopens the
  /// partial file and sets complete = 0 in place, best effort, so that no
  /// file claims to be complete without its final name.
  void mark_incomplete() noexcept {
    try {
      const hid_t f = H5Fopen(partial.c_str(), H5F_ACC_RDWR, h5_default());
      if (f < 0) {
        H5Eclear2(h5e_default());
        return;
      }
      Hid h(f, H5Fclose);
      const int zero = 0;
      update_attr(h.get(), "complete", native_int(), &zero, partial);
      h.reset();
    } catch (...) {
    }
    H5Eclear2(h5e_default());
  }
};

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
  // HDF5 writes a whole chunk the first time a row lands in it; later rows
  // of that chunk are rewritten in place (no new space).
  const hsize_t surface_rows = std::max<hsize_t>(1, 8192 / std::max<hsize_t>(m.nx, 1));
  m.reserve((m.n_steps % surface_rows == 0 ? 3 * 8 * surface_rows * m.nx : 0) +
            (m.n_steps % 1024 == 0 ? kSeries * 8 * 1024 : 0) + 256);
  // HDF5 allocates when a row starts a new chunk; the rows after it are
  // copied into the cached chunk, so the check (an mmap) is made then.
  if (m.n_steps % surface_rows == 0 || m.n_steps % 1024 == 0) m.require_memory(m.headroom(2));
  m.guarded([&] {
    // Surface first and t last: a reader truncates to the shortest series.
    for (int i = 0; i < 3; ++i)
      append_row(m.surface[i].get(), {m.nx}, m.n_steps, native_double(), surf[i]->data(), m.partial,
                 std::string("surface/") + surface_names[i]);
    const double vals[kSeries] = {t, X, X_subgrid, P, p, p_dot, std::isnan(t_P) ? t : t_P};
    for (int i = kSeries - 1; i >= 0; --i)
      append_row(m.series[i].get(), {}, m.n_steps, native_double(), &vals[i], m.partial,
                 std::string("series/") + series_names[i]);
  });
  ++m.n_steps;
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

// ===========================================================================
// Reading

RunFile read_run_file(const std::string& path) {
  H5Scope scope;
  Hid file = open_run(path);
  const hid_t f = file.get();
  RunFile r;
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
  // In a file with complete = 0, an object whose HDF5 call fails (a kill
  // that tore one metadata write between two pages leaves a block whose
  // checksum fails: docs/reliability.md) is lost on its own: it is named in
  // r.lost with what it costs and the rest is read. In a complete file, or
  // for the root, the grid and series/t, the error refuses the file.
  const auto salvage = [&](const std::string& name, const std::string& cost, const auto& read) {
    try {
      read();
      return true;
    } catch (const H5CallError& e) {
      if (r.complete) throw;
      H5Eclear2(h5e_default());
      r.lost.push_back(name + ": " + e.call() + "; " + cost);
      return false;
    }
  };
  if (link_exists(f, "summary", path)) {
    // A kill inside finish()'s flush can leave the summary's attributes
    // half written in a file that is not complete: its data stay readable,
    // its summary is then dropped (a complete file's is read or an error).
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

  r.x = read_doubles_1d(f, "grid/x", path);
  r.y = read_doubles_1d(f, "grid/y", path);
  r.nx = static_cast<int>(r.x.size());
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
  // A run interrupted inside append_step may leave series one row apart.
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

  const bool snapshots_read = salvage("snapshots", "no snapshots are read", [&] {
    if (!link_exists(f, "snapshots/t", path)) return;
    r.snapshot_t = read_doubles_1d(f, "snapshots/t", path);
    Hid g = make(H5Gopen2(f, "snapshots", h5_default()), H5Gclose, path, "H5Gopen2 'snapshots'");
    std::vector<std::string> names;
    H5G_info_t info{};
    check(H5Gget_info(g.get(), &info), path, "H5Gget_info 'snapshots'");
    hsize_t idx = 0;
    herr_t st = H5Literate(g.get(), H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_link, &names);
    if (st < 0) {
      H5Eclear2(h5e_default());
      names.clear();
      idx = 0;
      st = H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, collect_link, &names);
    }
    check(st, path, "H5Literate 'snapshots'");
    for (const std::string& name : names) {
      if (name == "t") continue;
      std::vector<hsize_t> dims;
      if (!salvage("snapshots/" + name, "the field is left out of the snapshots", [&] {
            Hid d = open_dataset(g.get(), name, path);
            dims = dataset_dims(d.get(), path, "snapshots/" + name);
          }))
        continue;
      if (dims.size() != 3 || dims[1] != r.y.size() || dims[2] != nx)
        throw IoError("'" + path + "': dataset 'snapshots/" + name + "' does not have shape [m x ny x nx]");
      if (dims[0] < r.snapshot_t.size()) r.snapshot_t.resize(static_cast<std::size_t>(dims[0]));
      r.snapshot_fields.push_back(name);
    }
  });
  if (!snapshots_read) {
    r.snapshot_t.clear();
    r.snapshot_fields.clear();
  }
  const bool receivers_read = salvage("receivers", "no receivers are read", [&] {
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
    std::vector<std::string> names;
    hsize_t idx = 0;
    herr_t st = H5Literate(g.get(), H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_link, &names);
    check(st, path, "H5Literate 'receivers'");
    std::size_t m = r.receiver_t.size();
    for (const std::string& name : names) {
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
  });
  if (!receivers_read) {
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
