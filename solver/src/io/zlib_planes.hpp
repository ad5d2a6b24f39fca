#pragma once
/// @file zlib_planes.hpp
/// One zlib stream (RFC 1950) of a buffer whose first bytes go out stored
/// and the rest deflated by libdeflate (internal to solver/src/io/:
/// FieldCompressor's, for shuffled snapshot fields whose low byte planes
/// are incompressible: stored_planes.hpp).
///
/// The stream, for `bytes` bytes of which the first `stored` are stored
/// (0 < stored <= bytes):
///  - the zlib header 0x78 0x01 (RFC 1950, 2.2: CM 8, deflate; CINFO 7, a
///    32 KiB window; FLEVEL 0, "fastest", as libdeflate and zlib write at
///    level 1; no dictionary; FCHECK making 0x7801 a multiple of 31);
///  - the first `stored` bytes as stored blocks (RFC 1951, 3.2.4): each a
///    byte holding BFINAL and BTYPE 00 in its low three bits, then LEN and
///    NLEN (its one's complement), two bytes each, least significant
///    first, then LEN <= 65535 bytes. Every block is non-final but, when
///    stored == bytes, the last;
///  - the other bytes - stored as one raw deflate stream at the
///    compressor's level (libdeflate_deflate_compress), whose last block
///    is the stream's only one with BFINAL set. A stored block ends on a
///    byte boundary, so the deflate stream starts on one, as libdeflate
///    writes it; it refers to no byte before its own first (a decoder's
///    window may hold the stored bytes, and nothing needs them);
///  - the Adler-32 of all `bytes` bytes (RFC 1950, 8.2), most significant
///    byte first.
/// With stored == 0 the stream is exactly libdeflate_zlib_compress's.
///
/// The stream of a field whose leading planes are raw (LeadingPlanes,
/// stored_planes.hpp) is the same with the planes random between zero runs
/// in zero-run blocks (zero_run_block.hpp): each maximal group of such
/// planes in one block (RFC 1951, 3.2.7), the 9-bit literal the rarest of
/// their histogram; a stored block after one starts with its 3 header bits
/// where the block ended and pads to the byte boundary before LEN (3.2.4);
/// when the libdeflate stream follows a zero-run block, an empty stored
/// block (LEN 0, NLEN 0xffff, not final) brings it to the byte boundary.
/// Only the stream's last block is final: libdeflate's, or with nothing
/// deflated the last raw plane's (then padded to the byte boundary).

#include <cstddef>

struct libdeflate_compressor;

namespace indentlab {

struct LeadingPlanes;

/// Bytes the stream of `bytes` bytes, `stored` of them stored, can take at
/// most: libdeflate_zlib_compress_bound for stored == 0; otherwise 2 + 4
/// for the header and trailer, the stored bytes and 5 bytes a block of
/// 65535, and libdeflate_deflate_compress_bound of the rest.
std::size_t zlib_planes_bound(libdeflate_compressor* compressor, std::size_t bytes,
                              std::size_t stored) noexcept;

/// Writes the stream above of `in` (`bytes` bytes, the first `stored`
/// stored) to `out`, which has room for `capacity` bytes, and returns its
/// size; 0 when it does not fit (never within zlib_planes_bound).
/// Deterministic: the same bytes, `stored` and compression level give the
/// same stream.
std::size_t write_zlib_planes(libdeflate_compressor* compressor, const unsigned char* in, std::size_t bytes,
                              std::size_t stored, unsigned char* out, std::size_t capacity) noexcept;

/// Bytes the stream of the `n` floats' shuffled bytes with the leading
/// planes `raw` can take at most: the zlib frame, the stored planes and 5
/// bytes a block of 65535, zero_run_block_bound of each group of zero-run
/// planes, 5 for the aligning block, and libdeflate's bound of the rest
/// (libdeflate_zlib_compress_bound when nothing is raw).
std::size_t zlib_raw_planes_bound(libdeflate_compressor* compressor, std::size_t n,
                                  const LeadingPlanes& raw) noexcept;

/// Writes the stream above of the 4 n shuffled bytes at `in` with the
/// leading planes `raw` to `out` (room for `capacity` bytes) and returns
/// its size; 0 when it does not fit (never within zlib_raw_planes_bound).
/// With nothing raw, libdeflate_zlib_compress's stream. Deterministic.
std::size_t write_zlib_raw_planes(libdeflate_compressor* compressor, const unsigned char* in, std::size_t n,
                                  const LeadingPlanes& raw, unsigned char* out,
                                  std::size_t capacity) noexcept;

} // namespace indentlab
