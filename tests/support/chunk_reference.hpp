#pragma once
/// @file chunk_reference.hpp
/// References for the tests of the snapshots' chunks (test_snapshot_codec,
/// test_stored_planes, test_zero_run_planes, test_snapshot_compressor),
/// made by their definitions or by libdeflate alone, not by the code under
/// test. No GoogleTest here.

#include <cstddef>
#include <cstring>
#include <vector>

#include <libdeflate.h>

namespace indentlab::testing {

/// HDF5's shuffle of 4-byte elements by its definition (H5Zshuffle.c):
/// byte j of element i at j * n + i.
inline std::vector<unsigned char> shuffled(const std::vector<float>& v) {
  const std::size_t n = v.size();
  std::vector<unsigned char> out(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    unsigned char b[4];
    std::memcpy(b, &v[i], 4);
    for (std::size_t j = 0; j < 4; ++j)
      out[j * n + i] = b[j];
  }
  return out;
}

/// libdeflate's zlib stream of `bytes` at level 1, the whole buffer in one
/// call: the chunk with no plane stored or coded apart.
inline std::vector<unsigned char> whole_chunk(const std::vector<unsigned char>& bytes) {
  libdeflate_compressor* c = libdeflate_alloc_compressor(1);
  std::vector<unsigned char> out(libdeflate_zlib_compress_bound(c, bytes.size()));
  out.resize(libdeflate_zlib_compress(c, bytes.data(), bytes.size(), out.data(), out.size()));
  libdeflate_free_compressor(c);
  return out;
}

/// n grid coordinates 0.01 apart (a run file's grid/x or grid/y).
inline std::vector<double> axis(int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    v[static_cast<std::size_t>(i)] = 0.01 * i;
  return v;
}

} // namespace indentlab::testing
