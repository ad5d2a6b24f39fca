#pragma once
// A nearly full file system for the fault table and the soak: a
// small tmpfs mounted in the test process's own mount namespace when that
// works (root with CAP_SYS_ADMIN; the mount is invisible to the rest of the
// machine and goes away with the process), else the faultfs LD_PRELOAD shim
// (faultfs.c) giving a plain directory a byte budget. The mechanism used is
// printed by the tests; INDENTLAB_FAULTS_MECHANISM=shim forces the shim.

#include <sched.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "child.hpp"

namespace reliability {

/// This process in its own mount namespace, with private propagation (once).
inline bool own_mount_namespace() {
  static const bool ok = [] {
    if (std::getenv("INDENTLAB_FAULTS_MECHANISM") != nullptr &&
        std::string(std::getenv("INDENTLAB_FAULTS_MECHANISM")) == "shim")
      return false;
    if (::geteuid() != 0 || ::unshare(CLONE_NEWNS) != 0) return false;
    return ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) == 0;
  }();
  return ok;
}

/// `dir` (made if missing) bind-mounted on itself read-only in this
/// process's mount namespace (own_mount_namespace() must hold); unmounted by
/// unmount() or when it goes out of scope. mounted() says whether both
/// mounts took.
class ReadOnlyMount {
public:
  explicit ReadOnlyMount(const fs::path& dir) : dir_(dir) {
    fs::create_directories(dir_);
    bound_ = ::mount(dir_.c_str(), dir_.c_str(), nullptr, MS_BIND, nullptr) == 0;
    read_only_ =
        bound_ && ::mount(nullptr, dir_.c_str(), nullptr, MS_BIND | MS_REMOUNT | MS_RDONLY, nullptr) == 0;
  }
  ~ReadOnlyMount() { unmount(); }
  ReadOnlyMount(const ReadOnlyMount&) = delete;
  ReadOnlyMount& operator=(const ReadOnlyMount&) = delete;

  bool mounted() const { return read_only_; }
  const fs::path& dir() const { return dir_; }
  void unmount() {
    if (bound_) ::umount2(dir_.c_str(), MNT_DETACH);
    bound_ = read_only_ = false;
  }

private:
  fs::path dir_;
  bool bound_ = false, read_only_ = false;
};

/// A directory with `free_bytes` of space left (see the file comment).
class Disk {
public:
  Disk(const fs::path& dir, std::uint64_t free_bytes) : dir_(dir) {
    fs::create_directories(dir_);
    ::chmod(dir_.c_str(), 0777);
    if (own_mount_namespace()) {
      // tmpfs counts whole pages: size = the space rounded up, then a filler
      // file takes the rounding back (a 0-byte budget: one page, all filled).
      const std::uint64_t page = static_cast<std::uint64_t>(::sysconf(_SC_PAGE_SIZE));
      const std::uint64_t pages = std::max<std::uint64_t>(1, (free_bytes + page - 1) / page);
      const std::string opts = "size=" + std::to_string(pages * page) + ",mode=0777";
      if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, opts.c_str()) == 0) {
        mounted_ = true;
        mechanism_ = "tmpfs";
        const std::uint64_t fill = pages * page - free_bytes;
        if (fill > 0) {
          std::ofstream f(dir_ / ".filler", std::ios::binary);
          f << std::string(fill, 'x');
        }
        return;
      }
    }
    mechanism_ = "faultfs shim";
    env_ = {"LD_PRELOAD=" + std::string(INDENTLAB_FAULTFS_LIB), "FAULTFS_DIR=" + dir_.string(),
            "FAULTFS_BUDGET=" + std::to_string(free_bytes), "ASAN_OPTIONS=verify_asan_link_order=0"};
  }
  ~Disk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  Disk(const Disk&) = delete;
  Disk& operator=(const Disk&) = delete;

  const fs::path& dir() const { return dir_; }
  const char* mechanism() const { return mechanism_; }
  ChildOptions options() const { return ChildOptions{env_, 0, 0, ""}; }
  /// Leaves `bytes` free (at most what the disk had): a filler file on the
  /// tmpfs, the budget for the shim.
  void set_free(std::uint64_t bytes) {
    if (mounted_) {
      fs::remove(dir_ / ".soakfill");
      struct statvfs v {};
      if (::statvfs(dir_.c_str(), &v) != 0) return;
      const std::uint64_t avail = static_cast<std::uint64_t>(v.f_bavail) * v.f_frsize;
      if (avail <= bytes) return;
      std::ofstream f(dir_ / ".soakfill", std::ios::binary);
      f << std::string(avail - bytes, 'x');
    } else {
      for (auto& e : env_)
        if (e.rfind("FAULTFS_BUDGET=", 0) == 0) e = "FAULTFS_BUDGET=" + std::to_string(bytes);
    }
  }
  /// Takes what space is left (for the children): fills the tmpfs, or sets
  /// the shim's budget to 0.
  void fill() {
    if (mounted_) {
      std::ofstream f(dir_ / ".filler2", std::ios::binary);
      const std::string block(4096, 'x');
      for (int i = 0; i < 1 << 16 && f; ++i)
        f << block << std::flush;
    } else {
      for (auto& e : env_)
        if (e.rfind("FAULTFS_BUDGET=", 0) == 0) e = "FAULTFS_BUDGET=0";
    }
  }

private:
  fs::path dir_;
  bool mounted_ = false;
  const char* mechanism_ = "";
  std::vector<std::string> env_;
};

/// The shim on a plain directory, with extra FAULTFS_* settings.
inline ChildOptions shim(const fs::path& dir, std::vector<std::string> extra) {
  ChildOptions o;
  o.env = {"LD_PRELOAD=" + std::string(INDENTLAB_FAULTFS_LIB), "FAULTFS_DIR=" + dir.string(),
           "ASAN_OPTIONS=verify_asan_link_order=0"};
  o.env.insert(o.env.end(), extra.begin(), extra.end());
  return o;
}

} // namespace reliability
