/// @file test_stored_planes.cpp
/// FieldCompressor's chunks whose leading byte planes go out as stored
/// deflate blocks (src/io/stored_planes.hpp, src/io/zlib_planes.hpp),
/// against decoders that are not the code: zlib's own inflate must read
/// each chunk as one zlib stream, ending at the chunk's end, of the floats
/// shuffled by the shuffle's definition; HDF5's filters must read a run
/// file of such chunks back bit for bit, and h5py too. The stream's stored
/// blocks are parsed here from RFC 1951, 3.2.4, so that a test sees which
/// bytes went out stored and cannot pass on the whole-chunk path alone;
/// where nothing is stored the chunk must be libdeflate's zlib stream of
/// the whole at level 1, byte for byte.

#include "indentlab/output.hpp"
#include "indentlab/run_writer.hpp"
#include "indentlab/snapshot_codec.hpp"
#include "stored_planes.hpp"
#include "support/chunk_reference.hpp"
#include "support/scratch_dir.hpp"
#include "support/snapshot_read_back.hpp"
#include "support/stored_chunk.hpp"
#include "zlib_planes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include <libdeflate.h>
#define ZLIB_CONST
#include <zlib.h>

namespace fs = std::filesystem;
using indentlab::FieldCompressor;

namespace {

using indentlab::testing::axis;
using indentlab::testing::shuffled;
using indentlab::testing::whole_chunk;

/// A field the waves fill, of n nodes on rows of 256: smooth (a product of
/// slow sines) with noise of about 1e-6 of its size, so that its two low
/// mantissa bytes are next to random and the high two are not.
std::vector<float> filled(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> noise(-1e-9, 1e-9);
  std::vector<float> v(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double i = static_cast<double>(k % 256), j = static_cast<double>(k / 256);
    v[k] = static_cast<float>(1e-3 * std::sin(0.05 * i + seed) * std::cos(0.04 * j) + noise(gen));
  }
  return v;
}

/// Floats of the given bit patterns.
std::vector<float> of_bits(const std::vector<std::uint32_t>& bits) {
  std::vector<float> v(bits.size());
  std::memcpy(v.data(), bits.data(), 4 * bits.size());
  return v;
}

/// n floats whose lowest byte is random and the rest smooth (1.0 and a
/// mantissa byte that steps every 64 floats): plane 0 incompressible,
/// planes 1-3 runs.
std::vector<float> low_byte_random(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::vector<std::uint32_t> bits(n);
  for (std::size_t i = 0; i < n; ++i)
    bits[i] = 0x3f800000u | static_cast<std::uint32_t>(((i / 64) & 0x7f) << 8) | (gen() & 0xffu);
  return of_bits(bits);
}

/// n floats of uniformly random bit patterns: every plane incompressible.
std::vector<float> random_bits(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::vector<std::uint32_t> bits(n);
  for (std::uint32_t& b : bits)
    b = static_cast<std::uint32_t>(gen());
  return of_bits(bits);
}

/// The stream is one zlib stream (zlib checks the header, every block and
/// the Adler-32) inflating to exactly `want`, with no byte after it, and
/// its header says the fastest level (RFC 1950, 2.2: FLEVEL, the top two
/// bits of FLG, 0).
void expect_inflates_to(const std::vector<unsigned char>& stream, const std::vector<unsigned char>& want,
                        const std::string& what) {
  z_stream z{};
  ASSERT_EQ(inflateInit_(&z, ZLIB_VERSION, static_cast<int>(sizeof(z_stream))), Z_OK);
  std::vector<unsigned char> got(want.size() + 1);
  z.next_in = stream.data();
  z.avail_in = static_cast<uInt>(stream.size());
  z.next_out = got.data();
  z.avail_out = static_cast<uInt>(got.size());
  const int status = inflate(&z, Z_FINISH);
  got.resize(z.total_out);
  const uInt unread = z.avail_in;
  inflateEnd(&z);
  EXPECT_EQ(status, Z_STREAM_END) << what;
  EXPECT_EQ(unread, 0u) << what << ": bytes after the zlib stream";
  EXPECT_TRUE(got == want) << what << ": " << got.size() << " bytes inflated of " << want.size();
  ASSERT_GE(stream.size(), 2u) << what;
  EXPECT_EQ(stream[1] >> 6, 0) << what << ": FLEVEL not the fastest";
}

/// The stored blocks the stream opens with (RFC 1951, 3.2.3-3.2.4): from
/// the byte after the zlib header, each a byte with BFINAL in bit 0 and
/// BTYPE in bits 1-2 (00: stored), LEN and NLEN least significant byte
/// first, then LEN bytes; up to the first block of another type or the
/// final one. The bytes they hold go to *bytes.
struct StoredBlock {
  bool final;
  std::size_t len;
};
std::vector<StoredBlock> leading_stored_blocks(const std::vector<unsigned char>& stream,
                                               std::vector<unsigned char>* bytes) {
  std::vector<StoredBlock> blocks;
  std::size_t p = 2;
  while (p + 5 <= stream.size() && ((stream[p] >> 1) & 3) == 0) {
    const bool final = (stream[p] & 1) != 0;
    const std::size_t len = stream[p + 1] | (std::size_t{stream[p + 2]} << 8);
    const std::size_t nlen = stream[p + 3] | (std::size_t{stream[p + 4]} << 8);
    EXPECT_EQ(len ^ nlen, 0xffffu) << "NLEN is LEN's one's complement";
    if (p + 5 + len > stream.size()) break;
    bytes->insert(bytes->end(), stream.begin() + static_cast<std::ptrdiff_t>(p + 5),
                  stream.begin() + static_cast<std::ptrdiff_t>(p + 5 + len));
    blocks.push_back({final, len});
    p += 5 + len;
    if (final) break;
  }
  return blocks;
}

/// The chunk of `field`: inflated by zlib to the shuffle of the field; its
/// leading stored blocks hold exactly the first `planes` planes (n bytes
/// each), in blocks of 65535 but the last, final only when all four are
/// stored; with none stored, libdeflate's whole stream byte for byte.
void expect_chunk_stores(const std::vector<float>& field, std::size_t planes, const std::string& what) {
  const std::size_t n = field.size();
  const std::vector<unsigned char> want = shuffled(field);
  ASSERT_EQ(indentlab::leading_stored_planes(want.data(), n), planes) << what;
  FieldCompressor c;
  const std::vector<unsigned char> chunk = c.compress(field);
  expect_inflates_to(chunk, want, what);
  if (planes == 0) {
    EXPECT_TRUE(chunk == whole_chunk(want)) << what << ": not the whole-chunk stream";
    return;
  }
  std::vector<unsigned char> stored;
  const std::vector<StoredBlock> blocks = leading_stored_blocks(chunk, &stored);
  const std::size_t total = planes * n;
  ASSERT_EQ(blocks.size(), (total + 65534) / 65535) << what;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const bool last = b + 1 == blocks.size();
    EXPECT_EQ(blocks[b].len, last ? total - 65535 * b : 65535u) << what << ", block " << b;
    EXPECT_EQ(blocks[b].final, last && planes == 4) << what << ", block " << b;
  }
  EXPECT_TRUE(stored ==
              std::vector<unsigned char>(want.begin(), want.begin() + static_cast<std::ptrdiff_t>(total)))
      << what << ": the stored bytes are not the leading planes";
}

} // namespace

// The kinds of field: filled (two low planes stored), all zero (none),
// half zero (none stored: its two low planes are random up to one zero
// run, so they open the chunk in a dynamic-Huffman zero-run block,
// test_zero_run_planes.cpp), a random low byte only (one), a random second
// byte over a constant low one (none: only a prefix of planes is stored),
// random bits (all four, the last block final, nothing deflated).
TEST(StoredPlanes, EachKindOfFieldStoresItsIncompressibleLeadingPlanes) {
  expect_chunk_stores(filled(201 * 201, 1), 2, "filled 201 x 201");
  expect_chunk_stores(std::vector<float>(201 * 201, 0.0f), 0, "zero 201 x 201");
  std::vector<float> half = filled(201 * 201, 2);
  std::fill(half.begin() + 201 * 100, half.end(), 0.0f);
  const std::vector<unsigned char> half_chunk = FieldCompressor().compress(half);
  expect_inflates_to(half_chunk, shuffled(half), "half filled, half zero");
  EXPECT_EQ(indentlab::leading_stored_planes(shuffled(half).data(), half.size()), 0u);
  EXPECT_EQ((half_chunk[2] >> 1) & 3, 2) << "half filled, half zero: no zero-run block first (BTYPE 10)";
  expect_chunk_stores(low_byte_random(40000, 3), 1, "random low byte");
  std::vector<std::uint32_t> second(40000);
  std::mt19937 gen(4);
  for (std::uint32_t& b : second)
    b = 0x3f800000u | ((gen() & 0xffu) << 8);
  expect_chunk_stores(of_bits(second), 0, "random second byte, constant low byte");
  expect_chunk_stores(random_bits(40000, 5), 4, "random bits");
}

// Stored blocks hold at most 65535 bytes: stored prefixes just below, at
// and just above one and two blocks; planes one byte short of the shortest
// stored and at it; and tiny fields, deflated whole.
TEST(StoredPlanes, StoredBlocksSplitAt65535BytesAndTinyFieldsDeflateWhole) {
  for (const std::size_t n : {std::size_t{65534}, std::size_t{65535}, std::size_t{65536}})
    expect_chunk_stores(low_byte_random(n, 6), 1, "random low byte, n " + std::to_string(n));
  for (const std::size_t n : {std::size_t{32767}, std::size_t{65535}, std::size_t{65536}})
    expect_chunk_stores(filled(n, 7), 2, "filled, n " + std::to_string(n));
  const std::size_t shortest = indentlab::kMinStoredPlaneBytes;
  expect_chunk_stores(random_bits(shortest - 1, 8), 0, "random bits, a byte short of the shortest plane");
  expect_chunk_stores(random_bits(shortest, 8), 4, "random bits, the shortest plane");
  expect_chunk_stores(random_bits(16384, 9), 4, "random bits, 65536 bytes");
  for (const std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{3}}) {
    expect_chunk_stores(random_bits(n, 10), 0, "random bits, n " + std::to_string(n));
    expect_chunk_stores(filled(n, 10), 0, "filled, n " + std::to_string(n));
  }
}

// The assembly alone, for stored prefixes that are not whole planes: from
// one byte to all the bytes, across block boundaries, each stream within
// its bound and inflated by zlib to the bytes given. The bytes are runs of
// 100, which libdeflate never stores, so that the stored blocks the stream
// opens with are those asked for.
TEST(ZlibPlanes, AnyStoredPrefixIsOneZlibStreamWithinItsBound) {
  std::vector<unsigned char> bytes(280000);
  for (std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = static_cast<unsigned char>((i / 100) * 37);
  libdeflate_compressor* c = libdeflate_alloc_compressor(1);
  ASSERT_NE(c, nullptr);
  for (const std::size_t stored : {std::size_t{1}, std::size_t{65534}, std::size_t{65535}, std::size_t{65536},
                                   std::size_t{131071}, bytes.size() - 1000, bytes.size()}) {
    const std::size_t bound = indentlab::zlib_planes_bound(c, bytes.size(), stored);
    std::vector<unsigned char> out(bound);
    out.resize(indentlab::write_zlib_planes(c, bytes.data(), bytes.size(), stored, out.data(), out.size()));
    ASSERT_FALSE(out.empty()) << stored << " stored";
    expect_inflates_to(out, bytes, std::to_string(stored) + " stored");
    std::vector<unsigned char> held;
    std::size_t len = 0;
    for (const StoredBlock& b : leading_stored_blocks(out, &held))
      len += b.len;
    EXPECT_EQ(len, stored);
    // Too little room: no stream rather than a cut one.
    std::vector<unsigned char> short_of(out.size() - 1);
    EXPECT_EQ(
        indentlab::write_zlib_planes(c, bytes.data(), bytes.size(), stored, short_of.data(), short_of.size()),
        0u)
        << stored << " stored";
  }
  libdeflate_free_compressor(c);
}

// The same field gives the same chunk: from fresh compressors, and from a
// kept one between other fields (filled, random bits, zero).
TEST(StoredPlanes, ChunksAreDeterministic) {
  const std::vector<std::vector<float>> fields = {filled(201 * 201, 12), random_bits(20000, 13),
                                                  std::vector<float>(5000, 0.0f)};
  indentlab::testing::expect_same_chunk_from_fresh_and_kept_compressors(fields);
}

// A run file of chunks with stored planes (written as the recorder writes
// them: compress_snapshot, then H5Dwrite_chunk into datasets declaring
// shuffle and deflate): the chunk HDF5 stores is FieldCompressor's, and
// HDF5's filters and h5py read back the floats given, bit for bit.
TEST(StoredPlanes, Hdf5AndH5pyReadTheStoredPlanesBack) {
  constexpr int kNx = 201, kNy = 201;
  const indentlab::testing::ScratchDir dir("indentlab_stored_planes");
  const std::string path = (dir / "run.h5").string();
  const std::vector<std::string> names = {"u", "v", "sigma_yy"};
  const auto values = [&](int k) {
    std::vector<float> zero(kNx * kNy, 0.0f), half = filled(kNx * kNy, static_cast<unsigned>(20 + k));
    std::fill(half.begin() + kNx * 100, half.end(), 0.0f);
    return std::vector<std::vector<float>>{filled(kNx * kNy, static_cast<unsigned>(10 + k)), half, zero};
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
      FieldCompressor alone;
      EXPECT_TRUE(stored == alone.compress(given[f])) << what;
      const std::vector<float> back = r.read_snapshot(path, names[f], k);
      ASSERT_EQ(back.size(), given[f].size()) << what;
      EXPECT_EQ(std::memcmp(back.data(), given[f].data(), 4 * back.size()), 0) << what;
    }
    const std::vector<unsigned char> u = shuffled(given[0]);
    EXPECT_EQ(indentlab::leading_stored_planes(u.data(), given[0].size()), 2u) << "u holds stored planes";
  }
  indentlab::testing::expect_h5py_reads_snapshot_1_of_u(dir.path(), path, values(1)[0], kNx, kNy);
}
