/// @file io/stored_planes.cpp
/// The test of which byte planes go out stored (stored_planes.hpp). The
/// thresholds come from the planes of fig2's snapshots at d/100 and of the
/// presets' runs, each deflated alone (docs/engineering/output.md, "Who
/// compresses"): deflate's gain on a plane follows its repeats (bytes equal
/// to the one before) closely and its order-0 entropy hardly.

#include "stored_planes.hpp"

#include "zero_run_block.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace indentlab {

namespace {

/// Adds the byte counts of the n bytes at p to h (four interleaved
/// tables, so that successive equal bytes do not wait on one counter).
void count_bytes(const unsigned char* p, std::size_t n, std::uint32_t (&h)[4][256]) noexcept {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    ++h[0][p[i]];
    ++h[1][p[i + 1]];
    ++h[2][p[i + 2]];
    ++h[3][p[i + 3]];
  }
  for (; i < n; ++i)
    ++h[0][p[i]];
}

/// n times the order-0 entropy of the byte histogram h of n bytes, in
/// bits: sum_c h_c log2(n / h_c).
double entropy_bits(const std::uint32_t* h, std::size_t n) noexcept {
  const double total = static_cast<double>(n);
  double bits = 0;
  for (int c = 0; c < 256; ++c)
    if (h[c] > 0) bits += h[c] * std::log2(total / h[c]);
  return bits;
}

/// n times the order-0 entropy of the n bytes at p, in bits.
double entropy_bits(const unsigned char* p, std::size_t n) noexcept {
  std::uint32_t h[4][256] = {};
  count_bytes(p, n, h);
  std::uint32_t sum[256];
  for (int c = 0; c < 256; ++c)
    sum[c] = h[0][c] + h[1][c] + h[2][c] + h[3][c];
  return entropy_bits(sum, n);
}

/// The bytes of a plane between its zero runs of at least kMinZeroRun.
struct Stretches {
  std::size_t bytes = 0;   ///< outside the runs
  std::size_t repeats = 0; ///< of the byte before, within a stretch
  std::size_t runs = 0;
};

/// The repeats of the byte before among the n bytes at p, counted a block
/// at a time (vectorised) and given up once `total` exceeds `limit`.
std::size_t add_repeats(const unsigned char* p, std::size_t n, std::size_t total,
                        std::size_t limit) noexcept {
  constexpr std::size_t kBlock = 4096;
  for (std::size_t start = 1; start < n && total <= limit; start += kBlock) {
    const std::size_t end = std::min(n, start + kBlock);
    std::uint32_t block = 0;
    for (std::size_t i = start; i < end; ++i)
      block += p[i] == p[i - 1] ? 1u : 0u;
    total += block;
  }
  return total;
}

/// Whether at most `limit` of the n bytes at p equal the byte before,
/// counted a block at a time (a loop the compiler vectorises) and given up
/// once over the limit: a mostly-zero plane costs a block or two.
bool repeats_within(const unsigned char* p, std::size_t n, std::size_t limit) noexcept {
  return add_repeats(p, n, 0, limit) <= limit;
}

/// Walks the plane's zero runs of at least kMinZeroRun bytes (from one
/// zero byte to the next), counting the stretches' bytes and repeats;
/// stops once the repeats exceed `limit`.
Stretches walk_stretches(const unsigned char* p, std::size_t n, std::size_t limit) noexcept {
  Stretches s;
  std::size_t start = 0, i = 0;
  while (i < n && s.repeats <= limit) {
    const void* zero = std::memchr(p + i, 0, n - i);
    if (!zero) break;
    const std::size_t at = static_cast<std::size_t>(static_cast<const unsigned char*>(zero) - p);
    const std::size_t run = zero_run_length(p + at, n - at);
    i = at + run;
    if (run < kMinZeroRun) continue;
    s.repeats = add_repeats(p + start, at - start, s.repeats, limit);
    s.bytes += at - start;
    ++s.runs;
    start = i;
  }
  s.repeats = add_repeats(p + start, n - start, s.repeats, limit);
  s.bytes += n - start;
  return s;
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

bool plane_is_random_between_zero_runs(const unsigned char* plane, std::size_t n,
                                       std::uint32_t* histogram) noexcept {
  if (n < kMinStoredPlaneBytes) return false;
  const Stretches s = walk_stretches(plane, n, 3 * (n - 1) / 256);
  // The thresholds of plane_looks_incompressible, on the stretches alone.
  if (s.runs == 0 || s.bytes < kMinStoredPlaneBytes || s.repeats > 3 * (s.bytes - 1) / 256) return false;
  // The stretches' histogram: the plane's, less the runs' zeros.
  std::uint32_t h[4][256] = {};
  count_bytes(plane, n, h);
  std::uint32_t sum[256];
  for (int c = 0; c < 256; ++c)
    sum[c] = h[0][c] + h[1][c] + h[2][c] + h[3][c];
  sum[0] -= static_cast<std::uint32_t>(n - s.bytes);
  if (entropy_bits(sum, s.bytes) < 7.95 * static_cast<double>(s.bytes)) return false;
  for (int c = 0; c < 256; ++c)
    histogram[c] += sum[c];
  return true;
}

LeadingPlanes leading_raw_planes(const unsigned char* shuffled, std::size_t n) noexcept {
  LeadingPlanes out;
  while (out.count < 4) {
    const unsigned char* plane = shuffled + out.count * n;
    if (plane_looks_incompressible(plane, n)) {
      out.zero_runs[out.count++] = false;
    } else if (plane_is_random_between_zero_runs(plane, n, out.histogram)) {
      out.zero_runs[out.count++] = true;
    } else {
      break;
    }
  }
  return out;
}

std::size_t leading_stored_planes(const unsigned char* shuffled, std::size_t n) noexcept {
  std::size_t k = 0;
  while (k < 4 && plane_looks_incompressible(shuffled + k * n, n))
    ++k;
  return k;
}

} // namespace indentlab
