#pragma once
/// @file surface_plots.hpp
/// Surface plots beside the field (the frame exporter's "--layout plots"):
/// sigma_yy(x, 0, t); v(x, 0, t) with the punch face f(x, t); X(t). In r-z
/// sigma_zz(r, 0, t), u_z(r, 0, t) and a(t), with the quasi-static references
/// of AxisymReference (Hertz, Sneddon) dashed, as the GUI's plots. VTK
/// charts in renderers of their own, sharing the render window through
/// viewports. No Qt.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "indentlab/frame.hpp"
#include "indentlab/scene.hpp"

class vtkRenderWindow;

namespace indentlab::ui {

class SurfacePlots {
public:
  /// punch: a fourth chart, the punch's penetration p(t) (left axis) and
  /// load P(t) (right axis), for impacts and load-unload tables.
  explicit SurfacePlots(bool punch = false);
  ~SurfacePlots();
  SurfacePlots(const SurfacePlots&) = delete;
  SurfacePlots& operator=(const SurfacePlots&) = delete;

  /// Add the three chart renderers to a window (not owned), stacked in the
  /// normalised viewport {xmin, ymin, xmax, ymax}.
  void attach(vtkRenderWindow* window, const std::array<double, 4>& viewport);
  /// The scene the frames come from: its axisymmetric reference (none in
  /// plane strain or without a theory), the a(t) of a prescribed motion drawn
  /// at once; an impact's follows update_punch (the punch's own p(t)).
  void set_scene(const Scene& scene);
  /// Redraw from a frame and the contact-edge history (t[k], X[k]); t_end
  /// fixes the time axis. Axis ranges only grow during a run (no jumping).
  void update(const Frame& frame, const std::vector<double>& t, const std::vector<double>& X, double t_end);
  /// The punch chart (if any): p[k] at t[k], P[k] at t[k] - load_lag (the
  /// time the load refers to, RunRecorder::load_lag()).
  void update_punch(const std::vector<double>& t, const std::vector<double>& p, const std::vector<double>& P,
                    double load_lag, double t_end);

  /// The reference curves as drawn (tests): sigma_zz(r, 0) of the last
  /// frame (r, value) and a(t) (t, a); empty when none applies.
  std::vector<std::array<double, 2>> stress_reference() const;
  std::vector<std::array<double, 2>> radius_reference() const;
  /// The charts' titles, top to bottom (tests).
  std::vector<std::string> titles() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace indentlab::ui
