/// @file io/zlib_planes.cpp
/// The zlib stream of raw bytes (stored, or zero-run coded) and a
/// libdeflate stream of the rest (zlib_planes.hpp, which gives the format).

#include "zlib_planes.hpp"

#include "stored_planes.hpp"
#include "zero_run_block.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include <libdeflate.h>

namespace indentlab {

namespace {

/// A stored block holds at most 65535 bytes: LEN is 16 bits (RFC 1951,
/// 3.2.4).
constexpr std::size_t kStoredBlockBytes = 65535;
/// Each stored block's header: the byte of BFINAL and BTYPE 00 (the other
/// five bits padding to the byte boundary), LEN and NLEN.
constexpr std::size_t kStoredHeaderBytes = 5;
/// The zlib header and the Adler-32 trailer (RFC 1950, 2.2).
constexpr std::size_t kZlibFrameBytes = 2 + 4;

std::size_t stored_blocks(std::size_t stored) noexcept {
  return (stored + kStoredBlockBytes - 1) / kStoredBlockBytes;
}

/// A run of the leading bytes that go out one way: stored, or in one
/// zero-run block.
struct Segment {
  bool zero_runs;
  std::size_t bytes;
};

/// The leading planes as segments, neighbouring planes of one kind joined.
std::size_t segments_of(const LeadingPlanes& raw, std::size_t n, Segment (&out)[4]) noexcept {
  std::size_t count = 0;
  for (std::size_t k = 0; k < raw.count; ++k) {
    if (count > 0 && out[count - 1].zero_runs == raw.zero_runs[k])
      out[count - 1].bytes += n;
    else
      out[count++] = {raw.zero_runs[k], n};
  }
  return count;
}

/// The room the raw segments take at most (the frame not counted), and
/// the aligning block after a last zero-run segment; `rare_count` the rare
/// literals in all the zero-run segments.
std::size_t raw_bound(const Segment* segments, std::size_t count, bool rest,
                      std::size_t rare_count) noexcept {
  std::size_t bound = 0;
  for (std::size_t s = 0; s < count; ++s)
    bound += segments[s].zero_runs
                 ? zero_run_block_bound(segments[s].bytes, rare_count)
                 : segments[s].bytes + kStoredHeaderBytes * stored_blocks(segments[s].bytes);
  if (count > 0 && segments[count - 1].zero_runs && rest) bound += kStoredHeaderBytes;
  return bound;
}

/// A stored block of `len` bytes (RFC 1951, 3.2.3-3.2.4) from the writer's
/// bit position: BFINAL, BTYPE 00, padding to the byte boundary, then LEN
/// and NLEN (its one's complement) least significant byte first (3.1.1),
/// then the bytes. Returns where the next byte goes.
unsigned char* put_stored(BitWriter& w, const unsigned char* in, std::size_t len, bool final) noexcept {
  w.put(final ? 1u : 0u, 3);
  unsigned char* p = w.align();
  *p++ = static_cast<unsigned char>(len & 0xff);
  *p++ = static_cast<unsigned char>(len >> 8);
  *p++ = static_cast<unsigned char>(~len & 0xff);
  *p++ = static_cast<unsigned char>((~len >> 8) & 0xff);
  if (len > 0) std::memcpy(p, in, len);
  return p + len;
}

/// The stream of `bytes` bytes whose leading ones go out as `segments`
/// (the rest deflated), in `out` of `capacity` bytes; 0 if it does not fit.
std::size_t write_stream(libdeflate_compressor* compressor, const unsigned char* in, std::size_t bytes,
                         const Segment* segments, std::size_t count, unsigned char rare,
                         std::size_t rare_count, unsigned char* out, std::size_t capacity) noexcept {
  std::size_t raw = 0;
  for (std::size_t s = 0; s < count; ++s)
    raw += segments[s].bytes;
  if (raw > bytes || capacity < kZlibFrameBytes + raw_bound(segments, count, raw < bytes, rare_count))
    return 0;
  unsigned char* p = out;
  // RFC 1950, 2.2: CMF 0x78 (deflate, 32 KiB window), FLG 0x01 (FLEVEL 0,
  // no dictionary, (0x78 * 256 + 0x01) % 31 == 0).
  *p++ = 0x78;
  *p++ = 0x01;
  // One writer across the segments: a stored block after a zero-run block
  // starts its header bits where that block ended.
  BitWriter w(p);
  std::size_t done = 0;
  for (std::size_t s = 0; s < count; ++s) {
    const std::size_t end = done + segments[s].bytes;
    if (segments[s].zero_runs) {
      write_zero_run_block(w, in + done, segments[s].bytes, rare, end == bytes);
      done = end;
      continue;
    }
    for (; done < end;) {
      const std::size_t len = std::min(kStoredBlockBytes, end - done);
      p = put_stored(w, in + done, len, done + len == bytes);
      w = BitWriter(p);
      done += len;
    }
  }
  if (segments[count - 1].zero_runs) {
    // The libdeflate stream starts on a byte boundary: an empty stored
    // block, not final, pads to it; with nothing after, the padding alone.
    p = done < bytes ? put_stored(w, in, 0, false) : w.align();
  }
  if (done < bytes) {
    // The rest as one raw deflate stream, from the byte boundary, its own
    // last block final; room kept for the trailer.
    const std::size_t room = capacity - static_cast<std::size_t>(p - out) - 4;
    const std::size_t size = libdeflate_deflate_compress(compressor, in + done, bytes - done, p, room);
    if (size == 0) return 0;
    p += size;
  }
  // RFC 1950, 2.2 and 8.2: the Adler-32 of the uncompressed bytes, most
  // significant byte first.
  const std::uint32_t adler = libdeflate_adler32(1, in, bytes);
  *p++ = static_cast<unsigned char>(adler >> 24);
  *p++ = static_cast<unsigned char>(adler >> 16);
  *p++ = static_cast<unsigned char>(adler >> 8);
  *p++ = static_cast<unsigned char>(adler);
  return static_cast<std::size_t>(p - out);
}

} // namespace

std::size_t zlib_planes_bound(libdeflate_compressor* compressor, std::size_t bytes,
                              std::size_t stored) noexcept {
  if (stored == 0) return libdeflate_zlib_compress_bound(compressor, bytes);
  const std::size_t rest = bytes - stored;
  return kZlibFrameBytes + stored + kStoredHeaderBytes * stored_blocks(stored) +
         (rest > 0 ? libdeflate_deflate_compress_bound(compressor, rest) : 0);
}

std::size_t write_zlib_planes(libdeflate_compressor* compressor, const unsigned char* in, std::size_t bytes,
                              std::size_t stored, unsigned char* out, std::size_t capacity) noexcept {
  if (stored == 0) return libdeflate_zlib_compress(compressor, in, bytes, out, capacity);
  const Segment segment{false, stored};
  return write_stream(compressor, in, bytes, &segment, 1, 0, 0, out, capacity);
}

std::size_t zlib_raw_planes_bound(libdeflate_compressor* compressor, std::size_t n,
                                  const LeadingPlanes& raw) noexcept {
  const std::size_t bytes = 4 * n, rest = bytes - raw.count * n;
  if (raw.count == 0) return libdeflate_zlib_compress_bound(compressor, bytes);
  Segment segments[4];
  const std::size_t count = segments_of(raw, n, segments);
  const std::size_t rare_count = raw.histogram[rarest_literal(raw.histogram)];
  return kZlibFrameBytes + raw_bound(segments, count, rest > 0, rare_count) +
         (rest > 0 ? libdeflate_deflate_compress_bound(compressor, rest) : 0);
}

std::size_t write_zlib_raw_planes(libdeflate_compressor* compressor, const unsigned char* in, std::size_t n,
                                  const LeadingPlanes& raw, unsigned char* out,
                                  std::size_t capacity) noexcept {
  if (raw.count == 0) return libdeflate_zlib_compress(compressor, in, 4 * n, out, capacity);
  Segment segments[4];
  const std::size_t count = segments_of(raw, n, segments);
  const unsigned char rare = rarest_literal(raw.histogram);
  return write_stream(compressor, in, 4 * n, segments, count, rare, raw.histogram[rare], out, capacity);
}

} // namespace indentlab
