/// @file test_zero_run_planes.cpp
/// FieldCompressor's chunks whose leading byte planes are random stretches
/// between zero runs (src/io/stored_planes.hpp) and go out in a zero-run
/// block of our own (src/io/zero_run_block.hpp), against decoders that are
/// not the code: zlib's own inflate must read each chunk as one zlib
/// stream, ending at the chunk's end, of the floats shuffled by the
/// shuffle's definition; HDF5's filters and h5py must read a run file of
/// such chunks back bit for bit. zlib's inflate is stopped at every block
/// boundary (Z_BLOCK) and each block's header bits are read here (RFC 1951,
/// 3.2.3), so that a test sees which blocks hold which bytes and cannot
/// pass on the stored or the whole-chunk path alone.

#include "indentlab/output.hpp"
#include "indentlab/run_writer.hpp"
#include "indentlab/snapshot_codec.hpp"
#include "support/chunk_reference.hpp"
#include "support/scratch_dir.hpp"
#include "support/snapshot_read_back.hpp"
#include "support/stored_chunk.hpp"
#include "zero_run_block.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

#include <libdeflate.h>
#define ZLIB_CONST
#include <zlib.h>

namespace fs = std::filesystem;
using indentlab::FieldCompressor;
using indentlab::kMinZeroRun;

namespace {

using indentlab::testing::axis;
using indentlab::testing::shuffled;
using indentlab::testing::whole_chunk;

using Plane = std::vector<unsigned char>;

/// n random bytes of 1-255 (no zero, so that the only zero runs are those
/// put in), with zeros at each [start, start + length) of `runs`.
Plane plane_with_runs(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& runs,
                      unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> byte(1, 255);
  Plane p(n);
  for (unsigned char& b : p)
    b = static_cast<unsigned char>(byte(gen));
  for (const auto& [start, length] : runs)
    std::fill(p.begin() + static_cast<std::ptrdiff_t>(start),
              p.begin() + static_cast<std::ptrdiff_t>(start + length), 0);
  return p;
}

/// n random bytes of 0-255: a plane stored whole.
Plane random_plane(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  Plane p(n);
  for (unsigned char& b : p)
    b = static_cast<unsigned char>(gen() & 0xffu);
  return p;
}

/// A smooth plane (a byte that steps every 64 floats): deflated.
Plane smooth_plane(std::size_t n, unsigned char top) {
  Plane p(n);
  for (std::size_t i = 0; i < n; ++i)
    p[i] = static_cast<unsigned char>(top | ((i / 64) & 0x3f));
  return p;
}

/// The floats whose byte j is planes[j] (little-endian floats: byte 0 the
/// lowest of the mantissa), and the shuffle of them by its definition
/// (H5Zshuffle.c: byte j of float i at j * n + i).
std::vector<float> field_of(const std::vector<Plane>& planes) {
  const std::size_t n = planes[0].size();
  std::vector<float> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t bits = planes[0][i] | (std::uint32_t{planes[1][i]} << 8) |
                               (std::uint32_t{planes[2][i]} << 16) | (std::uint32_t{planes[3][i]} << 24);
    std::memcpy(&v[i], &bits, 4);
  }
  return v;
}

/// One deflate block as zlib's inflate found it: BTYPE (0 stored, 1 fixed,
/// 2 dynamic Huffman codes), BFINAL, the bytes it inflates to, and the bits
/// from its header to the end of its end-of-block code or data.
struct Block {
  int type;
  bool final;
  std::size_t bytes;
  std::size_t bits;
};

/// The stream inflated by zlib a block at a time (Z_BLOCK: inflate returns
/// at each block boundary with the unused bits of the last byte it took in
/// data_type), each block's header read from the stream at the bit where
/// it starts. Checks that the stream ends in Z_STREAM_END at its last byte
/// and inflates to `want`.
std::vector<Block> inflate_blocks(const std::vector<unsigned char>& stream,
                                  const std::vector<unsigned char>& want, const std::string& what) {
  std::vector<Block> blocks;
  z_stream z{};
  EXPECT_EQ(inflateInit_(&z, ZLIB_VERSION, static_cast<int>(sizeof(z_stream))), Z_OK);
  std::vector<unsigned char> got(want.size() + 1);
  z.next_in = stream.data();
  z.avail_in = static_cast<uInt>(stream.size());
  z.next_out = got.data();
  z.avail_out = static_cast<uInt>(got.size());
  int status = Z_OK;
  std::size_t start_bit = 0, start_out = 0;
  bool in_block = false;
  while (status == Z_OK) {
    status = inflate(&z, Z_BLOCK);
    if (status != Z_OK) break;
    EXPECT_NE(z.data_type & 128, 0) << what << ": inflate stopped inside a block";
    if ((z.data_type & 128) == 0) break;
    EXPECT_LT(z.data_type & 63, 8) << what;
    const std::size_t bit = 8 * z.total_in - static_cast<std::size_t>(z.data_type & 7);
    if (in_block) {
      blocks.back().bytes = z.total_out - start_out;
      blocks.back().bits = bit - start_bit;
      in_block = false;
      // After the final block inflate stops once more, before the trailer.
      if (blocks.back().final) continue;
    }
    // The next block's header: BFINAL, then BTYPE, least significant bit
    // first (3.1.1, 3.2.3).
    const auto bit_at = [&](std::size_t k) { return (stream[(bit + k) / 8] >> ((bit + k) % 8)) & 1; };
    if ((bit + 3) / 8 + 1 > stream.size()) break;
    blocks.push_back({bit_at(1) | (bit_at(2) << 1), bit_at(0) != 0, 0, 0});
    start_bit = bit;
    start_out = z.total_out;
    in_block = true;
  }
  EXPECT_FALSE(in_block) << what << ": the last block did not end";
  got.resize(z.total_out);
  EXPECT_EQ(status, Z_STREAM_END) << what;
  EXPECT_EQ(z.avail_in, 0u) << what << ": bytes after the zlib stream";
  EXPECT_TRUE(got == want) << what << ": " << got.size() << " bytes inflated of " << want.size();
  inflateEnd(&z);
  return blocks;
}

/// The bits a zero-run block of these planes may take at most if its runs
/// of kMinZeroRun and more are coded as matches: 8 bits a byte outside
/// them and one more for each byte of the rarest nonzero value there (the
/// 9-bit literal), for a run its literal 0, 11 bits a 258 bytes and 21 for
/// the rest, and 320 for the header and the end of block. A block of
/// literals alone takes about 8 bits a zero of the runs more.
std::size_t match_coded_bits(const std::vector<Plane>& planes) {
  std::size_t bits = 320;
  std::vector<std::size_t> count(256, 0);
  for (const Plane& p : planes)
    for (std::size_t i = 0; i < p.size();) {
      std::size_t run = 0;
      while (i + run < p.size() && p[i + run] == 0)
        ++run;
      if (run >= kMinZeroRun) {
        bits += 8 + 11 * ((run - 1) / 258) + 21;
        i += run;
      } else if (run > 0) {
        bits += 8 * run;
        count[0] += run;
        i += run;
      } else {
        bits += 8;
        ++count[p[i++]];
      }
    }
  return bits + *std::min_element(count.begin() + 1, count.end());
}

/// The chunk of the field of `planes`, whose first `zero_run_planes` are
/// random between zero runs and the rest not raw: one dynamic-Huffman block
/// of those planes' bytes, not final, within match_coded_bits; an empty
/// stored block; then libdeflate's blocks of the rest, only the last final.
/// Returns the zero-run block's length in bits.
std::size_t expect_zero_run_chunk(const std::vector<Plane>& planes, std::size_t zero_run_planes,
                                  const std::string& what) {
  const std::vector<float> field = field_of(planes);
  const std::vector<unsigned char> want = shuffled(field);
  FieldCompressor c;
  const std::vector<unsigned char> chunk = c.compress(field);
  const std::vector<Block> blocks = inflate_blocks(chunk, want, what);
  if (blocks.size() < 3) {
    ADD_FAILURE() << what << ": " << blocks.size() << " blocks";
    return 0;
  }
  const std::size_t n = planes[0].size();
  EXPECT_EQ(blocks[0].type, 2) << what << ": the first block is not the zero-run block";
  EXPECT_FALSE(blocks[0].final) << what;
  EXPECT_EQ(blocks[0].bytes, zero_run_planes * n) << what;
  EXPECT_LE(blocks[0].bits,
            match_coded_bits(std::vector<Plane>(
                planes.begin(), planes.begin() + static_cast<std::ptrdiff_t>(zero_run_planes))))
      << what << ": the zero runs are not coded as matches";
  EXPECT_EQ(blocks[1].type, 0) << what << ": no aligning stored block";
  EXPECT_EQ(blocks[1].bytes, 0u) << what;
  EXPECT_FALSE(blocks[1].final) << what;
  for (std::size_t b = 2; b < blocks.size(); ++b)
    EXPECT_EQ(blocks[b].final, b + 1 == blocks.size()) << what << ", block " << b;
  return blocks[0].bits;
}

/// A plane of n bytes with a run of 700 zeros every 4000 from 1000 on (the
/// rest of a row and the next row's start, as at d/400: too many repeats
/// to be stored whole), and the run given.
Plane plane_and_run(std::size_t n, std::size_t start, std::size_t length, unsigned seed) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t at = 1000; at + 700 <= n; at += 4000)
    runs.emplace_back(at, 700);
  runs.emplace_back(start, length);
  return plane_with_runs(n, runs, seed);
}

} // namespace

// Zero runs of every length that matters to the coding (shorter than
// kMinZeroRun: literals; kMinZeroRun and one more: one short match; 257,
// 258, 259: the longest match and its remainders; 65535 and more: past a
// stored block's and a 16-bit length) at the start, the middle and the
// end of planes 0 and 1, each chunk one zero-run block inflated by zlib.
TEST(ZeroRunPlanes, RunsOfEveryLengthAtTheStartMiddleAndEnd) {
  const std::size_t n = 90000;
  for (const std::size_t length : {std::size_t{1}, kMinZeroRun - 1, kMinZeroRun, kMinZeroRun + 1,
                                   std::size_t{257}, std::size_t{258}, std::size_t{259}, std::size_t{65536}})
    for (const std::size_t start : {std::size_t{0}, n / 2 - length / 2, n - length}) {
      const std::string what = "run of " + std::to_string(length) + " at " + std::to_string(start);
      const auto seed = static_cast<unsigned>(length + start);
      expect_zero_run_chunk({plane_and_run(n, start, length, seed), plane_and_run(n, start, length, seed + 1),
                             smooth_plane(n, 0x00), smooth_plane(n, 0x3f)},
                            2, what);
    }
}

// The zero-run block ends at every bit of a byte before the aligning
// stored block: each run of 259 zeros (the literal 0 and one match of 258,
// 19 bits) moves its end by 3 bits and the stretches' rarest value by
// what it takes out of them; up to 24 such runs are tried until every
// residue has been seen.
TEST(ZeroRunPlanes, TheBlockEndsAtEveryBitOfAByte) {
  const std::size_t n = 80000;
  std::set<std::size_t> residues;
  for (std::size_t extra = 0; extra < 24 && residues.size() < 8; ++extra) {
    std::vector<std::pair<std::size_t, std::size_t>> runs = {{5000, 700}};
    for (std::size_t k = 0; k < extra; ++k)
      runs.emplace_back(8000 + 2000 * k, 259);
    const std::size_t bits = expect_zero_run_chunk(
        {plane_with_runs(n, runs, 40), smooth_plane(n, 0x00), smooth_plane(n, 0x40), smooth_plane(n, 0x3f)},
        1, std::to_string(extra) + " runs of 259");
    residues.insert(bits % 8);
  }
  EXPECT_EQ(residues.size(), 8u) << "the block's end did not fall on every bit of a byte";
}

// The zero-run block among stored blocks: after a plane stored whole (the
// block starts on the byte boundary the stored block ended on), before a
// plane stored whole (whose first stored block's header starts where the
// zero-run block ended), and with all four planes raw (the zero-run block
// or the last stored block final, nothing deflated).
TEST(ZeroRunPlanes, ZeroRunBlocksBetweenStoredBlocks) {
  const std::size_t n = 70000;
  const Plane runs0 = plane_and_run(n, 100, 300, 50), runs1 = plane_and_run(n, 9000, 5, 51);
  const auto blocks_of = [](const std::vector<Plane>& planes, const std::string& what) {
    const std::vector<float> field = field_of(planes);
    FieldCompressor c;
    return inflate_blocks(c.compress(field), shuffled(field), what);
  };
  std::vector<Block> b = blocks_of({random_plane(n, 52), runs1, smooth_plane(n, 0), smooth_plane(n, 0x3f)},
                                   "stored, zero runs, deflated");
  ASSERT_GE(b.size(), 5u);
  EXPECT_TRUE(b[0].type == 0 && b[0].bytes == 65535 && b[1].type == 0 && b[1].bytes == n - 65535);
  EXPECT_TRUE(b[2].type == 2 && b[2].bytes == n && !b[2].final);
  EXPECT_TRUE(b[3].type == 0 && b[3].bytes == 0 && !b[3].final);
  EXPECT_TRUE(b.back().final && !b[b.size() - 2].final);
  b = blocks_of({runs0, random_plane(n, 53), smooth_plane(n, 0), smooth_plane(n, 0x3f)},
                "zero runs, stored, deflated");
  ASSERT_GE(b.size(), 4u);
  EXPECT_TRUE(b[0].type == 2 && b[0].bytes == n && !b[0].final);
  EXPECT_TRUE(b[1].type == 0 && b[1].bytes == 65535 && b[2].type == 0 && b[2].bytes == n - 65535);
  EXPECT_TRUE(b[3].type != 0 && b.back().final && !b[2].final);
  b = blocks_of({runs0, runs1, plane_and_run(n, 30000, 1000, 54), plane_and_run(n, 60000, 2, 55)},
                "all zero runs");
  ASSERT_EQ(b.size(), 1u);
  EXPECT_TRUE(b[0].type == 2 && b[0].final && b[0].bytes == 4 * n);
  b = blocks_of({runs0, runs1, random_plane(n, 56), random_plane(n, 57)},
                "zero runs, then stored to the end");
  ASSERT_EQ(b.size(), 4u);
  EXPECT_TRUE(b[0].type == 2 && b[0].bytes == 2 * n && !b[0].final);
  EXPECT_TRUE(b[1].type == 0 && !b[1].final && b[3].type == 0 && b[3].final);
  EXPECT_EQ(b[1].bytes + b[2].bytes + b[3].bytes, 2 * n);
}

// Where the leading plane is not random between zero runs the chunk is
// libdeflate's whole stream, byte for byte: an all-zero plane 0 (before a
// part-zero plane 1), planes too short to qualify (one byte short of the
// shortest outside the runs, and tiny fields), a plane whose stretches
// repeat (a byte that steps), and one with only runs shorter than
// kMinZeroRun (then it is random whole: stored, not zero-run coded).
TEST(ZeroRunPlanes, PlanesThatDoNotQualifyKeepTodaysStream) {
  const std::size_t n = 40000;
  const auto expect_whole = [](const std::vector<Plane>& planes, const std::string& what) {
    const std::vector<float> field = field_of(planes);
    FieldCompressor c;
    const std::vector<unsigned char> chunk = c.compress(field);
    const std::vector<unsigned char> want = shuffled(field);
    inflate_blocks(chunk, want, what);
    EXPECT_TRUE(chunk == whole_chunk(want)) << what << ": not the whole-chunk stream";
  };
  expect_whole({Plane(n, 0), plane_and_run(n, 0, 10, 60), smooth_plane(n, 0), smooth_plane(n, 0x3f)},
               "all-zero plane 0");
  expect_whole({Plane(n, 0), Plane(n, 0), Plane(n, 0), Plane(n, 0)}, "all zero");
  const std::size_t shortest = 8192;
  expect_whole({plane_with_runs(shortest + 700 - 1, {{100, 700}}, 61), smooth_plane(shortest + 699, 0),
                smooth_plane(shortest + 699, 0), smooth_plane(shortest + 699, 0x3f)},
               "a byte short of the shortest stretches");
  expect_zero_run_chunk({plane_with_runs(shortest + 700, {{100, 700}}, 61), smooth_plane(shortest + 700, 0),
                         smooth_plane(shortest + 700, 0), smooth_plane(shortest + 700, 0x3f)},
                        1, "the shortest stretches");
  Plane stepping = smooth_plane(n, 0x40);
  std::fill(stepping.begin() + 1000, stepping.begin() + 2000, 0);
  expect_whole({stepping, smooth_plane(n, 0), smooth_plane(n, 0), smooth_plane(n, 0x3f)},
               "stretches that repeat");
  for (const std::size_t tiny : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{700}})
    expect_whole(
        {plane_with_runs(tiny, {{0, (tiny + 1) / 2}}, 62), Plane(tiny, 0), Plane(tiny, 0), Plane(tiny, 1)},
        "tiny field of " + std::to_string(tiny));
  const std::vector<float> short_runs =
      field_of({plane_with_runs(n, {{10, 3}, {5000, 1}}, 63), smooth_plane(n, 0), smooth_plane(n, 0),
                smooth_plane(n, 0x3f)});
  FieldCompressor c;
  const std::vector<Block> b =
      inflate_blocks(c.compress(short_runs), shuffled(short_runs), "short runs only");
  ASSERT_FALSE(b.empty());
  EXPECT_TRUE(b[0].type == 0 && b[0].bytes == n) << "short runs only: plane 0 not stored whole";
}

// The same field gives the same chunk: from fresh compressors, and from a
// kept one between other fields.
TEST(ZeroRunPlanes, ChunksAreDeterministic) {
  const std::size_t n = 30000;
  const std::vector<std::vector<float>> fields = {
      field_of({plane_and_run(n, 0, 259, 70), plane_and_run(n, n - 5, 5, 71), smooth_plane(n, 0),
                smooth_plane(n, 0x3f)}),
      field_of({random_plane(n, 72), random_plane(n, 73), random_plane(n, 74), random_plane(n, 75)}),
      std::vector<float>(5000, 0.0f)};
  indentlab::testing::expect_same_chunk_from_fresh_and_kept_compressors(fields);
}

// A run file of chunks with zero-run planes (written as the recorder writes
// them: compress_snapshot, then H5Dwrite_chunk into datasets declaring
// shuffle and deflate): the chunk HDF5 stores is FieldCompressor's and
// holds a zero-run block, and HDF5's filters and h5py read back the
// floats given, bit for bit.
TEST(ZeroRunPlanes, Hdf5AndH5pyReadTheZeroRunPlanesBack) {
  constexpr int kNx = 201, kNy = 201;
  constexpr std::size_t n = kNx * kNy;
  const indentlab::testing::ScratchDir dir("indentlab_zero_runs");
  const std::string path = (dir / "run.h5").string();
  const std::vector<std::string> names = {"u", "v"};
  const auto values = [&](int k) {
    const auto seed = static_cast<unsigned>(80 + 4 * k);
    return std::vector<std::vector<float>>{
        field_of({plane_and_run(n, 0, 300, seed), plane_and_run(n, n - 259, 259, seed + 1),
                  smooth_plane(n, 0), smooth_plane(n, 0x3f)}),
        field_of({plane_and_run(n, n / 2, 20000, seed + 2), smooth_plane(n, 0), smooth_plane(n, 0),
                  smooth_plane(n, 0x3f)})};
  };
  {
    indentlab::RunWriter w(path, R"({"grid":{"dx":0.01}})", {{"grid.dx", 0.01}}, axis(kNx), axis(kNy));
    for (int k = 0; k < 2; ++k)
      w.append_snapshot(indentlab::compress_snapshot(0.5 * k, names, values(k)));
    w.finish("{}", true, 2);
  }
  const indentlab::RunFile r = indentlab::read_run_file(path);
  ASSERT_EQ(r.snapshot_t.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const std::vector<std::vector<float>> given = values(k);
    for (std::size_t f = 0; f < names.size(); ++f) {
      const std::string what = names[f] + " " + std::to_string(k);
      std::uint32_t mask = 99;
      const auto stored = indentlab::testing::stored_chunk(path, names[f], k, mask);
      EXPECT_EQ(mask, 0u) << what;
      const std::vector<Block> blocks = inflate_blocks(stored, shuffled(given[f]), what);
      ASSERT_FALSE(blocks.empty()) << what;
      EXPECT_EQ(blocks[0].type, 2) << what << ": no zero-run block";
      const std::vector<float> back = r.read_snapshot(path, names[f], k);
      ASSERT_EQ(back.size(), given[f].size()) << what;
      EXPECT_EQ(std::memcmp(back.data(), given[f].data(), 4 * back.size()), 0) << what;
    }
  }
  indentlab::testing::expect_h5py_reads_snapshot_1_of_u(dir.path(), path, values(1)[0], kNx, kNy);
}
