#pragma once
/// @file mach_lines.hpp
/// The Mach fronts of a punch sliding faster than a wave (docs/sliding.md,
/// "Mach fronts"), as the field views draw them: no VTK, no Qt, shared by
/// the VTK FieldScene (the frame export) and the GUI's painted field view.
///
/// World coordinates as field_style.hpp: x across (d), Y = -depth (d).

#include <array>
#include <string>
#include <vector>

#include "indentlab/frame.hpp"

namespace indentlab::ui {

/// One Mach front: the straight line behind a punch sliding at U > c (the
/// frame's punch_speed: the current U(t) when U follows a table), at the
/// angle beta to the surface with sin(beta) = c / U (c = c1 = 1 for P, c2 =
/// sqrt(kappa) for S, in c1).
///
/// It starts on the surface at the contact's leading edge (contact_right;
/// the axis punch_x before contact), where the first waves of the load leave
/// the punch, and runs back into the solid for L = t sqrt(U^2 - c^2): the
/// envelope of the waves sent since t = 0 (each of radius c (t - tau) about
/// where the load was at tau), whose far end touches the circle c t of the
/// start. Ahead of the line the solid has not yet heard of the punch.
struct MachLine {
  char wave = 'P';               ///< 'P' or 'S'
  double angle = 0;              ///< beta (rad) between the front and the surface
  std::array<double, 2> from{};  ///< on the surface (x, Y = 0), world d
  std::array<double, 2> to{};    ///< the far end, world d
  std::array<double, 2> label{}; ///< where its label goes: just past the far end
};

/// The Mach lines of a frame: none unless it is a sliding run's whole-width
/// frame (Frame::whole_width) at t > 0; the S line when punch_speed > c2, the
/// P line too when punch_speed > c1 (P first). Sub-Rayleigh and c_R..c2
/// sliders have none. Cheap (two lines), computed only when asked for.
std::vector<MachLine> mach_lines(const Frame& frame);

/// A line's label: "P  41.8°" (the wave and the angle in degrees, UTF-8).
std::string mach_label(const MachLine& line);

} // namespace indentlab::ui
