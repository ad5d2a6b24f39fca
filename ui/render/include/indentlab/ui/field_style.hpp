#pragma once
/// @file field_style.hpp
/// What the field view draws, independent of how (no VTK, no Qt): shared by
/// the VTK FieldScene of the headless exporter and the GUI's QPainter field
/// view (ui/qt FieldView), so that both show the same colours, ranges,
/// fronts and labels.
///
/// World coordinates: x across (d), world Y = -depth (d): the solid lies
/// below the surface Y = 0, the punch above it.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "indentlab/frame.hpp"
#include "indentlab/row_kernel.hpp"

namespace indentlab::ui {

/// Parity of a field under x -> -x (u odd, v even; docs/method.md section 3.3).
bool field_is_odd(FieldKind k);
/// The sign that draws a frame's field at -x from its value at x. Plane
/// strain: -1 for the odd fields (field_is_odd), else 1. Axisymmetric: the
/// section at -r is the half-plane theta + pi, where every field (u_r, u_z,
/// the stresses in polar components) takes the value it has at r: always 1.
float mirror_sign(const Frame& frame);
/// Short title of a field ("sigma_yy", "div u", ...).
const char* field_title(FieldKind k);
/// The title in the frame's coordinates: axisymmetric fields are named in
/// (r, z) ("u_r", "sigma_zz", "sigma_rz"), plane ones as field_title.
const char* field_title(FieldKind k, Geometry geometry);

/// Colour table of 256 entries, 0xRRGGBB: diverging (blue - near-black -
/// orange, for signed fields centred on zero) or sequential (black - purple
/// - orange - pale yellow, for magnitudes). Both made for a dark background.
const std::array<std::uint32_t, 256>& colour_table(bool diverging);
/// The colour of a value outside any range (NaN).
constexpr std::uint32_t kNanColour = 0x808080;

/// The automatic colour range of a frame: the 99.5th percentile m of |value|
/// (of value for unsigned values) over the rows 0..rows-1 shown, [-m, m] for
/// signed values, [0, m] else (the rest saturates); at least 1e-6 wide. Over
/// a sample of every node, or of every k-th for more than 2^17 of them.
/// is_signed: field_is_signed(frame.field), or true for a difference.
std::array<double, 2> follow_colour_range(const Frame& frame, int rows, bool is_signed);

/// A colour range that leaves a singular point out (the GUI's field view):
/// the `percentile`-th percentile m of |value| (of value for unsigned
/// values) over the disturbed nodes of the rows shown, those whose value is
/// not exactly zero (the half-space starts at rest, so nodes the P front has
/// not reached hold zeros that would otherwise make the percentile pick the
/// largest few values near a tip), [-m, m] or [0, m]; sampled as
/// follow_colour_range. `clipped`: some values lie outside (they saturate).
struct ClippedRange {
  std::array<double, 2> range{0, 1};
  bool clipped = false;
  double percentile = 99;
};
ClippedRange clipped_colour_range(const Frame& frame, int rows, bool is_signed, double percentile = 99);

/// The pixels of a view of the field: column k's centre at world x =
/// x0 + k * step, row m's centre at world Y = Y0 - m * step (rows downwards).
struct PixelGrid {
  double x0 = 0, Y0 = 0, step = 1; ///< world (d); step > 0, d per pixel
  int width = 0, height = 0;       ///< pixels
};

/// The field of a frame colour mapped at the centres of a grid of pixels
/// (0xffRRGGBB words, row m at out + m * stride): the value interpolated
/// bilinearly between the four nearest nodes (nodes at x = i h, Y = -j h,
/// mirrored to x < 0 by mirror_sign when `mirror`; a whole-width frame's nodes
/// at x0 + i h, never mirrored; beyond the outer nodes the
/// edge value), then mapped through colour_table(is_signed) over `range` as
/// the field view does (256 bins, the ends saturate, kNanColour where the
/// value is not finite). Only the rows 0..rows-1 (the depth shown) are read.
/// The work is one per pixel, whatever the grid: the GUI's painter draws a
/// 1601 x 801-node field of the 4x finer grid into the ~0.4 Mpixel it covers
/// without colour mapping every node first (docs/engineering/gui.md).
void resample_field(const Frame& frame, bool mirror, int rows, const std::array<double, 2>& range,
                    bool is_signed, const PixelGrid& grid, std::uint32_t* out, std::ptrdiff_t stride);

/// resample_field with the given CPU version of its rows (row_kernel.hpp;
/// resample_field takes the solver's, row_kernel_in_use()): the portable one
/// interpolates the nodes read into a line a row, the AVX2 and AVX-512 ones
/// gather each pixel's four nodes, 8 or 16 pixels at once. Every version
/// gives the same bytes. `kernel`: one of supported_row_kernels(); for
/// tests comparing the versions.
void resample_field_with(RowKernel kernel, const Frame& frame, bool mirror, int rows,
                         const std::array<double, 2>& range, bool is_signed, const PixelGrid& grid,
                         std::uint32_t* out, std::ptrdiff_t stride);

/// A wave front of speed c at time t from a contact region of half-width X
/// (d): the circle c t about the origin while X <= c t, else the circle plus
/// its tangents from (+-X, 0) (head waves). World points (x, Y), x >= 0 only
/// unless mirrored. label: where its letter goes. Empty for t <= 0.
std::vector<std::array<double, 2>> front_polyline(double c, double t, double X, bool mirror,
                                                  std::array<double, 2>* label = nullptr);

/// A colour bar title for the range: "u\n[1e-3 d]", the power of ten chosen
/// so that the labels stay short; *scale is the factor the labels take.
std::string colour_bar_title(FieldKind k, const std::array<double, 2>& range, double* scale,
                             Geometry geometry = Geometry::Plane);

/// The contact edge a field view marks: the sub-grid edge X (d) where the
/// frame has one, else the grid edge; negative before contact.
double shown_edge(const Frame& frame);

/// The time label of a field view: "t = 0.500 d/c1   X = 0.1234 d" ("a" for
/// the contact radius of an axisymmetric frame, "X = -" before contact);
/// with show_punch_state followed by "   p = 0.0100  P = 0.2000" or, out of
/// contact, "   p = 0.0100  punch free". The load is named by load_symbol.
/// One rule for the section, the revolved view and the GUI's painted label.
std::string time_label_text(const Frame& frame, bool show_punch_state);
/// The name of a frame's load: "P" in plane strain (per unit length of the
/// punch, P = -2 Int_0^X sigma_yy dx, in (lam + 2 mu) d), "F" in r-z (the total
/// force F = -2 pi Int_0^a sigma_zz r dr, in (lam + 2 mu) d^2).
const char* load_symbol(Geometry geometry);
/// The name of a field in the geometry's own components, for file names and
/// scripts: to_string(k) in plane strain ("u", "v", "sigma_yy", ...); in r-z
/// "u_r", "u_z", "sigma_rr", "sigma_zz", "sigma_rz" for the five polar
/// components, to_string(k) for the others ("sigma_tt", "div", "speed", ...).
const char* field_name(FieldKind k, Geometry geometry);

} // namespace indentlab::ui
