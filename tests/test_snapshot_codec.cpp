/// @file test_snapshot_codec.cpp
/// FieldCompressor's chunks against an independent decoder: zlib's own
/// inflate (the library HDF5's deflate filter, h5py and ParaView inflate
/// with) must read each chunk as one zlib stream (RFC 1950) that ends
/// exactly at the chunk's end and holds HDF5's shuffle of the floats given,
/// shuffled here by the definition (byte j of float i at j * n + i); its
/// header must say the fastest compression, as the datasets' deflate filter
/// declares level 1. Also: incompressible fields (whose stream is longer
/// than the field), fields that grow from one to the next, libdeflate
/// refusing memory, and compress_snapshot on several threads at once.

#include "indentlab/snapshot_codec.hpp"
#include "support/chunk_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <latch>
#include <new>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <libdeflate.h>
#define ZLIB_CONST
#include <zlib.h>

using indentlab::CompressedSnapshot;
using indentlab::FieldCompressor;

namespace {

using indentlab::testing::shuffled;

/// n floats of uniformly random bit patterns (std::mt19937, whose sequence
/// the C++ standard fixes): every byte plane incompressible, so deflate
/// stores the bytes and the stream is longer than the field.
std::vector<float> random_bits(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::vector<float> v(n);
  for (float& x : v) {
    const std::uint32_t bits = static_cast<std::uint32_t>(gen());
    std::memcpy(&x, &bits, 4);
  }
  return v;
}

/// A field like a snapshot's on an nx x ny grid: zero beyond a quarter
/// circle, smooth inside, a denormal and a negative zero.
std::vector<float> wave(int nx, int ny, int seed) {
  std::vector<float> v(static_cast<std::size_t>(nx) * ny, 0.0f);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (i * i + j * j < (nx * nx + ny * ny) / 4)
        v[static_cast<std::size_t>(j) * nx + i] =
            static_cast<float>(std::sin(0.37 * i + 0.11 * j * seed) / (1.0 + i + j) * 1e-3);
  if (v.size() > 6) {
    v[5] = 1e-42f;
    v[6] = -0.0f;
  }
  return v;
}

/// What zlib's inflate makes of a chunk: its status after Z_FINISH into
/// room for one byte more than expected (a longer stream shows), the bytes
/// it gave, and the chunk's bytes it left unread after the stream's end.
struct Inflated {
  int status = Z_ERRNO;
  std::vector<unsigned char> bytes;
  std::size_t unread = 0;
};

Inflated inflate_chunk(const std::vector<unsigned char>& chunk, std::size_t expected) {
  Inflated r;
  z_stream z{};
  if (inflateInit_(&z, ZLIB_VERSION, static_cast<int>(sizeof(z_stream))) != Z_OK) return r;
  r.bytes.resize(expected + 1);
  z.next_in = chunk.data();
  z.avail_in = static_cast<uInt>(chunk.size());
  z.next_out = r.bytes.data();
  z.avail_out = static_cast<uInt>(r.bytes.size());
  r.status = inflate(&z, Z_FINISH);
  r.bytes.resize(z.total_out);
  r.unread = z.avail_in;
  inflateEnd(&z);
  return r;
}

/// The chunk is one zlib stream of the field's shuffled bytes (zlib checks
/// the header's method, window and check bits and the Adler-32 trailer),
/// with nothing after it, and its header's FLEVEL (RFC 1950, 2.2: the two
/// top bits of FLG) 0, "fastest", as zlib writes at level 1.
void expect_stream_of(const std::vector<unsigned char>& chunk, const std::vector<float>& field,
                      const std::string& what) {
  const std::vector<unsigned char> want = shuffled(field);
  const Inflated got = inflate_chunk(chunk, want.size());
  EXPECT_EQ(got.status, Z_STREAM_END) << what << ": " << chunk.size() << " bytes";
  EXPECT_EQ(got.unread, 0u) << what << ": bytes after the end of the zlib stream";
  EXPECT_TRUE(got.bytes == want) << what << ": " << got.bytes.size() << " bytes inflated of " << want.size();
  ASSERT_GE(chunk.size(), 2u) << what;
  EXPECT_EQ(chunk[1] >> 6, 0) << what << ": FLEVEL " << (chunk[1] >> 6) << ", not the fastest (level 1)";
}

/// libdeflate's allocations refused from construction to destruction
/// (libdeflate_set_memory_allocator: only while no compressor exists).
struct DeflateMemoryRefused {
  static void* refuse(std::size_t) { return nullptr; }
  DeflateMemoryRefused() { libdeflate_set_memory_allocator(refuse, std::free); }
  ~DeflateMemoryRefused() { libdeflate_set_memory_allocator(std::malloc, std::free); }
  DeflateMemoryRefused(const DeflateMemoryRefused&) = delete;
  DeflateMemoryRefused& operator=(const DeflateMemoryRefused&) = delete;
};

} // namespace

// Snapshot-like fields (one node, a row, 61 x 37, 401 x 401) and fields of
// random bits (one float, 1250 floats: 5000 bytes, libdeflate's smallest
// block; 257 x 131; 512 x 512, a megabyte in 16 or more stored blocks,
// whose stream is longer than the field by more than 64 bytes).
TEST(FieldCompressor, EachChunkIsOneZlibStreamOfTheShuffledFloatsAndNothingAfter) {
  for (const auto& [nx, ny] : {std::pair{1, 1}, std::pair{101, 1}, std::pair{61, 37}, std::pair{401, 401}}) {
    const std::vector<float> v = wave(nx, ny, 3);
    FieldCompressor c;
    expect_stream_of(c.compress(v), v, "wave " + std::to_string(nx) + " x " + std::to_string(ny));
  }
  for (const std::size_t n :
       {std::size_t{1}, std::size_t{1250}, std::size_t{257 * 131}, std::size_t{512 * 512}}) {
    const std::vector<float> v = random_bits(n, 7);
    FieldCompressor c;
    const std::vector<unsigned char> chunk = c.compress(v);
    EXPECT_GT(chunk.size(), 4 * n) << "random bits do not compress";
    expect_stream_of(chunk, v, "random bits, " + std::to_string(n) + " floats");
  }
}

// One FieldCompressor given incompressible fields that grow, then shrink,
// then grow past the largest: its kept output buffer must hold each stream
// (libdeflate fails where the space is short), so each chunk is still the
// whole stream of its field.
TEST(FieldCompressor, AKeptCompressorHoldsTheStreamOfEachLargerField) {
  FieldCompressor kept;
  unsigned seed = 1;
  for (const std::size_t n : {std::size_t{3}, std::size_t{1250}, std::size_t{1251}, std::size_t{20000},
                              std::size_t{5}, std::size_t{300000}, std::size_t{40}, std::size_t{300001}}) {
    const std::vector<float> v = random_bits(n, ++seed);
    expect_stream_of(kept.compress(v), v, "random bits, " + std::to_string(n) + " floats");
  }
}

// libdeflate cannot get memory for its compressor: compress() throws
// std::bad_alloc (what the recorder turns into a run closed incomplete),
// and once memory is to be had again the same FieldCompressor works.
TEST(FieldCompressor, LibdeflateRefusingMemoryIsBadAlloc) {
  const std::vector<float> v = wave(61, 37, 2);
  FieldCompressor c;
  {
    const DeflateMemoryRefused refused;
    EXPECT_THROW((void)c.compress(v), std::bad_alloc);
    EXPECT_THROW((void)indentlab::compress_snapshot(0.5, {"u"}, {v}), std::bad_alloc);
  }
  expect_stream_of(c.compress(v), v, "after memory came back");
}

// compress_snapshot is safe on any thread (snapshot_codec.hpp): four
// threads compressing snapshots at once each get the chunks one
// FieldCompressor makes of those fields alone, each the stream of its field.
TEST(CompressSnapshot, OnSeveralThreadsAtOnceEachGetsItsOwnFieldsChunks) {
  constexpr int kThreads = 4, kSnapshots = 6, kFields = 3;
  std::vector<std::vector<std::vector<float>>> fields(kThreads);
  std::vector<std::vector<std::vector<unsigned char>>> alone(kThreads);
  for (int t = 0; t < kThreads; ++t)
    for (int f = 0; f < kFields; ++f) {
      fields[t].push_back(f == 1 ? random_bits(257 * 131, static_cast<unsigned>(100 + t))
                                 : wave(257, 131, t + f));
      FieldCompressor c;
      alone[t].push_back(c.compress(fields[t].back()));
    }
  std::vector<std::vector<CompressedSnapshot>> made(kThreads);
  std::latch start(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      for (int s = 0; s < kSnapshots; ++s)
        made[t].push_back(indentlab::compress_snapshot(0.1 * s, {"a", "b", "c"}, fields[t]));
    });
  for (std::thread& th : threads)
    th.join();
  for (int t = 0; t < kThreads; ++t)
    for (int s = 0; s < kSnapshots; ++s) {
      ASSERT_EQ(made[t][s].chunks.size(), static_cast<std::size_t>(kFields));
      for (int f = 0; f < kFields; ++f) {
        const std::string what = "thread " + std::to_string(t) + ", snapshot " + std::to_string(s) +
                                 ", field " + std::to_string(f);
        EXPECT_TRUE(made[t][s].chunks[f] == alone[t][f]) << what;
        if (s == 0) expect_stream_of(made[t][s].chunks[f], fields[t][f], what);
      }
    }
}
