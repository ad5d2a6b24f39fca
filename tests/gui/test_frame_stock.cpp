// FrameStock (frame_stock.hpp): the buffers it hands over have the frame's
// size with every page already resident (the kernel's own page table,
// mincore), a buffer with room is kept, and a frame filled into a handed-over
// buffer holds the same values as one filled into fresh memory (fill_frame
// writes every node, whatever the buffer held).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include "indentlab/frame.hpp"
#include "indentlab/gui/frame_stock.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"

using indentlab::gui::FrameStock;

namespace {

// fig2 at d/400: 801 x 801 nodes, 2.5 MB of floats.
constexpr std::size_t kNodes = 801 * 801;
// The idle thread runs only where a core is free: a loaded machine may keep
// it waiting, never this long.
constexpr double kPatience = 120;

bool all_pages_resident(const void* p, std::size_t bytes) {
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto a = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
  const auto b = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(page - 1);
  std::vector<unsigned char> in((b - a) / page);
  if (in.empty() || mincore(reinterpret_cast<void*>(a), b - a, in.data()) != 0) return false;
  for (unsigned char c : in)
    if (!(c & 1)) return false;
  return true;
}

} // namespace

TEST(FrameStock, HandsOverAWrittenBufferOfTheFramesSize) {
  FrameStock stock(kNodes);
  ASSERT_TRUE(stock.wait_ready(1, kPatience));
  std::vector<float> v;
  ASSERT_TRUE(stock.refill(v));
  ASSERT_EQ(v.size(), kNodes);
  EXPECT_TRUE(all_pages_resident(v.data(), kNodes * sizeof(float)));
  EXPECT_EQ(v.front(), 0.0f);
  EXPECT_EQ(v.back(), 0.0f);
  // The stock refills what was taken.
  EXPECT_TRUE(stock.wait_ready(2, kPatience));
}

TEST(FrameStock, ABufferWithRoomIsKeptAsItIs) {
  FrameStock stock(kNodes);
  ASSERT_TRUE(stock.wait_ready(1, kPatience));
  std::vector<float> v(kNodes, 0.5f);
  const float* data = v.data();
  EXPECT_FALSE(stock.refill(v));
  EXPECT_EQ(v.data(), data);
  EXPECT_EQ(v.back(), 0.5f);
  EXPECT_GE(stock.ready(), 1u);
}

TEST(FrameStock, NothingReadyLeavesTheBufferAlone) {
  FrameStock none(kNodes, 0); // keeps no buffers
  std::vector<float> v(10, 2.0f);
  EXPECT_FALSE(none.refill(v));
  EXPECT_EQ(v.size(), 10u);
  EXPECT_EQ(none.ready(), 0u);
}

TEST(FrameStock, WritesTheStartsLotAheadThenKeepsToItsDepth) {
  // Six buffers written before any is taken (a run's first frames, while the
  // window waits for Run), then no more than the depth of two kept ready.
  constexpr std::size_t kDepth = 2, kAhead = 6;
  FrameStock stock(kNodes, kDepth, kAhead);
  ASSERT_TRUE(stock.wait_ready(kAhead, kPatience));
  EXPECT_EQ(stock.ready(), kAhead);
  std::vector<std::vector<float>> taken(kAhead);
  for (std::size_t k = 0; k < kAhead; ++k) {
    ASSERT_TRUE(stock.refill(taken[k])) << "buffer " << k;
    ASSERT_EQ(taken[k].size(), kNodes);
    EXPECT_TRUE(all_pages_resident(taken[k].data(), kNodes * sizeof(float))) << "buffer " << k;
    EXPECT_EQ(taken[k].front(), 0.0f);
    EXPECT_EQ(taken[k].back(), 0.0f);
    // While the start's lot lasts, nothing beyond it is written: the stock
    // holds what is left of the lot (or the depth, once the lot is down to it).
    EXPECT_LE(stock.ready(), std::max(kDepth, kAhead - (k + 1)));
  }
  // Past the lot the stock refills to its depth, and never beyond it.
  ASSERT_TRUE(stock.wait_ready(kDepth, kPatience));
  EXPECT_EQ(stock.ready(), kDepth);
  std::vector<float> one_more;
  ASSERT_TRUE(stock.refill(one_more));
  ASSERT_TRUE(stock.wait_ready(kDepth, kPatience));
  EXPECT_EQ(stock.ready(), kDepth);
}

TEST(FrameStock, RunsAtIdlePriority) {
  FrameStock stock(16);
  ASSERT_TRUE(stock.wait_ready(1, kPatience));
#ifdef SCHED_IDLE
  EXPECT_TRUE(stock.idle_priority());
#endif
}

TEST(FrameStock, AFrameInAStockBufferEqualsOneInFreshMemory) {
  indentlab::Scene scene = indentlab::scene_from_preset("fig2");
  scene.time.t_end = 0.3;
  indentlab::validate(scene);
  indentlab::Simulation sim(scene);
  for (int k = 0; k < 40; ++k)
    sim.step();
  const auto n = static_cast<std::size_t>(sim.nx()) * static_cast<std::size_t>(sim.ny());
  FrameStock stock(n);
  ASSERT_TRUE(stock.wait_ready(1, kPatience));
  for (auto field : {indentlab::FieldKind::SigmaYY, indentlab::FieldKind::Speed, indentlab::FieldKind::V}) {
    indentlab::Frame fresh, stocked, dirty;
    ASSERT_TRUE(stock.wait_ready(1, kPatience));
    ASSERT_TRUE(stock.refill(stocked.values));
    // A buffer whose every value is NaN: nothing of it may show through.
    dirty.values.assign(n, std::numeric_limits<float>::quiet_NaN());
    indentlab::fill_frame(sim, field, fresh);
    indentlab::fill_frame(sim, field, stocked);
    indentlab::fill_frame(sim, field, dirty);
    ASSERT_EQ(fresh.values.size(), n);
    ASSERT_EQ(stocked.values.size(), n);
    ASSERT_EQ(dirty.values.size(), n);
    EXPECT_EQ(std::memcmp(fresh.values.data(), stocked.values.data(), n * sizeof(float)), 0);
    EXPECT_EQ(std::memcmp(fresh.values.data(), dirty.values.data(), n * sizeof(float)), 0);
    std::size_t nonzero = 0;
    for (float x : fresh.values)
      nonzero += x != 0.0f;
    EXPECT_GT(nonzero, 100u); // the waves have moved: the comparison sees values
  }
}
