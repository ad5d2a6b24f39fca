/// @file io/stored_planes.cpp
/// The test of which byte planes go out stored (stored_planes.hpp). The
/// thresholds come from the planes of fig2's snapshots at d/100 and of the
/// presets' runs, each deflated alone (docs/engineering/output.md, "Who
/// compresses"): deflate's gain on a plane follows its repeats (bytes equal
/// to the one before) closely and its order-0 entropy hardly.

#include "stored_planes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace indentlab {

namespace {

/// Whether at most `limit` of the n bytes at p equal the byte before,
/// counted a block at a time (a loop the compiler vectorises) and given up
/// once over the limit: a mostly-zero plane costs a block or two.
bool repeats_within(const unsigned char* p, std::size_t n, std::size_t limit) noexcept {
  constexpr std::size_t kBlock = 4096;
  std::size_t total = 0;
  for (std::size_t start = 1; start < n; start += kBlock) {
    const std::size_t end = std::min(n, start + kBlock);
    std::uint32_t block = 0;
    for (std::size_t i = start; i < end; ++i)
      block += p[i] == p[i - 1] ? 1u : 0u;
    total += block;
    if (total > limit) return false;
  }
  return true;
}

/// n times the order-0 entropy of the n bytes at p, in bits:
/// sum_c h_c log2(n / h_c) over the byte histogram h (four interleaved
/// tables, so that successive equal bytes do not wait on one counter).
double entropy_bits(const unsigned char* p, std::size_t n) noexcept {
  std::uint32_t h[4][256] = {};
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    ++h[0][p[i]];
    ++h[1][p[i + 1]];
    ++h[2][p[i + 2]];
    ++h[3][p[i + 3]];
  }
  for (; i < n; ++i)
    ++h[0][p[i]];
  const double total = static_cast<double>(n);
  double bits = 0;
  for (int c = 0; c < 256; ++c) {
    const double count = static_cast<double>(h[0][c]) + h[1][c] + h[2][c] + h[3][c];
    if (count > 0) bits += count * std::log2(total / count);
  }
  return bits;
}

} // namespace

bool plane_looks_incompressible(const unsigned char* plane, std::size_t n) noexcept {
  if (n < kMinStoredPlaneBytes) return false;
  // Uniform random bytes repeat the byte before with probability 1/256;
  // deflate's gain on a plane grows with the excess. Allowed: at most
  // 3 (n - 1) / 256 of the n - 1 pairs (measured: a plane of up to three
  // times the random repeats and 7.95 bits deflates at level 1 to at least
  // 99.5 % of its size; at up to twice, to more than its size on average).
  if (!repeats_within(plane, n, 3 * (n - 1) / 256)) return false;
  // Huffman coding single bytes cannot beat the entropy: at 7.95 bits a
  // byte and more it saves at most 0.6 %.
  return entropy_bits(plane, n) >= 7.95 * static_cast<double>(n);
}

std::size_t leading_stored_planes(const unsigned char* shuffled, std::size_t n) noexcept {
  std::size_t k = 0;
  while (k < 4 && plane_looks_incompressible(shuffled + k * n, n))
    ++k;
  return k;
}

} // namespace indentlab
