#pragma once
/// @file revolved_scene.hpp
/// The 3-D view of an axisymmetric run (docs/axisymmetric.md):
/// the computed (r, z) half-plane revolved about the axis over 270 degrees,
/// the quarter 270..360 degrees cut away so that the section shows, coloured
/// by the frame's field (the colour map and range rule of the 2-D section),
/// and the punch drawn as a solid of revolution at its current depth. No Qt;
/// used by the GUI's field view and the headless frame exporter alike.
///
/// World coordinates: X = r cos(theta), Y = r sin(theta), Z = -depth (Z up;
/// the solid lies below Z = 0). The cut faces are the half-planes theta = 0
/// (+X) and theta = 270 degrees (-Y). Only the boundary of the solid is
/// built: the two cut faces, the free surface (displaced by u_z) and the
/// outer cylinder r = R; the bottom is never seen from above. The grid is
/// sampled to at most kMaxSamples nodes along r and along z.
///
/// Cost: the topology (cells) is built once per grid and sampling and
/// reused; each update writes the points that move (the surface row, the
/// punch) and the scalars only.

#include <array>
#include <memory>
#include <vector>

#include "indentlab/frame.hpp"
#include "indentlab/ui/field_scene.hpp"

class vtkRenderWindow;
class vtkRenderer;

namespace indentlab::ui {

class RevolvedScene {
public:
  /// Nodes sampled at most along r and along z (strided when the grid has more).
  static constexpr int kMaxSamples = 96;
  /// Angular segments over the 270 degrees revolved (5 degrees each).
  static constexpr int kSegments = 54;
  /// Angle revolved, degrees (the quarter cut is the rest of the turn).
  static constexpr double kRevolvedDegrees = 270.0;

  RevolvedScene();
  ~RevolvedScene();
  RevolvedScene(const RevolvedScene&) = delete;
  RevolvedScene& operator=(const RevolvedScene&) = delete;

  /// Add this scene's renderer to a render window (not owned).
  void attach(vtkRenderWindow* window);
  /// Remove it again (the window then shows whatever else it holds).
  void detach(vtkRenderWindow* window);
  vtkRenderer* renderer();

  /// Rebuild from a frame (values ny*nx, x = r fastest). `punch_sphere_radius`
  /// > 0 draws the punch as a whole ball of that radius (a sphere's face is
  /// known only up to its equator from Frame::face); else the face f(r, t)
  /// revolved, up to the top of the view.
  void update(const Frame& frame, const ViewOptions& options, double punch_sphere_radius = 0);
  /// Colour range used by the last update.
  std::array<double, 2> colour_range() const;
  /// The default camera: looking into the cut from 35 degrees above the surface.
  void reset_camera();
  /// Orbit the camera about the focal point (degrees) and zoom (factor > 1: closer).
  void rotate(double azimuth_deg, double elevation_deg);
  void zoom(double factor);
  void set_viewport(double xmin, double ymin, double xmax, double ymax);

  /// Test access: the revolved solid's points (world X, Y, Z) and their
  /// scalars (the field value each shows), and how many times the topology
  /// was built (once per grid and sampling).
  std::vector<std::array<double, 3>> solid_points() const;
  std::vector<float> solid_scalars() const;
  long solid_cells() const;
  int topology_builds() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace indentlab::ui
