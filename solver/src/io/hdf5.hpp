#pragma once
/// @file io/hdf5.hpp
/// The HDF5 C API as the run file's writer and reader use it (internal to
/// solver/src/io/): the library's macros behind functions, one lock and a
/// silenced error stack per entry point, the innermost error in one line,
/// and owning identifiers.
///
/// Every call is checked; failures become IoError naming the file and what
/// failed, with the cause condensed from the innermost entry of HDF5's error
/// stack into one line (its minor message and the errno text, e.g. "write
/// failed: No space left on device"). HDF5's automatic error printing is
/// switched off for the duration of each public entry point (H5Scope) and
/// restored afterwards, so other users of HDF5 in the process (VTK readers)
/// keep their own setting.
///
/// HDF5 1.10 cannot close a file whose writes failed: H5Fclose frees the file
/// but leaves its identifier registered, and the library's exit handler then
/// closes it again (a segfault when the disk was full). So the library's
/// exit handler is disabled before main (H5dont_atexit, in hdf5.cpp), and a
/// writer whose call failed drops its identifiers (Hid::drop) instead of
/// closing them (docs/engineering/reliability.md).

#include "indentlab/error.hpp"

#include <mutex>
#include <string>
#include <utility>

// <hdf5.h> macros (H5P_DEFAULT, H5S_ALL, H5S_UNLIMITED, H5T_NATIVE_*) expand
// to C casts; they are only used in hdf5.cpp, wrapped in the functions
// below, so the rest of io/ compiles with -Wold-style-cast.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <hdf5.h>
#pragma GCC diagnostic pop

namespace indentlab::h5 {

hid_t h5_default();           ///< H5P_DEFAULT
hid_t h5e_default();          ///< H5E_DEFAULT
hid_t h5_all();               ///< H5S_ALL
hsize_t h5_unlimited();       ///< H5S_UNLIMITED
hid_t native_double();        ///< H5T_NATIVE_DOUBLE
hid_t native_float();         ///< H5T_NATIVE_FLOAT
hid_t native_int();           ///< H5T_NATIVE_INT
hid_t native_int64();         ///< H5T_NATIVE_INT64
hid_t ieee_f64();             ///< H5T_IEEE_F64LE
hid_t ieee_f32();             ///< H5T_IEEE_F32LE
hid_t std_i32();              ///< H5T_STD_I32LE
hid_t std_i64();              ///< H5T_STD_I64LE
hid_t c_s1();                 ///< H5T_C_S1
hid_t group_create_class();   ///< H5P_GROUP_CREATE
hid_t dataset_create_class(); ///< H5P_DATASET_CREATE
hid_t file_access_class();    ///< H5P_FILE_ACCESS
hid_t dataset_access_class(); ///< H5P_DATASET_ACCESS
unsigned acc_swmr_read();     ///< H5F_ACC_RDONLY | H5F_ACC_SWMR_READ
/// H5Fis_accessible (HDF5 1.12 and later) or H5Fis_hdf5.
htri_t is_hdf5_file(const char* name);

/// All HDF5 work of io/ is serialised on this mutex (the library may be
/// built without thread safety; H5Eset_auto2 is global in that case).
std::recursive_mutex& h5_mutex();

/// Locks h5_mutex() and turns off HDF5's automatic error printing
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

/// The cause on the current HDF5 error stack in one line (then cleared):
/// "<minor message>: <strerror(errno)>" when the description carries an
/// errno, else the description's first line, else the minor message.
std::string h5_detail();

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

/// Throws H5CallError "<what> failed (<h5_detail()>)" for `path`.
[[noreturn]] void fail(const std::string& path, const std::string& what);
/// fail(path, what) when status < 0.
void check(herr_t status, const std::string& path, const std::string& what);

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
  /// Forgets the identifier without closing it (a parked writer: see the file comment).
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

/// Hid(id, closer), or fail(path, what) when id < 0.
Hid make(hid_t id, Hid::Closer closer, const std::string& path, const std::string& what);

} // namespace indentlab::h5
