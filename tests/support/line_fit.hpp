#pragma once
// A straight line drawn in a picture, found and fitted (the Mach lines'
// tests, tests/render/test_mach_lines.cpp and tests/gui): the pixels that a
// line changed, of its colour, the largest connected piece of them (not the
// letters of its label), and their principal axis.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "indentlab/ui/offscreen.hpp"

namespace line_fit {

/// A pixel of the image (rows top down), x right and y up from the bottom left.
struct Pixel {
  double x, y;
};

/// The pixels that differ between the picture with the Mach lines and
/// without, of the colour `rgb` (0..1; within 90 of 765 in the sum of the
/// channels' differences: not the dark outline, nor the other line), and of
/// those the largest 8-connected piece: the line, not its label's letters.
inline std::vector<Pixel> line_pixels(const indentlab::ui::RgbaImage& with,
                                      const indentlab::ui::RgbaImage& without, const double* rgb) {
  const int w = with.width, h = with.height;
  std::vector<char> mask(static_cast<size_t>(w) * h, 0);
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) {
      const size_t k = static_cast<size_t>(row) * w + col;
      int diff = 0;
      double d_this = 0;
      for (int c = 0; c < 3; ++c) {
        diff += std::abs(int(with.rgba[4 * k + c]) - int(without.rgba[4 * k + c]));
        d_this += std::fabs(with.rgba[4 * k + c] - 255 * rgb[c]);
      }
      mask[k] = diff > 30 && d_this < 90;
    }
  std::vector<Pixel> best;
  for (size_t seed = 0; seed < mask.size(); ++seed) {
    if (mask[seed] != 1) continue;
    std::vector<size_t> stack{seed}, piece;
    mask[seed] = 2;
    while (!stack.empty()) {
      const size_t k = stack.back();
      stack.pop_back();
      piece.push_back(k);
      const int row = static_cast<int>(k / w), col = static_cast<int>(k % w);
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int r2 = row + dr, c2 = col + dc;
          if (r2 < 0 || r2 >= h || c2 < 0 || c2 >= w) continue;
          const size_t n = static_cast<size_t>(r2) * w + c2;
          if (mask[n] == 1) mask[n] = 2, stack.push_back(n);
        }
    }
    if (piece.size() <= best.size()) continue;
    best.clear();
    for (size_t k : piece)
      best.push_back({static_cast<double>(k % w) + 0.5, h - static_cast<double>(k / w) - 0.5});
  }
  return best;
}

/// A straight line through points: centroid and unit direction (principal
/// axis); `length`: the points' extent along it.
struct Fit {
  double cx = 0, cy = 0, dx = 1, dy = 0, length = 0;
  double distance(const Pixel& p) const { return std::fabs((p.x - cx) * dy - (p.y - cy) * dx); }
};
inline Fit fit(const std::vector<Pixel>& pts) {
  Fit f;
  for (const Pixel& p : pts) {
    f.cx += p.x / static_cast<double>(pts.size());
    f.cy += p.y / static_cast<double>(pts.size());
  }
  double sxx = 0, syy = 0, sxy = 0;
  for (const Pixel& p : pts) {
    sxx += (p.x - f.cx) * (p.x - f.cx);
    syy += (p.y - f.cy) * (p.y - f.cy);
    sxy += (p.x - f.cx) * (p.y - f.cy);
  }
  const double phi = 0.5 * std::atan2(2 * sxy, sxx - syy);
  f.dx = std::cos(phi);
  f.dy = std::sin(phi);
  double lo = 1e300, hi = -1e300;
  for (const Pixel& p : pts) {
    const double s = (p.x - f.cx) * f.dx + (p.y - f.cy) * f.dy;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  f.length = hi - lo;
  return f;
}

} // namespace line_fit
