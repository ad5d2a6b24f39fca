#pragma once
/// @file resample_rows.hpp
/// One row of ui::resample_field's picture at a time, every pixel on its
/// own: its two nodes of each of the two node rows gathered, interpolated in
/// depth, across, colour mapped and the colour gathered, 8 (AVX2) or 16
/// (AVX-512) pixels at once. The operations per pixel are the portable
/// path's, in its order and without FMA contraction (this file's sources are
/// built with -ffp-contract=off), so that the bytes are the same
/// (test_resample_exact compares every version with the reference).
/// Internal header.

#include <cstddef>
#include <cstdint>
#include <vector>

// As the solver's row kernels (solver/src/kernels/lanes.hpp): GCC on x86-64
// Linux, whose target attributes build a function for an ISA level.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define INDENTLAB_RESAMPLE_ROWS_SIMD 1
#endif

namespace indentlab::ui::detail {

/// The lanes of the widest version: PixelTaps are padded to a multiple.
constexpr int kResampleLanes = 16;

/// Per pixel column q of a row (widths padded to a multiple of
/// kResampleLanes; the padding reads node 0 with weight 0): the node
/// columns of a node row that its left and right taps read, n0[q] and n1[q]
/// (0 .. nx-1: on the mirrored side the node at the mirror image), the
/// signs they are taken with, s0[q] and s1[q] (1, or mirror_sign on the
/// mirrored side), and the right tap's weight w[q]. The value of pixel q
/// between node rows a and b at depth weight vr is
///   l0 + w (l1 - l0), l = s (a[n] + vr (b[n] - a[n])).
struct PixelTaps {
  std::vector<std::int32_t> n0, n1;
  std::vector<float> s0, s1, w;
};

/// The colour mapping of resample_field: bin (v - lo) k of 256, the ends
/// saturating, and colours[256] where v is not finite.
struct RowColours {
  float lo = 0, k = 1;
  const std::uint32_t* colours = nullptr; ///< 257 words
};

#ifdef INDENTLAB_RESAMPLE_ROWS_SIMD
/// dst[0 .. width-1] of the row between node rows a and b (nx floats each)
/// at depth weight vr; `taps` padded for width.
void resample_row_avx2(const float* a, const float* b, float vr, const PixelTaps& taps, int width,
                       const RowColours& c, std::uint32_t* dst);
void resample_row_avx512(const float* a, const float* b, float vr, const PixelTaps& taps, int width,
                         const RowColours& c, std::uint32_t* dst);
#endif

} // namespace indentlab::ui::detail
