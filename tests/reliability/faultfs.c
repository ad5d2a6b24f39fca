/* faultfs: an LD_PRELOAD shim that makes a directory behave like a nearly
 * full, or failing, file system, without mounting anything. The
 * fault table uses it where a small tmpfs cannot be mounted, and for the
 * faults a tmpfs cannot produce (a failing fsync or rename).
 *
 * Environment (read at the first call):
 *   FAULTFS_DIR      absolute path prefix: only files opened under it count
 *   FAULTFS_BUDGET   bytes of new space the "disk" still has (default: no limit)
 *   FAULTFS_FSYNC    errno number: fsync/fdatasync on such files fail with it
 *   FAULTFS_RENAME   errno number: rename/renameat into FAULTFS_DIR fail with it
 *
 * Space model (like a real file system): writing inside the space a file has
 * already (its size at open, or what fallocate reserved) is free; bytes past
 * it come out of the budget. A write that crosses the budget is short, the
 * next one fails with ENOSPC; fallocate is all or nothing; truncating a file
 * below its allocation gives the space back. Deterministic: no timing. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#define MAX_FD 4096

static int g_init;
static char g_dir[4096];
static size_t g_dir_len;
static long long g_budget = -1; /* -1: unlimited */
static int g_fsync_errno, g_rename_errno;
static long long g_alloc[MAX_FD]; /* allocated end per tracked fd, -1: not tracked */

static void init(void) {
  if (g_init) return;
  g_init = 1;
  for (int i = 0; i < MAX_FD; ++i)
    g_alloc[i] = -1;
  const char* d = getenv("FAULTFS_DIR");
  if (d != NULL && strlen(d) < sizeof g_dir) {
    strcpy(g_dir, d);
    g_dir_len = strlen(g_dir);
  }
  const char* b = getenv("FAULTFS_BUDGET");
  if (b != NULL) g_budget = atoll(b);
  const char* f = getenv("FAULTFS_FSYNC");
  if (f != NULL) g_fsync_errno = atoi(f);
  const char* r = getenv("FAULTFS_RENAME");
  if (r != NULL) g_rename_errno = atoi(r);
}

static int under_dir(const char* path) {
  return g_dir_len > 0 && path != NULL && strncmp(path, g_dir, g_dir_len) == 0 &&
         (path[g_dir_len] == '/' || path[g_dir_len] == '\0');
}

static void track(int fd, const char* path) {
  if (fd < 0 || fd >= MAX_FD) return;
  g_alloc[fd] = -1;
  if (!under_dir(path)) return;
  struct stat st;
  g_alloc[fd] = fstat(fd, &st) == 0 ? (long long)st.st_size : 0;
}

static int tracked(int fd) {
  return fd >= 0 && fd < MAX_FD && g_alloc[fd] >= 0;
}

/* How many of `len` bytes at `off` fit; consumes the budget for them. */
static size_t admit(int fd, long long off, size_t len) {
  if (!tracked(fd) || g_budget < 0) return len;
  const long long end = off + (long long)len;
  if (end <= g_alloc[fd]) return len;
  const long long from = off > g_alloc[fd] ? off : g_alloc[fd];
  long long extra = end - from;
  if (extra > g_budget) extra = g_budget;
  g_budget -= extra;
  const long long new_end = from + extra;
  if (new_end > g_alloc[fd]) g_alloc[fd] = new_end;
  return new_end > off ? (size_t)(new_end - off) : 0;
}

#define REAL(name, ret, ...)                                                                                 \
  static ret (*real_##name)(__VA_ARGS__);                                                                    \
  if (real_##name == NULL) real_##name = (ret(*)(__VA_ARGS__))dlsym(RTLD_NEXT, #name)

static int open_mode(int flags, va_list ap) {
  return (flags & O_CREAT) || (flags & O_TMPFILE) == O_TMPFILE ? va_arg(ap, int) : 0;
}

int open(const char* path, int flags, ...) {
  init();
  va_list ap;
  va_start(ap, flags);
  const int mode = open_mode(flags, ap);
  va_end(ap);
  REAL(open, int, const char*, int, ...);
  const int fd = real_open(path, flags, mode);
  track(fd, path);
  return fd;
}

int open64(const char* path, int flags, ...) {
  init();
  va_list ap;
  va_start(ap, flags);
  const int mode = open_mode(flags, ap);
  va_end(ap);
  REAL(open64, int, const char*, int, ...);
  const int fd = real_open64(path, flags, mode);
  track(fd, path);
  return fd;
}

int openat(int dirfd, const char* path, int flags, ...) {
  init();
  va_list ap;
  va_start(ap, flags);
  const int mode = open_mode(flags, ap);
  va_end(ap);
  REAL(openat, int, int, const char*, int, ...);
  const int fd = real_openat(dirfd, path, flags, mode);
  track(fd, path);
  return fd;
}

int openat64(int dirfd, const char* path, int flags, ...) {
  init();
  va_list ap;
  va_start(ap, flags);
  const int mode = open_mode(flags, ap);
  va_end(ap);
  REAL(openat64, int, int, const char*, int, ...);
  const int fd = real_openat64(dirfd, path, flags, mode);
  track(fd, path);
  return fd;
}

int close(int fd) {
  init();
  REAL(close, int, int);
  if (fd >= 0 && fd < MAX_FD) g_alloc[fd] = -1;
  return real_close(fd);
}

int dup2(int from, int to) {
  init();
  REAL(dup2, int, int, int);
  const int r = real_dup2(from, to);
  if (r >= 0 && to < MAX_FD) g_alloc[to] = from < MAX_FD ? g_alloc[from] : -1;
  return r;
}

ssize_t write(int fd, const void* buf, size_t len) {
  init();
  REAL(write, ssize_t, int, const void*, size_t);
  if (!tracked(fd) || len == 0) return real_write(fd, buf, len);
  const off_t off = lseek(fd, 0, SEEK_CUR);
  const size_t n = admit(fd, off < 0 ? 0 : (long long)off, len);
  if (n == 0) {
    errno = ENOSPC;
    return -1;
  }
  return real_write(fd, buf, n);
}

ssize_t pwrite(int fd, const void* buf, size_t len, off_t off) {
  init();
  REAL(pwrite, ssize_t, int, const void*, size_t, off_t);
  if (!tracked(fd) || len == 0) return real_pwrite(fd, buf, len, off);
  const size_t n = admit(fd, (long long)off, len);
  if (n == 0) {
    errno = ENOSPC;
    return -1;
  }
  return real_pwrite(fd, buf, n, off);
}

ssize_t pwrite64(int fd, const void* buf, size_t len, off_t off) {
  return pwrite(fd, buf, len, off);
}

int fallocate(int fd, int mode, off_t off, off_t len) {
  init();
  REAL(fallocate, int, int, int, off_t, off_t);
  if (tracked(fd) && g_budget >= 0) {
    const long long end = (long long)off + (long long)len;
    const long long extra = end > g_alloc[fd] ? end - (off > g_alloc[fd] ? off : g_alloc[fd]) : 0;
    if (extra > g_budget) {
      errno = ENOSPC;
      return -1;
    }
    g_budget -= extra;
    if (end > g_alloc[fd]) g_alloc[fd] = end;
  }
  return real_fallocate(fd, mode, off, len);
}

int fallocate64(int fd, int mode, off_t off, off_t len) {
  return fallocate(fd, mode, off, len);
}

int ftruncate(int fd, off_t len) {
  init();
  REAL(ftruncate, int, int, off_t);
  const int r = real_ftruncate(fd, len);
  if (r == 0 && tracked(fd) && g_budget >= 0 && (long long)len < g_alloc[fd]) {
    g_budget += g_alloc[fd] - (long long)len;
    g_alloc[fd] = len;
  }
  return r;
}

int ftruncate64(int fd, off_t len) {
  return ftruncate(fd, len);
}

int fsync(int fd) {
  init();
  REAL(fsync, int, int);
  if (tracked(fd) && g_fsync_errno != 0) {
    errno = g_fsync_errno;
    return -1;
  }
  return real_fsync(fd);
}

int fdatasync(int fd) {
  init();
  REAL(fdatasync, int, int);
  if (tracked(fd) && g_fsync_errno != 0) {
    errno = g_fsync_errno;
    return -1;
  }
  return real_fdatasync(fd);
}

int rename(const char* from, const char* to) {
  init();
  REAL(rename, int, const char*, const char*);
  if (g_rename_errno != 0 && under_dir(to)) {
    errno = g_rename_errno;
    return -1;
  }
  return real_rename(from, to);
}

int renameat(int fromfd, const char* from, int tofd, const char* to) {
  init();
  REAL(renameat, int, int, const char*, int, const char*);
  if (g_rename_errno != 0 && under_dir(to)) {
    errno = g_rename_errno;
    return -1;
  }
  return real_renameat(fromfd, from, tofd, to);
}
