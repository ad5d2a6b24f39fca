/// @file io/snapshot_codec.cpp
/// Snapshots compressed away from the writer's thread (compress_snapshot in
/// snapshot_codec.hpp): the bytes HDF5's own filters would store, made without HDF5
/// (docs/engineering/output.md, "Who compresses").

#include "indentlab/snapshot_codec.hpp"
#include "indentlab/error.hpp"

#include <algorithm>
#include <climits>
#include <cstring>
#include <new>
#include <utility>

#include <zlib.h>

namespace indentlab {

void shuffle4(const float* src, std::size_t n, unsigned char* out) noexcept {
  // Four output streams, one pass over the input (the compiler vectorises
  // it: about 0.09 ms a 2.57 MB field into a buffer already written once).
  unsigned char* __restrict p0 = out;
  unsigned char* __restrict p1 = out + n;
  unsigned char* __restrict p2 = out + 2 * n;
  unsigned char* __restrict p3 = out + 3 * n;
  const unsigned char* __restrict bytes = reinterpret_cast<const unsigned char*>(src);
  for (std::size_t i = 0; i < n; ++i) {
    p0[i] = bytes[4 * i];
    p1[i] = bytes[4 * i + 1];
    p2[i] = bytes[4 * i + 2];
    p3[i] = bytes[4 * i + 3];
  }
}

namespace {

/// Ends a deflate stream however its scope is left.
struct DeflateEnd {
  z_stream* z;
  ~DeflateEnd() { deflateEnd(z); }
};

[[noreturn]] void zlib_failed(int status) {
  if (status == Z_MEM_ERROR) throw std::bad_alloc();
  throw IoError("compressing a snapshot: zlib error " + std::to_string(status));
}

} // namespace

std::vector<unsigned char> FieldCompressor::compress(const std::vector<float>& field) {
  const std::size_t bytes = 4 * field.size();
  if (shuffled_size_ < bytes) {
    shuffled_.reset();
    shuffled_size_ = 0;
    shuffled_ = std::make_unique_for_overwrite<unsigned char[]>(bytes);
    shuffled_size_ = bytes;
  }
  shuffle4(field.data(), field.size(), shuffled_.get());
  // compress2 (zlib's compress.c) as H5Zdeflate.c calls it: deflateInit at
  // the level, the input given in pieces of at most UINT_MAX bytes, Z_FINISH
  // with the last one. The output goes into a buffer kept from the last
  // field, grown when full: deflate's bytes do not depend on where its
  // output space runs out (what it cannot write waits in its own buffer).
  z_stream z{};
  const int init = deflateInit(&z, 1);
  if (init != Z_OK) zlib_failed(init);
  const DeflateEnd end{&z};
  std::size_t left = bytes;
  z.next_in = shuffled_.get();
  z.avail_in = 0;
  z.avail_out = 0;
  for (;;) {
    if (z.avail_out == 0) {
      const std::size_t used = z.total_out;
      if (used == deflated_size_) {
        // An eighth of the field to start with, then a quarter more each
        // time, up to compressBound (deflate's output never exceeds it; the
        // 4096 only keeps the loop going if it did): at most the larger of
        // an eighth of the field and 1.25 times its compressed size.
        const std::size_t bound = compressBound(static_cast<uLong>(bytes));
        const std::size_t step =
            std::min(bound, std::max({deflated_size_ + deflated_size_ / 4, bytes / 8, std::size_t{64}}));
        const std::size_t grown = std::max(step, used + 4096 * (step <= used));
        auto bigger = std::make_unique_for_overwrite<unsigned char[]>(grown);
        if (used > 0) std::memcpy(bigger.get(), deflated_.get(), used);
        deflated_ = std::move(bigger);
        deflated_size_ = grown;
      }
      z.next_out = deflated_.get() + used;
      z.avail_out = static_cast<uInt>(std::min<std::size_t>(deflated_size_ - used, UINT_MAX));
    }
    if (z.avail_in == 0) {
      z.avail_in = static_cast<uInt>(std::min<std::size_t>(left, UINT_MAX));
      left -= z.avail_in;
    }
    const int status = deflate(&z, left > 0 ? Z_NO_FLUSH : Z_FINISH);
    if (status == Z_STREAM_END) break;
    if (status != Z_OK) zlib_failed(status);
  }
  return std::vector<unsigned char>(deflated_.get(), deflated_.get() + z.total_out);
}

CompressedSnapshot compress_snapshot(double t, std::vector<std::string> names,
                                     std::vector<std::vector<float>> values) {
  CompressedSnapshot out;
  out.t = t;
  out.names = std::move(names);
  out.values = std::move(values);
  out.chunks.reserve(out.values.size());
  FieldCompressor compressor;
  for (const auto& v : out.values)
    out.chunks.push_back(compressor.compress(v));
  return out;
}

} // namespace indentlab
