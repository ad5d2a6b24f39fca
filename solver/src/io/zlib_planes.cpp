/// @file io/zlib_planes.cpp
/// The zlib stream of stored bytes and a libdeflate stream of the rest
/// (zlib_planes.hpp, which gives the format).

#include "zlib_planes.hpp"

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
  const std::size_t framed = kZlibFrameBytes + stored + kStoredHeaderBytes * stored_blocks(stored);
  if (stored > bytes || capacity < framed) return 0;
  unsigned char* p = out;
  // RFC 1950, 2.2: CMF 0x78 (deflate, 32 KiB window), FLG 0x01 (FLEVEL 0,
  // no dictionary, (0x78 * 256 + 0x01) % 31 == 0).
  *p++ = 0x78;
  *p++ = 0x01;
  for (std::size_t done = 0; done < stored;) {
    const std::size_t len = std::min(kStoredBlockBytes, stored - done);
    const bool final = done + len == bytes;
    // RFC 1951, 3.2.3-3.2.4: BFINAL in bit 0, BTYPE 00 in bits 1-2, the
    // rest of the byte skipped; then LEN and NLEN, least significant byte
    // first (3.1.1).
    *p++ = final ? 1 : 0;
    *p++ = static_cast<unsigned char>(len & 0xff);
    *p++ = static_cast<unsigned char>(len >> 8);
    *p++ = static_cast<unsigned char>(~len & 0xff);
    *p++ = static_cast<unsigned char>((~len >> 8) & 0xff);
    std::memcpy(p, in + done, len);
    p += len;
    done += len;
  }
  if (stored < bytes) {
    // The rest as one raw deflate stream, from the byte boundary the last
    // stored block ended on, its own last block final; room kept for the
    // trailer.
    const std::size_t room = capacity - static_cast<std::size_t>(p - out) - 4;
    const std::size_t size = libdeflate_deflate_compress(compressor, in + stored, bytes - stored, p, room);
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

} // namespace indentlab
