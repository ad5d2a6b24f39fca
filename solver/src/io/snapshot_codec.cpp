/// @file io/snapshot_codec.cpp
/// Snapshots compressed away from the writer's thread (compress_snapshot in
/// snapshot_codec.hpp): chunks HDF5's own filters read, made without HDF5
/// (docs/engineering/output.md, "Who compresses").

#include "indentlab/snapshot_codec.hpp"
#include "indentlab/error.hpp"
#include "stored_planes.hpp"
#include "zlib_planes.hpp"

#include <algorithm>
#include <cstring>
#include <new>
#include <utility>

#include <libdeflate.h>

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

void FieldCompressor::DeflaterFree::operator()(libdeflate_compressor* c) const noexcept {
  libdeflate_free_compressor(c);
}

FieldCompressor::FieldCompressor() = default;
FieldCompressor::~FieldCompressor() = default;

std::vector<unsigned char> FieldCompressor::compress(const std::vector<float>& field) {
  const std::size_t n = field.size(), bytes = 4 * n;
  if (!deflater_) {
    deflater_.reset(libdeflate_alloc_compressor(1));
    if (!deflater_) throw std::bad_alloc();
  }
  if (shuffled_size_ < bytes) {
    shuffled_.reset();
    shuffled_size_ = 0;
    shuffled_ = std::make_unique_for_overwrite<unsigned char[]>(bytes);
    shuffled_size_ = bytes;
  }
  shuffle4(field.data(), n, shuffled_.get());
  // The zlib stream of the shuffled bytes at level 1: what HDF5's deflate
  // filter reads (H5Zdeflate.c inflates any zlib stream), made by libdeflate,
  // about twice as fast as zlib's deflate at level 1 on the snapshots and
  // as small; the leading byte planes deflate could not shrink go out
  // stored, or coded in a zero-run block when they are random between zero
  // runs, the rest deflated (zlib_planes.hpp; with no raw plane, the
  // stream is libdeflate_zlib_compress's: docs/engineering/output.md, "Who
  // compresses" and "Part-zero planes"). Its output space must hold the whole stream (no
  // streaming): the buffer kept is the bound for the largest field so far,
  // written once and reused.
  const LeadingPlanes raw = leading_raw_planes(shuffled_.get(), n);
  const std::size_t bound = zlib_raw_planes_bound(deflater_.get(), n, raw);
  if (deflated_size_ < bound) {
    deflated_.reset();
    deflated_size_ = 0;
    deflated_ = std::make_unique_for_overwrite<unsigned char[]>(bound);
    deflated_size_ = bound;
  }
  const std::size_t size =
      write_zlib_raw_planes(deflater_.get(), shuffled_.get(), n, raw, deflated_.get(), deflated_size_);
  // Within the bound libdeflate always fits (libdeflate.h).
  if (size == 0) throw IoError("compressing a snapshot: the deflate stream exceeded its bound");
  return std::vector<unsigned char>(deflated_.get(), deflated_.get() + size);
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
