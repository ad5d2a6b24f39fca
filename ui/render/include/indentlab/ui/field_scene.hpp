#pragma once
/// @file field_scene.hpp
/// The VTK scene of the half-space (docs/method.md section 5): one module, no Qt,
/// used by the GUI's field view and by the headless frame exporter alike.
/// VTK types stay behind the implementation (F3D's _impl pattern).

#include <array>
#include <memory>
#include <string>

#include "indentlab/frame.hpp"

class vtkRenderWindow;
class vtkRenderer;

namespace indentlab::ui {

/// What the field view shows and how.
struct ViewOptions {
  bool mirror = true;                   ///< draw x < 0 too (u odd, v even; stresses by parity)
  bool follow_range = true;             ///< colour range follows the data (99.5th percentile of |value|,
                                        ///< symmetric about zero for signed fields; the rest saturates)
  double range_min = -1, range_max = 1; ///< used when !follow_range
  bool show_punch = true;               ///< punch face in its current position
  bool show_contact = true;             ///< contact region on the surface
  bool show_wavefronts = false;         ///< P (c1 t) and S (c2 t) fronts
  bool show_rayleigh = false;           ///< Rayleigh point cR t on the surface
  bool show_mach_lines = false;         ///< a sliding punch's P and S Mach fronts (mach_lines.hpp)
  /// A sliding punch's frame: the view shows a window centred on the punch
  /// (follow_view.hpp), and later frames pan the camera with punch_x, a zoom
  /// kept; the punch stays at one place on screen.
  bool follow_punch = false;
  double follow_width = 0; ///< that window's width (d); 0: half the whole width (grid.width)
  bool show_colour_bar = true;
  bool show_time_label = true;
  bool show_punch_state = false;  ///< the time label also gives p and P (impact, load-unload table)
  double view_depth = 0;          ///< depth shown (d); 0: the whole grid
  bool signed_values = false;     ///< values are signed whatever the field (a difference of two runs)
  std::string caption;            ///< a line at the top right (e.g. what a difference is of); "" none
  bool host_draws_labels = false; ///< the colour bar, its title, the time label and the caption are
                                  ///< left to the host (their room kept): the GUI paints them with
                                  ///< QPainter, VTK re-rendered their text on every frame
  std::array<double, 3> background{0.10, 0.11, 0.13};
};

/// Builds and updates the VTK pipeline of one field view.
class FieldScene {
public:
  FieldScene();
  ~FieldScene();
  FieldScene(const FieldScene&) = delete;
  FieldScene& operator=(const FieldScene&) = delete;

  /// Add this scene's renderer to a render window (not owned).
  void attach(vtkRenderWindow* window);
  vtkRenderer* renderer();

  /// Rebuild the data from a frame (colour map, punch, guides, labels).
  /// Call on the thread that owns the render window, outside any lock.
  void update(const Frame& frame, const ViewOptions& options);
  /// Colour range used by the last update.
  std::array<double, 2> colour_range() const;
  /// Reset the camera to show the computed half-space (also done by update()
  /// when the grid, the mirror or the view depth change; pan/zoom otherwise
  /// stay as the user left them).
  void reset_camera();
  /// Where the world point (x, y) (d; y = 0 the surface, up positive) is
  /// drawn by the current camera: display pixels (x right, y up from the
  /// window's bottom left).
  std::array<double, 2> to_display(double x, double y) const;
  /// Part of the window this scene draws in, normalised (default: all of it).
  void set_viewport(double xmin, double ymin, double xmax, double ymax);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace indentlab::ui
