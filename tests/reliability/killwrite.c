/* killwrite: an LD_PRELOAD shim that SIGKILLs the program at its N-th write
 * to a file whose name ends in KILLWRITE_SUFFIX (default ".partial"), to
 * test what a kill at any point of an HDF5 run file's life, inside a flush
 * included, leaves on disk (test_kill_points.cpp).
 *
 * Environment:
 *   KILLWRITE_N       kill at the N-th write (1-based); 0 or unset: never
 *   KILLWRITE_TORN    1: at the N-th write, write it up to the 4 KiB page
 *                     boundary of the file nearest its middle and then kill,
 *                     as a kill between the pages of a write() leaves it
 *                     (a write within one page is killed before it)
 *   KILLWRITE_SUFFIX  which files count (default ".partial")
 *   KILLWRITE_LOG     file to which a line is appended, with one write(),
 *                     after every successful H5Fflush: "flush W ROWS SNAPS B"
 *                     (writes so far, rows in series/t, snapshots in
 *                     snapshots/t of that file, writes before the flush),
 *                     and "total W BYTES" at exit.
 * write(), pwrite() and pwrite64() are counted (HDF5's sec2 driver uses
 * pwrite); writev is not used by it. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#include <hdf5.h>

#define MAX_FD 4096

static int g_init;
static long g_kill_at, g_writes;
static long long g_bytes;
static int g_torn;
static char g_suffix[256] = ".partial";
static const char* g_log;
static unsigned char g_tracked[MAX_FD];

static void init(void) {
  if (g_init) return;
  g_init = 1;
  const char* n = getenv("KILLWRITE_N");
  g_kill_at = n ? atol(n) : 0;
  const char* t = getenv("KILLWRITE_TORN");
  g_torn = t && atoi(t) != 0;
  const char* s = getenv("KILLWRITE_SUFFIX");
  if (s && strlen(s) < sizeof g_suffix) strcpy(g_suffix, s);
  g_log = getenv("KILLWRITE_LOG");
}

static void track(int fd, const char* path) {
  init();
  if (fd < 0 || fd >= MAX_FD || path == NULL) return;
  const size_t n = strlen(path), m = strlen(g_suffix);
  g_tracked[fd] = n >= m && strcmp(path + n - m, g_suffix) == 0;
}

static void log_line(const char* text) {
  if (g_log == NULL) return;
  static int (*real_open)(const char*, int, ...);
  static ssize_t (*real_write)(int, const void*, size_t);
  if (!real_open) real_open = (int (*)(const char*, int, ...))dlsym(RTLD_NEXT, "open");
  if (!real_write) real_write = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  const int fd = real_open(g_log, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;
  (void)real_write(fd, text, strlen(text));
  close(fd);
}

/* Counts one write to fd; kills (after the torn half, if asked) at the N-th. */
typedef ssize_t (*pwrite_fn)(int, const void*, size_t, off_t);
static void count(int fd, const void* buf, size_t len, off_t off, int positioned) {
  init();
  if (fd < 0 || fd >= MAX_FD || !g_tracked[fd]) return;
  g_bytes += (long long)len;
  if (++g_writes != g_kill_at) return;
  if (!positioned) off = lseek(fd, 0, SEEK_CUR);
  /* The page boundary (of the file) nearest the middle of the write, if
   * the write crosses one: a kill cannot tear a write inside one page. */
  const off_t page = 4096, end = off + (off_t)len;
  off_t cut = ((off + (off_t)len / 2) / page) * page;
  if (cut <= off) cut += page;
  const size_t half = cut < end ? (size_t)(cut - off) : 0;
  if (g_torn && half > 0) {
    static pwrite_fn real_pwrite;
    if (!real_pwrite) real_pwrite = (pwrite_fn)dlsym(RTLD_NEXT, "pwrite64");
    if (positioned) {
      (void)real_pwrite(fd, buf, half, off);
    } else {
      static ssize_t (*real_write)(int, const void*, size_t);
      if (!real_write) real_write = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
      (void)real_write(fd, buf, half);
    }
  }
  raise(SIGKILL);
}

/* open() and open64() (the name glibc's headers redirect open() to under
 * _FILE_OFFSET_BITS=64): the real one named `symbol`, then the descriptor
 * tracked. The mode is read only where the real open reads it (O_CREAT,
 * O_TMPFILE; glibc's __OPEN_NEEDS_MODE). */
typedef int (*open_fn)(const char*, int, ...);
static int open_tracked(const char* symbol, open_fn* real, const char* path, int flags, va_list ap) {
  if (!*real) *real = (open_fn)dlsym(RTLD_NEXT, symbol);
  const mode_t mode =
      (flags & O_CREAT) != 0 || (flags & O_TMPFILE) == O_TMPFILE ? (mode_t)va_arg(ap, int) : 0;
  const int fd = (*real)(path, flags, mode);
  track(fd, path);
  return fd;
}

int open(const char* path, int flags, ...) {
  static open_fn real;
  va_list ap;
  va_start(ap, flags);
  const int fd = open_tracked("open", &real, path, flags, ap);
  va_end(ap);
  return fd;
}

int open64(const char* path, int flags, ...) {
  static open_fn real;
  va_list ap;
  va_start(ap, flags);
  const int fd = open_tracked("open64", &real, path, flags, ap);
  va_end(ap);
  return fd;
}

ssize_t write(int fd, const void* buf, size_t len) {
  static ssize_t (*real)(int, const void*, size_t);
  if (!real) real = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  count(fd, buf, len, 0, 0);
  return real(fd, buf, len);
}

ssize_t pwrite(int fd, const void* buf, size_t len, off_t off) {
  static pwrite_fn real;
  if (!real) real = (pwrite_fn)dlsym(RTLD_NEXT, "pwrite");
  count(fd, buf, len, off, 1);
  return real(fd, buf, len, off);
}

ssize_t pwrite64(int fd, const void* buf, size_t len, off_t off) {
  static pwrite_fn real;
  if (!real) real = (pwrite_fn)dlsym(RTLD_NEXT, "pwrite64");
  count(fd, buf, len, off, 1);
  return real(fd, buf, len, off);
}

/* Extent of dataset `name` in file `fid`, -1 when it cannot be read. */
static long long extent(hid_t fid, const char* name) {
  long long n = -1;
  H5E_BEGIN_TRY {
    const hid_t d = H5Dopen2(fid, name, H5P_DEFAULT);
    if (d >= 0) {
      const hid_t s = H5Dget_space(d);
      hsize_t dims[4] = {0, 0, 0, 0};
      if (s >= 0 && H5Sget_simple_extent_ndims(s) >= 1 && H5Sget_simple_extent_dims(s, dims, NULL) >= 0)
        n = (long long)dims[0];
      if (s >= 0) H5Sclose(s);
      H5Dclose(d);
    }
  }
  H5E_END_TRY;
  return n;
}

herr_t H5Fflush(hid_t id, H5F_scope_t scope) {
  static herr_t (*real)(hid_t, H5F_scope_t);
  if (!real) real = (herr_t(*)(hid_t, H5F_scope_t))dlsym(RTLD_NEXT, "H5Fflush");
  init();
  const long before = g_writes;
  const herr_t st = real(id, scope);
  if (st >= 0 && g_log != NULL) {
    char line[128];
    snprintf(line, sizeof line, "flush %ld %lld %lld %ld\n", g_writes, extent(id, "series/t"),
             extent(id, "snapshots/t"), before);
    log_line(line);
  }
  return st;
}

__attribute__((destructor)) static void report(void) {
  char line[96];
  snprintf(line, sizeof line, "total %ld %lld\n", g_writes, g_bytes);
  log_line(line);
}
