#pragma once
/// @file contact_bar.hpp
/// The contact bar of a friction run (docs/friction.md, "In the GUI"): the
/// contact region on the punch's face drawn in pieces by the state of its
/// nodes, stick or slip, for both the VTK scene and the painted view (no
/// VTK, no Qt). Other runs keep their one-coloured bar.
///
/// World coordinates as field_style.hpp: x across (d), Y = -depth (d).

#include <array>
#include <string>
#include <vector>

#include "indentlab/frame.hpp"

namespace indentlab::ui {

/// One run of neighbouring contact nodes in one state: the face's polyline
/// under it, world (x, Y), from one end to the other through the nodes between.
struct ContactBarPiece {
  NodeContact state = NodeContact::Stick; ///< Stick or Slip (a node out of contact has no piece)
  std::vector<std::array<double, 2>> line;
};

/// Whether the frame carries node states to colour the bar by (a friction
/// run's frame: contact_state holds nx values).
bool has_contact_states(const Frame& f);

/// The bar's pieces. Node i covers its cell [x_i - h/2, x_i + h/2] (x_i = i h,
/// mirrored to -x_i when `mirror`; x0 + i h in a whole-width frame); the
/// outermost pieces reach out to the contact's ends where these lie beyond
/// the outermost cells (the sub-grid edge +-X, or contact_left and
/// contact_right). Empty
/// without states or without contact. A contact narrower than one cell is
/// one piece of the centre node's state, one cell wide about the centre.
std::vector<ContactBarPiece> contact_bar_pieces(const Frame& f, bool mirror);

/// The colours (RGB in [0, 1]) of the two states, from the Okabe-Ito
/// palette for colour-blind viewers: stick sky blue (0x56B4E9), slip yellow
/// (0xF0E442), which also differ in lightness (relative luminance 0.41
/// against 0.78: apart in grey on a projector); each piece drawn over a
/// near-black outline that parts it from the field and the punch.
std::array<double, 3> contact_state_colour(NodeContact state);
constexpr std::array<double, 3> kContactBarOutline{0.04, 0.04, 0.05};
/// The width of the bar and of its outline, pixels (the one-coloured bar's is 5).
constexpr double kContactBarWidth = 5.0, kContactBarOutlineWidth = 9.0;

/// A whole-width frame's stick zone (a sliding punch's, not about x = 0):
/// x of the first and last node of the longest run of neighbouring sticking
/// nodes (the leftmost of equal runs), as Simulation::stick_left() and
/// stick_right() find it from the same states; {NaN, NaN} when none sticks.
std::array<double, 2> stick_run(const Frame& f);

/// The legend a lecturer reads: "stick" and "slip", and the stick zone
/// "stick zone |x| <= 0.241 d (0.62 of X)" (r-z: r, a); a whole-width
/// frame's "stick zone x = 0.402 to 0.455 d" (stick_run); or "full slip"
/// when nothing sticks (the centre, for a punch pressed in place) while in contact.
const char* contact_state_name(NodeContact state);
std::string stick_zone_text(const Frame& f);

} // namespace indentlab::ui
