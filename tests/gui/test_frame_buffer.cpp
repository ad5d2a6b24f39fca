// reserve_prefaulted (frame_buffer.hpp): a new frame buffer's pages are
// mapped before anything writes them, as the kernel's own page table
// (mincore) reports; a buffer with room is kept.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include "indentlab/gui/frame_buffer.hpp"

using indentlab::gui::reserve_prefaulted;

namespace {

// fig2 at d/400: 801 x 801 nodes, 2.5 MB of floats.
constexpr std::size_t kNodes = 801 * 801;

/// Pages of [p, p + bytes) (whole pages inside it) the kernel has mapped, and
/// their count.
std::pair<std::size_t, std::size_t> resident_pages(const void* p, std::size_t bytes) {
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto a = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
  const auto b = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(page - 1);
  if (b <= a) return {0, 0};
  std::vector<unsigned char> in((b - a) / page);
  if (mincore(reinterpret_cast<void*>(a), b - a, in.data()) != 0) return {0, 0};
  std::size_t n = 0;
  for (unsigned char c : in)
    n += c & 1;
  return {n, in.size()};
}

} // namespace

TEST(FrameBuffer, UntouchedMemoryReadsAsNotResident) {
  // The check tells the two apart: a fresh mapping nobody wrote has no pages.
  const std::size_t bytes = kNodes * sizeof(float);
  void* m = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(m, MAP_FAILED);
  const auto [resident, pages] = resident_pages(m, bytes);
  EXPECT_GT(pages, 600u);
  EXPECT_EQ(resident, 0u);
  munmap(m, bytes);
}

TEST(FrameBuffer, ANewBufferIsMappedBeforeItIsWritten) {
  std::vector<float> v;
  if (!reserve_prefaulted(v, kNodes))
    GTEST_SKIP() << "the kernel does not populate pages (MADV_POPULATE_WRITE)";
  ASSERT_GE(v.capacity(), kNodes);
  EXPECT_TRUE(v.empty());
  const auto [resident, pages] = resident_pages(v.data(), kNodes * sizeof(float));
  EXPECT_GT(pages, 600u);
  EXPECT_EQ(resident, pages);
}

TEST(FrameBuffer, ABufferWithRoomIsKeptAsItIs) {
  std::vector<float> v(kNodes, 0.5f);
  const float* data = v.data();
  EXPECT_FALSE(reserve_prefaulted(v, kNodes));
  EXPECT_EQ(v.data(), data);
  ASSERT_EQ(v.size(), kNodes);
  EXPECT_EQ(v.front(), 0.5f);
  EXPECT_EQ(v.back(), 0.5f);
}

TEST(FrameBuffer, ASmallerBufferIsReplacedByOneWithRoom) {
  std::vector<float> v(kNodes / 2, 1.0f);
  reserve_prefaulted(v, kNodes);
  EXPECT_GE(v.capacity(), kNodes);
  EXPECT_TRUE(v.empty()); // the caller overwrites every value (fill_frame)
}
