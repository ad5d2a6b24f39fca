// What the field view draws, independent of how (see field_style.hpp).

#include "indentlab/ui/field_style.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <span>

#include <vtkLookupTable.h>

#include "colour_maps.hpp"
#include "indentlab/error.hpp"
#include "indentlab/geometry_words.hpp"
#include "resample_rows.hpp"

namespace indentlab::ui {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::array<std::uint32_t, 256> table_of(vtkLookupTable* lut) {
  std::array<std::uint32_t, 256> out{};
  const int n = static_cast<int>(lut->GetNumberOfTableValues());
  for (int k = 0; k < 256; ++k) {
    double rgba[4];
    lut->GetTableValue(std::min(n - 1, k * n / 256), rgba);
    auto c = [&](int i) {
      return static_cast<std::uint32_t>(std::clamp(std::lround(rgba[i] * 255.0), 0L, 255L));
    };
    out[static_cast<size_t>(k)] = (c(0) << 16) | (c(1) << 8) | c(2);
  }
  return out;
}
} // namespace

bool field_is_odd(FieldKind k) {
  return k == FieldKind::U || k == FieldKind::SigmaXY || k == FieldKind::Curl;
}

float mirror_sign(const Frame& frame) {
  if (frame.geometry == Geometry::Axisymmetric) return 1.0f;
  return field_is_odd(frame.field) ? -1.0f : 1.0f;
}

const char* field_title(FieldKind k, Geometry geometry) {
  const char* component = component_name(k, geometry);
  return component ? component : field_title(k);
}

const char* field_name(FieldKind k, Geometry geometry) {
  const char* component = component_name(k, geometry);
  return component ? component : to_string(k);
}

const char* load_symbol(Geometry geometry) {
  return geometry_words(geometry).load;
}

const char* field_title(FieldKind k) {
  switch (k) {
  case FieldKind::U: return "u";
  case FieldKind::V: return "v";
  case FieldKind::Displacement: return "|u|";
  case FieldKind::Speed: return "speed";
  case FieldKind::Divergence: return "div u";
  case FieldKind::Curl: return "curl u";
  case FieldKind::SigmaXX: return "sigma_xx";
  case FieldKind::SigmaYY: return "sigma_yy";
  case FieldKind::SigmaXY: return "sigma_xy";
  case FieldKind::MaxShear: return "max shear";
  case FieldKind::SigmaTT: return "sigma_tt";
  }
  return "";
}

const std::array<std::uint32_t, 256>& colour_table(bool diverging) {
  static const std::array<std::uint32_t, 256> d = table_of(detail::diverging_lookup_table());
  static const std::array<std::uint32_t, 256> s = table_of(detail::sequential_lookup_table());
  return diverging ? d : s;
}

std::array<double, 2> follow_colour_range(const Frame& f, int rows, bool is_signed) {
  const size_t nx = static_cast<size_t>(std::max(f.nx, 0));
  const bool have_values = f.values.size() == nx * static_cast<size_t>(std::max(f.ny, 0));
  std::vector<float> sample;
  const size_t n = have_values ? nx * static_cast<size_t>(std::clamp(rows, 0, f.ny)) : 0;
  // At most about 65536 samples, evenly strided (every node up to 256^2): the
  // 99.5th percentile of 65536 samples is within about 3e-4 of its rank
  // (sqrt(p (1 - p) / n)); selecting among more cost 1.1 ms a redraw at d/400.
  const size_t stride = std::max<size_t>(1, n / 65536);
  sample.reserve(n / stride + 1);
  for (size_t k = 0; k < n; k += stride) {
    const float v = f.values[k];
    if (std::isfinite(v)) sample.push_back(is_signed ? std::fabs(v) : v);
  }
  double m = 0;
  if (!sample.empty()) {
    const size_t q =
        std::min(sample.size() - 1, static_cast<size_t>(0.995 * static_cast<double>(sample.size())));
    std::nth_element(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(q), sample.end());
    m = sample[q];
    if (m <= 0) m = *std::max_element(sample.begin(), sample.end());
  }
  if (!(m > 0)) m = 1e-6;
  return is_signed ? std::array<double, 2>{-m, m} : std::array<double, 2>{0.0, m};
}

ClippedRange clipped_colour_range(const Frame& f, int rows, bool is_signed, double percentile) {
  const size_t nx = static_cast<size_t>(std::max(f.nx, 0));
  const bool have_values = f.values.size() == nx * static_cast<size_t>(std::max(f.ny, 0));
  const size_t n = have_values ? nx * static_cast<size_t>(std::clamp(rows, 0, f.ny)) : 0;
  const size_t stride = std::max<size_t>(1, n / 65536); // as follow_colour_range
  // One integer test a node for "finite and not +-0" (a branch the
  // predictor learns: the undisturbed nodes lie in runs), the kept values
  // stored into room made beforehand (not zeroed: ~290 kB a frame at d/400),
  // in the order met.
  const std::unique_ptr<float[]> room = std::make_unique_for_overwrite<float[]>(n / stride + 1);
  float* const sample_at = room.get();
  size_t kept = 0;
  float largest = 0;
  const std::uint32_t value_bits = is_signed ? 0x7fffffffu : 0xffffffffu; // |value| when signed
  for (size_t k = 0; k < n; k += stride) {
    std::uint32_t bits;
    std::memcpy(&bits, &f.values[k], sizeof bits);
    if ((bits & 0x7fffffffu) - 1u >= 0x7f7fffffu) continue; // +-0, infinite or NaN
    bits &= value_bits;
    float v;
    std::memcpy(&v, &bits, sizeof v);
    sample_at[kept++] = v;
    largest = largest > v ? largest : v;
  }
  const std::span<float> sample(sample_at, kept);
  ClippedRange out;
  out.percentile = std::clamp(percentile, 0.0, 100.0);
  double m = 0;
  if (!sample.empty()) {
    const size_t q = std::min(
        sample.size() - 1, static_cast<size_t>(out.percentile / 100.0 * static_cast<double>(sample.size())));
    std::nth_element(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(q), sample.end());
    m = sample[q];
    if (m <= 0) m = largest;
  }
  if (!(m > 0)) m = 1e-6;
  out.clipped = largest > m;
  out.range = is_signed ? std::array<double, 2>{-m, m} : std::array<double, 2>{0.0, m};
  return out;
}

namespace {

/// Per pixel column q: the left node column c0[q] of the line (the mirrored
/// side first, c = 0 .. cols-1) and the right one's weight w[q]; lo, hi: the
/// node columns any pixel reads (hi may be cols, the pad after the last).
struct ColumnTaps {
  std::vector<int> c0;
  std::vector<float> w;
  int lo = 0, hi = 0;
};

ColumnTaps column_taps(const PixelGrid& g, double x_shift, double h, int c_axis, int cols) {
  ColumnTaps t;
  t.c0.resize(static_cast<size_t>(g.width));
  t.w.resize(static_cast<size_t>(g.width));
  t.lo = cols;
  for (int q = 0; q < g.width; ++q) {
    const double c = (g.x0 + q * g.step - x_shift) / h + c_axis;
    int c0 = static_cast<int>(std::floor(c));
    double w = c - c0;
    if (c0 < 0) {
      c0 = 0;
      w = 0;
    } else if (c0 >= cols - 1) {
      c0 = cols - 1;
      w = 0;
    }
    t.c0[static_cast<size_t>(q)] = c0;
    t.w[static_cast<size_t>(q)] = static_cast<float>(w);
    t.lo = std::min(t.lo, c0);
    t.hi = std::max(t.hi, c0 + 1);
  }
  return t;
}

/// The line of one image row, columns lo .. hi of `line` (cols + 1 entries,
/// the last a copy of the one before): node rows a and b interpolated in
/// depth with weight vr, half[i] = a[i] + vr (b[i] - a[i]) for the nodes
/// i >= 0 read (half = line + c_axis), in one pass forwards through the two
/// rows, then the mirrored side line[c_axis - i] = sign half[i] copied.
void row_line(const float* a, const float* b, float vr, float sign, int c_axis, int cols, int lo, int hi,
              float* line) {
  // The nodes read, i = |c - c_axis| for c in lo .. hi (hi may be the pad).
  const int d_lo = lo - c_axis, d_hi = std::min(hi, cols - 1) - c_axis;
  const int i_lo = d_lo <= 0 && d_hi >= 0 ? 0 : std::min(std::abs(d_lo), std::abs(d_hi));
  const int i_hi = std::max(std::abs(d_lo), std::abs(d_hi));
  float* half = line + c_axis;
  for (int i = i_lo; i <= i_hi; ++i)
    half[i] = a[i] + vr * (b[i] - a[i]);
  for (int c = lo; c <= std::min(hi, c_axis - 1); ++c)
    line[c] = sign * half[c_axis - c];
  line[cols] = line[cols - 1]; // c0 = cols - 1 reads c0 + 1
}

/// The colour table's index of each value: the bin of (v - lo) k, 256 bins,
/// the ends saturating (NaN of t: bin 0), and 256 (kNanColour) where v is
/// not finite. Branch free, so that the loop vectorises.
void colour_indices(const float* __restrict value, std::size_t n, float lo, float k,
                    std::int32_t* __restrict index) {
  for (std::size_t q = 0; q < n; ++q) {
    const float v = value[q];
    float t = (v - lo) * k;
    t = t > 0 ? t : 0; // NaN: 0
    t = t < 255 ? t : 255;
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    const bool finite = (bits & 0x7fffffffu) < 0x7f800000u; // exponent not all ones
    index[q] = finite ? static_cast<std::int32_t>(t) : 256;
  }
}

/// The taps of each pixel column as node columns of a node row, with their
/// signs (resample_rows.hpp), from the columns of the mirrored line: c <
/// c_axis is the node c_axis - c taken with `sign`, c >= c_axis the node c -
/// c_axis, and the pad c = cols the node of cols - 1.
detail::PixelTaps pixel_taps(const ColumnTaps& t, int c_axis, int cols, float sign) {
  const size_t width = t.c0.size();
  const size_t padded =
      (width + detail::kResampleLanes - 1) / detail::kResampleLanes * detail::kResampleLanes;
  detail::PixelTaps p;
  p.n0.assign(padded, 0);
  p.n1.assign(padded, 0);
  p.s0.assign(padded, 1.0f);
  p.s1.assign(padded, 1.0f);
  p.w.assign(padded, 0.0f);
  for (size_t q = 0; q < width; ++q) {
    const int c0 = t.c0[q], c1 = std::min(c0 + 1, cols - 1);
    p.n0[q] = c0 >= c_axis ? c0 - c_axis : c_axis - c0;
    p.n1[q] = c1 >= c_axis ? c1 - c_axis : c_axis - c1;
    p.s0[q] = c0 >= c_axis ? 1.0f : sign;
    p.s1[q] = c1 >= c_axis ? 1.0f : sign;
    p.w[q] = t.w[q];
  }
  return p;
}

} // namespace

void resample_field(const Frame& f, bool mirror, int rows, const std::array<double, 2>& range, bool is_signed,
                    const PixelGrid& g, std::uint32_t* out, std::ptrdiff_t stride) {
  // The solver's version (a value of INDENTLAB_ROW_KERNEL it refuses, the
  // solver reports when a run starts; a picture drawn before is drawn by the
  // portable version, the same bytes).
  static const RowKernel kernel = [] {
    try {
      return row_kernel_in_use();
    } catch (const InputError&) {
      return RowKernel::portable;
    }
  }();
  resample_field_with(kernel, f, mirror, rows, range, is_signed, g, out, stride);
}

void resample_field_with(RowKernel kernel, const Frame& f, bool mirror, int rows,
                         const std::array<double, 2>& range, bool is_signed, const PixelGrid& g,
                         std::uint32_t* out, std::ptrdiff_t stride) {
  if (g.width <= 0 || g.height <= 0) return;
  const int nx = std::max(f.nx, 1), ny = std::max(f.ny, 1);
  rows = std::clamp(rows, 1, ny);
  const double h = f.h > 0 ? f.h : 1.0;
  const bool have_values = f.values.size() == static_cast<size_t>(nx) * static_cast<size_t>(ny);
  // The 256 bins with their alpha, then the colour of a value not finite.
  std::array<std::uint32_t, 257> colours{};
  const auto& table = colour_table(is_signed);
  for (size_t i = 0; i < 256; ++i)
    colours[i] = 0xff000000u | table[i];
  colours[256] = 0xff000000u | kNanColour;
  const float lo = static_cast<float>(range[0]);
  const float k = static_cast<float>(256.0 / (range[1] - range[0]));
  const float sign = mirror_sign(f);
  // A whole-width frame (a sliding punch) as it is: node i at x0 + i h.
  mirror = mirror && !f.whole_width();
  const double x_shift = f.whole_width() ? f.x0 : 0.0;
  // Node columns c = 0 .. cols-1 at x = x_shift + (c - c_axis) h (the mirrored
  // side first). Per pixel column, once: its left node and the right one's weight.
  const int cols = mirror ? 2 * nx - 1 : nx;
  const int c_axis = mirror ? nx - 1 : 0;
  const ColumnTaps taps = column_taps(g, x_shift, h, c_axis, cols);
  const size_t width = static_cast<size_t>(g.width);
  // The vector versions gather each pixel's nodes from the node rows; the
  // portable one below interpolates the nodes read into a line first. A
  // frame without values is drawn as zeros, by the portable one.
#ifdef INDENTLAB_RESAMPLE_ROWS_SIMD
  const bool vectors = have_values && (kernel == RowKernel::avx2 || kernel == RowKernel::avx512);
#else
  const bool vectors = false;
#endif
  const detail::PixelTaps pixels = vectors ? pixel_taps(taps, c_axis, cols, sign) : detail::PixelTaps{};
  const detail::RowColours row_colours{lo, k, colours.data()};
  // One row of the image: the two node rows interpolated in depth (the
  // mirrored half by parity) at the columns read, then across at each
  // pixel, then the colour index of each value, then its colour.
  std::vector<float> line(vectors ? 0 : static_cast<size_t>(cols) + 1, 0.0f), value(vectors ? 0 : width);
  std::vector<std::int32_t> index(vectors ? 0 : width);
  for (int m = 0; m < g.height; ++m) {
    const double r = -(g.Y0 - m * g.step) / h; // node row (depth j), fractional
    int r0 = static_cast<int>(std::floor(r));
    double wr = r - r0;
    if (r0 < 0) {
      r0 = 0;
      wr = 0;
    } else if (r0 >= rows - 1) {
      r0 = rows - 1;
      wr = 0;
    }
    const int r1 = std::min(rows - 1, r0 + 1);
    std::uint32_t* dst = out + static_cast<std::ptrdiff_t>(m) * stride;
    const float* a =
        have_values ? f.values.data() + static_cast<size_t>(r0) * static_cast<size_t>(nx) : nullptr;
    const float* b =
        have_values ? f.values.data() + static_cast<size_t>(r1) * static_cast<size_t>(nx) : nullptr;
#ifdef INDENTLAB_RESAMPLE_ROWS_SIMD
    if (vectors && kernel == RowKernel::avx512) {
      detail::resample_row_avx512(a, b, static_cast<float>(wr), pixels, g.width, row_colours, dst);
      continue;
    }
    if (vectors && kernel == RowKernel::avx2) {
      detail::resample_row_avx2(a, b, static_cast<float>(wr), pixels, g.width, row_colours, dst);
      continue;
    }
#endif
    if (have_values)
      row_line(a, b, static_cast<float>(wr), sign, c_axis, cols, taps.lo, taps.hi, line.data());
    for (size_t q = 0; q < width; ++q) {
      const float* l = line.data() + taps.c0[q];
      value[q] = l[0] + taps.w[q] * (l[1] - l[0]);
    }
    colour_indices(value.data(), width, lo, k, index.data());
    for (size_t q = 0; q < width; ++q)
      dst[q] = colours[static_cast<size_t>(index[q])];
  }
}

std::vector<std::array<double, 2>> front_polyline(double c, double t, double X, bool mirror,
                                                  std::array<double, 2>* label) {
  std::vector<std::array<double, 2>> pts;
  const double R = c * t;
  if (R <= 0) {
    if (label) *label = {0, 0};
    return pts;
  }
  const double Xe = std::max(0.0, X);
  const double phi_t = Xe > R ? std::acos(R / Xe) : 0.0; // tangent point angle from the surface
  if (phi_t > 0) pts.push_back({Xe, 0.0});
  const double phi_end = mirror ? kPi - phi_t : 0.5 * kPi;
  const int n = 180;
  for (int k = 0; k <= n; ++k) {
    const double phi = phi_t + (phi_end - phi_t) * k / n;
    pts.push_back({R * std::cos(phi), -R * std::sin(phi)});
  }
  if (phi_t > 0 && mirror) pts.push_back({-Xe, 0.0});
  const double phi_label = std::max(phi_t, 0.30);
  if (label) *label = {R * std::cos(phi_label), -R * std::sin(phi_label)};
  return pts;
}

std::string colour_bar_title(FieldKind k, const std::array<double, 2>& range, double* scale,
                             Geometry geometry) {
  const double mag = std::max(std::fabs(range[0]), std::fabs(range[1]));
  const int p10 = mag > 0 ? static_cast<int>(std::floor(std::log10(mag))) : 0;
  const int shift = p10 < -1 || p10 > 2 ? p10 : 0;
  if (scale) *scale = std::pow(10.0, -shift);
  std::string unit = field_unit(k);
  if (shift != 0) {
    const bool compound = unit.find('+') != std::string::npos;
    unit = "1e" + std::to_string(shift) +
           (unit == "1" ? std::string()
            : compound  ? " (" + unit + ")"
                        : " " + unit);
  }
  return std::string(field_title(k, geometry)) + "\n[" + unit + "]";
}

double shown_edge(const Frame& f) {
  return f.edge_subgrid >= 0 ? f.edge_subgrid : f.edge;
}

std::string time_label_text(const Frame& f, bool show_punch_state) {
  const double X = shown_edge(f);
  const char* edge_name = geometry_words(f.geometry).edge; // the contact radius a in r-z
  char text[200];
  if (X >= 0)
    std::snprintf(text, sizeof text, "t = %.3f d/c1   %s = %.4f d", f.t, edge_name, X);
  else
    std::snprintf(text, sizeof text, "t = %.3f d/c1   %s = -", f.t, edge_name);
  if (show_punch_state) {
    const size_t n = std::strlen(text);
    if (X >= 0)
      std::snprintf(text + n, sizeof text - n, "   p = %.4f  %s = %.4f", f.penetration,
                    load_symbol(f.geometry), f.load);
    else
      std::snprintf(text + n, sizeof text - n, "   p = %.4f  punch free", f.penetration);
  }
  return text;
}

} // namespace indentlab::ui
