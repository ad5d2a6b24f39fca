// What the field view draws, independent of how (see field_style.hpp).

#include "indentlab/ui/field_style.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <vtkLookupTable.h>

#include "colour_maps.hpp"
#include "indentlab/geometry_words.hpp"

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
  std::vector<float> sample;
  sample.reserve(n / stride + 1);
  float largest = 0;
  for (size_t k = 0; k < n; k += stride) {
    const float v = is_signed ? std::fabs(f.values[k]) : f.values[k];
    if (!std::isfinite(v) || f.values[k] == 0.0f) continue;
    sample.push_back(v);
    largest = std::max(largest, v);
  }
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

void resample_field(const Frame& f, bool mirror, int rows, const std::array<double, 2>& range, bool is_signed,
                    const PixelGrid& g, std::uint32_t* out, std::ptrdiff_t stride) {
  if (g.width <= 0 || g.height <= 0) return;
  const int nx = std::max(f.nx, 1), ny = std::max(f.ny, 1);
  rows = std::clamp(rows, 1, ny);
  const double h = f.h > 0 ? f.h : 1.0;
  const bool have_values = f.values.size() == static_cast<size_t>(nx) * static_cast<size_t>(ny);
  const auto& table = colour_table(is_signed);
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
  std::vector<int> c0s(static_cast<size_t>(g.width));
  std::vector<float> ws(static_cast<size_t>(g.width));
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
    c0s[static_cast<size_t>(q)] = c0;
    ws[static_cast<size_t>(q)] = static_cast<float>(w);
  }
  // One row of the image: the two node rows interpolated in depth (the
  // mirrored half by parity), then across at each pixel, then mapped.
  std::vector<float> line(static_cast<size_t>(cols) + 1, 0.0f), value(static_cast<size_t>(g.width));
  float* half = line.data() + c_axis; // half[i], i = 0 .. nx-1: x = i h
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
    if (have_values) {
      const float* a = f.values.data() + static_cast<size_t>(r0) * static_cast<size_t>(nx);
      const float* b = f.values.data() + static_cast<size_t>(r1) * static_cast<size_t>(nx);
      const float vr = static_cast<float>(wr);
      for (int i = 0; i < nx; ++i)
        half[i] = a[i] + vr * (b[i] - a[i]);
      for (int i = 1; i <= c_axis; ++i)
        half[-i] = sign * half[i];
    }
    line[static_cast<size_t>(cols)] = line[static_cast<size_t>(cols) - 1]; // c0 = cols - 1 reads c0 + 1
    for (int q = 0; q < g.width; ++q) {
      const float* l = line.data() + c0s[static_cast<size_t>(q)];
      value[static_cast<size_t>(q)] = l[0] + ws[static_cast<size_t>(q)] * (l[1] - l[0]);
    }
    std::uint32_t* dst = out + static_cast<std::ptrdiff_t>(m) * stride;
    for (int q = 0; q < g.width; ++q) {
      const float v = value[static_cast<size_t>(q)];
      float t = (v - lo) * k;
      t = t > 0 ? (t < 255 ? t : 255) : 0; // NaN: 0, coloured kNanColour below
      const std::uint32_t c = table[static_cast<size_t>(static_cast<int>(t))];
      dst[q] = 0xff000000u | (std::isfinite(v) ? c : kNanColour);
    }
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
