// Frame buffers mapped before they are written (see frame_buffer.hpp).

#include "indentlab/gui/frame_buffer.hpp"

#include <cstdint>

#include <sys/mman.h>
#include <unistd.h>

namespace indentlab::gui {

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;

std::uintptr_t align_up(std::uintptr_t a, std::uintptr_t to) {
  return (a + to - 1) & ~(to - 1);
}

std::uintptr_t align_down(std::uintptr_t a, std::uintptr_t to) {
  return a & ~(to - 1);
}

} // namespace

bool reserve_prefaulted(std::vector<float>& values, std::size_t n) {
  if (values.capacity() >= n || n == 0) return false;
  std::vector<float> fresh;
  fresh.reserve(n);
  values.swap(fresh);
  std::vector<float>().swap(fresh); // the old buffer is freed now, not at the caller's end
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto begin = reinterpret_cast<std::uintptr_t>(values.data());
  const std::uintptr_t end = begin + n * sizeof(float);
  // Huge pages only where a whole one lies inside the floats to be written:
  // no memory beyond them is made resident.
  const std::uintptr_t h0 = align_up(begin, kHugePage), h1 = align_down(end, kHugePage);
#ifdef MADV_HUGEPAGE
  if (h1 > h0) madvise(reinterpret_cast<void*>(h0), h1 - h0, MADV_HUGEPAGE);
#endif
  const std::uintptr_t p0 = align_up(begin, page), p1 = align_down(end, page);
  if (p1 <= p0) return false;
#ifdef MADV_POPULATE_WRITE
  return madvise(reinterpret_cast<void*>(p0), p1 - p0, MADV_POPULATE_WRITE) == 0;
#else
  return false;
#endif
}

} // namespace indentlab::gui
