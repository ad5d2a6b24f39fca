// resample_field's rows in vectors (resample_rows.hpp). Per lane, in the
// portable path's order: h = a[n] + vr (b[n] - a[n]) at both taps, l = s h,
// v = l0 + w (l1 - l0), t = (v - lo) k, t = t > 0 ? t : 0 (max: NaN gives
// 0), t = t < 255 ? t : 255 (min), bin = (int) t, or 256 where v is not
// finite (its exponent all ones), and the colour of the bin.

#include "resample_rows.hpp"

#ifdef INDENTLAB_RESAMPLE_ROWS_SIMD

#include <immintrin.h>

// GCC 12's AVX-512 intrinsics start their results from _mm512_undefined_*(),
// which -Wmaybe-uninitialized takes for a use of an uninitialised value.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace indentlab::ui::detail {

__attribute__((target("arch=x86-64-v3"))) void resample_row_avx2(const float* a, const float* b, float vr,
                                                                 const PixelTaps& taps, int width,
                                                                 const RowColours& c, std::uint32_t* dst) {
  const __m256 vr8 = _mm256_set1_ps(vr), lo = _mm256_set1_ps(c.lo), k = _mm256_set1_ps(c.k);
  const __m256 zero = _mm256_setzero_ps(), top = _mm256_set1_ps(255.0f);
  const __m256i magnitude = _mm256_set1_epi32(0x7fffffff), exponent = _mm256_set1_epi32(0x7f800000);
  const __m256i nan_bin = _mm256_set1_epi32(256);
  const int* colours = reinterpret_cast<const int*>(c.colours);
  for (int q = 0; q < width; q += 8) {
    const __m256i n0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(taps.n0.data() + q));
    const __m256i n1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(taps.n1.data() + q));
    const __m256 a0 = _mm256_i32gather_ps(a, n0, 4), b0 = _mm256_i32gather_ps(b, n0, 4);
    const __m256 a1 = _mm256_i32gather_ps(a, n1, 4), b1 = _mm256_i32gather_ps(b, n1, 4);
    const __m256 h0 = _mm256_add_ps(a0, _mm256_mul_ps(vr8, _mm256_sub_ps(b0, a0)));
    const __m256 h1 = _mm256_add_ps(a1, _mm256_mul_ps(vr8, _mm256_sub_ps(b1, a1)));
    const __m256 l0 = _mm256_mul_ps(_mm256_loadu_ps(taps.s0.data() + q), h0);
    const __m256 l1 = _mm256_mul_ps(_mm256_loadu_ps(taps.s1.data() + q), h1);
    const __m256 v =
        _mm256_add_ps(l0, _mm256_mul_ps(_mm256_loadu_ps(taps.w.data() + q), _mm256_sub_ps(l1, l0)));
    __m256 t = _mm256_mul_ps(_mm256_sub_ps(v, lo), k);
    t = _mm256_max_ps(t, zero); // t > zero ? t : zero
    t = _mm256_min_ps(t, top);  // t < top ? t : top
    const __m256i finite = _mm256_cmpgt_epi32(exponent, _mm256_and_si256(_mm256_castps_si256(v), magnitude));
    const __m256i bin = _mm256_blendv_epi8(nan_bin, _mm256_cvttps_epi32(t), finite);
    const __m256i colour = _mm256_i32gather_epi32(colours, bin, 4);
    if (width - q >= 8) {
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + q), colour);
    } else {
      const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
      const __m256i keep = _mm256_cmpgt_epi32(_mm256_set1_epi32(width - q), lane);
      _mm256_maskstore_epi32(reinterpret_cast<int*>(dst + q), keep, colour);
    }
  }
}

__attribute__((target("arch=x86-64-v4"))) void resample_row_avx512(const float* a, const float* b, float vr,
                                                                   const PixelTaps& taps, int width,
                                                                   const RowColours& c, std::uint32_t* dst) {
  const __m512 vr16 = _mm512_set1_ps(vr), lo = _mm512_set1_ps(c.lo), k = _mm512_set1_ps(c.k);
  const __m512 zero = _mm512_setzero_ps(), top = _mm512_set1_ps(255.0f);
  const __m512i magnitude = _mm512_set1_epi32(0x7fffffff), exponent = _mm512_set1_epi32(0x7f800000);
  const __m512i nan_bin = _mm512_set1_epi32(256);
  for (int q = 0; q < width; q += 16) {
    const __m512i n0 = _mm512_loadu_si512(taps.n0.data() + q), n1 = _mm512_loadu_si512(taps.n1.data() + q);
    const __m512 a0 = _mm512_i32gather_ps(n0, a, 4), b0 = _mm512_i32gather_ps(n0, b, 4);
    const __m512 a1 = _mm512_i32gather_ps(n1, a, 4), b1 = _mm512_i32gather_ps(n1, b, 4);
    const __m512 h0 = _mm512_add_ps(a0, _mm512_mul_ps(vr16, _mm512_sub_ps(b0, a0)));
    const __m512 h1 = _mm512_add_ps(a1, _mm512_mul_ps(vr16, _mm512_sub_ps(b1, a1)));
    const __m512 l0 = _mm512_mul_ps(_mm512_loadu_ps(taps.s0.data() + q), h0);
    const __m512 l1 = _mm512_mul_ps(_mm512_loadu_ps(taps.s1.data() + q), h1);
    const __m512 v =
        _mm512_add_ps(l0, _mm512_mul_ps(_mm512_loadu_ps(taps.w.data() + q), _mm512_sub_ps(l1, l0)));
    __m512 t = _mm512_mul_ps(_mm512_sub_ps(v, lo), k);
    t = _mm512_max_ps(t, zero); // t > zero ? t : zero
    t = _mm512_min_ps(t, top);  // t < top ? t : top
    const __mmask16 finite =
        _mm512_cmplt_epi32_mask(_mm512_and_si512(_mm512_castps_si512(v), magnitude), exponent);
    const __m512i bin = _mm512_mask_blend_epi32(finite, nan_bin, _mm512_cvttps_epi32(t));
    const __m512i colour = _mm512_i32gather_epi32(bin, c.colours, 4);
    const int left = width - q;
    const __mmask16 keep = left >= 16 ? __mmask16(0xffff) : static_cast<__mmask16>((1u << left) - 1u);
    _mm512_mask_storeu_epi32(dst + q, keep, colour);
  }
}

} // namespace indentlab::ui::detail

#endif
