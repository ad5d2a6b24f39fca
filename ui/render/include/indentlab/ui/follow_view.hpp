#pragma once
/// @file follow_view.hpp
/// A field view that follows a sliding punch (docs/sliding.md, "Following
/// the punch"): what both field views (the VTK FieldScene of the frame
/// export, the GUI's painted section) show across when
/// ViewOptions::follow_punch is on. No VTK, no Qt.

#include <array>
#include <optional>

#include "indentlab/frame.hpp"
#include "indentlab/ui/field_scene.hpp"

namespace indentlab::ui {

/// The x-range (d) of the window that follows the punch: [x_p - w/2, x_p +
/// w/2] about the frame's punch_x, w = o.follow_width, or when that is 0 half
/// the frame's whole width (-x0: the scene's grid.width). The view fits this
/// window (its depth as before), so the punch's axis is drawn at the
/// window's centre in every frame; the part of the window beyond the grid
/// shows no field. nullopt (the whole grid is shown) unless o.follow_punch
/// and the frame is a sliding run's whole-width one (Frame::whole_width).
std::optional<std::array<double, 2>> follow_window(const Frame& frame, const ViewOptions& o);

} // namespace indentlab::ui
