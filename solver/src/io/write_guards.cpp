/// @file io/write_guards.cpp
/// What comes before and after every HDF5 call of a RunWriter: the disk
/// reserve, the memory check, and the parking of a writer whose call failed
/// (docs/engineering/reliability.md, "How outputs are written").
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
/// Memory is treated the same way. HDF5 1.10 does not survive an allocation
/// failure inside it (seen: a half-written flush that leaves the file
/// unreadable, a heap corrupted a few calls later). So HDF5 is never asked to
/// work without memory: before each call into it, the writer maps (and
/// unmaps at once) enough fresh address space for what the call may
/// allocate, headroom() bytes; when that fails it throws std::bad_alloc
/// before touching HDF5. The caller then frees the writer's memory reserve (a
/// mapping held from the start, release_memory_reserve()) and closes the file
/// with it: a readable file with complete = 0. The metadata cache does not
/// evict (it writes metadata only when the file is flushed), and snapshot
/// chunks bypass the chunk cache (each snapshot is written whole by its own
/// H5Dwrite), so between two flushes the file on disk is the last flushed
/// one plus data no flushed metadata points to: a writer parked after a
/// failure leaves a readable file.
///
/// HDF5 1.10 cannot close a file whose writes failed (see io/hdf5.hpp). So a
/// writer whose HDF5 call failed is "parked": its identifiers are dropped
/// without being closed, its file descriptor is pointed at /dev/null (the
/// space is released, nothing more reaches the file). The file on disk
/// keeps its last flushed state.

#include "io/hdf5_write.hpp"
#include "io/run_writer_impl.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace indentlab {
using namespace h5;

void RunWriter::Impl::release_memory() noexcept {
  if (memory_reserve != nullptr) ::munmap(memory_reserve, memory_reserve_bytes);
  memory_reserve = nullptr;
  memory_released = true;
}

void RunWriter::Impl::require_memory(std::size_t bytes) const {
  if (memory_released) return;
  void* probe = ::mmap(nullptr, bytes, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (probe == MAP_FAILED) throw std::bad_alloc();
  ::munmap(probe, bytes);
}

void RunWriter::Impl::reserve(std::uint64_t bytes) {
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

void RunWriter::Impl::require_open(const char* fn) const {
  if (broken) throw IoError(broken_message);
  if (closed || !file.valid())
    throw IoError("'" + partial + "': RunWriter::" + fn + " called after finish()");
}

void RunWriter::Impl::park(const std::string& why) {
  if (!broken) broken_message = why;
  broken = true;
  closed = true;
  for (auto& h : receiver_fields)
    h.drop();
  receiver_t.drop();
  friction_edge.drop();
  for (auto& h : friction_rows)
    h.drop();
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

bool RunWriter::Impl::close_all() {
  bool ok = true;
  for (auto& h : receiver_fields)
    ok = h.reset() >= 0 && ok;
  receiver_fields.clear();
  ok = receiver_t.reset() >= 0 && ok;
  ok = friction_edge.reset() >= 0 && ok;
  for (auto& h : friction_rows)
    ok = h.reset() >= 0 && ok;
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

void RunWriter::Impl::mark_incomplete() noexcept {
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

} // namespace indentlab
