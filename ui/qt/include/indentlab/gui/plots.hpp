#pragma once
/// @file plots.hpp
/// The live plots under the field view (three indentlab::gui::Plot): the
/// contact stress sigma_yy(x,0,t) with Robinson-Thompson's (18) where it
/// applies; the surface v(x,0,t) with the punch face f(x,t), depth (y, into
/// the solid) increasing downwards as in the field view; X(t) with the
/// reference alpha t of docs/method.md section 4 where one applies and the
/// geometric X0(t). Surface curves are drawn mirrored to x < 0 (sigma_yy, v
/// even in x).
///
/// Ranges: the contact stress over the contact (kContactReach half-widths
/// either side), its y range holding the reference curve from the first node
/// out; the surface over the P front. Every plot zooms and pans (Plot).
///
/// Impact and load-unload tables (docs/impact.md): a fourth
/// column with the punch's penetration p(t) and load P(t) (shown for
/// `motion.kind` impact and table), X0 of the actual p(t) in the X(t) plot,
/// and the contact status (separation, landing) found in the load.
///
/// Friction runs (docs/friction.md): a fourth plot beside X(t), the
/// surface shear with the stick zone's edge (ShearPlot), over the contact
/// stress plot's x range; hidden for other contact laws. The X(t) plot
/// gains the stick zone's edge c(t) over the frames kept (showStickHistory).
///
/// Compare runs: a pinned reference run's curves stay in
/// all three plots, dashed, while the current run draws over them.
///
/// Axisymmetric scenes (docs/axisymmetric.md): sigma_zz(r,
/// 0, t), the surface u_z(r, 0, t) and the contact radius a(t), with the
/// quasi-static references of the analytic module (smooth contact):
/// Hertz's pressure -p0 sqrt(1 - r^2/a^2) and a = sqrt(R p) for the sphere
/// and the paraboloid (R = 1/(2b)), Sneddon's -(E* tan_theta / 2)
/// arccosh(a/r) and a = 2 p / (pi tan_theta) for the cone, both at the
/// punch's penetration p of the frame shown.

#include <optional>
#include <string>
#include <vector>

#include <QWidget>

#include "indentlab/events.hpp"
#include "indentlab/frame.hpp"
#include "indentlab/gui/frame_history.hpp"
#include "indentlab/gui/plot.hpp"
#include "indentlab/gui/punch_history.hpp"
#include "indentlab/gui/shear_plot.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/ui/axisym_reference.hpp"

namespace indentlab::gui {

class PlotPanel : public QWidget {
  Q_OBJECT
public:
  explicit PlotPanel(QWidget* parent = nullptr);

  /// A new run: references, axes, and X(t) cleared (a pinned reference stays).
  void setScene(const Scene& scene);
  /// The contact-edge history to show: the first n samples of (t, sub-grid X).
  void setEdgeHistory(const std::vector<double>& t, const std::vector<double>& X, size_t n);
  /// Surface curves of one frame.
  void showFrame(const Frame& frame);
  /// Friction runs: the stick edge c(t) of frames 0..upto of `history` in
  /// the X(t) plot (at most ~2000 points); nothing for other contact laws.
  void showStickHistory(const FrameHistory& history, size_t upto);
  PlotSeries* stickEdgeSeries() const { return stick_; }

  /// Append per-step punch samples (a packet's t, p, t_P, P) to the run's history.
  void appendPunch(const std::vector<double>& t, const std::vector<double>& p, const std::vector<double>& t_P,
                   const std::vector<double>& P);
  /// Draw p(t), P(t) and (impact) the geometric X0(p(t)) up to time t (the frame shown).
  void showPunchUpTo(double t);
  const PunchHistory& punchHistory() const { return punch_; }
  /// The contact status at time t for the status bar: "in contact", "punch
  /// separated at t = ... (rebound ...)", "landed again at t = ..."; "" before
  /// the first touch and for motions that never withdraw.
  QString contactStatus(double t) const;
  /// Mark the run's events (events.hpp) on the time axes: X(t), p(t), P(t).
  void setEvents(const std::vector<Event>& events);
  /// The p(t) and P(t) column is shown (impact and table motions).
  bool punchPlotsShown() const { return punch_shown_; }

  /// Pin a reference run: `label` names it in the legends; its whole X(t)
  /// (t, sub-grid X) is drawn dashed. Its surface curves follow
  /// showReferenceFrame.
  void setReference(const QString& label, const std::vector<double>& t, const std::vector<double>& X);
  /// The reference run's surface curves at the time shown (nullptr: none).
  void showReferenceFrame(const Frame* frame);
  void clearReference();
  bool hasReference() const { return has_reference_; }

  /// The series (tests compare them with a batch run; CSV export).
  PlotSeries* stressSeries() const { return stress_; }
  PlotSeries* stressReferenceSeries() const { return stress_ref_; }
  PlotSeries* displacementSeries() const { return v_; }
  PlotSeries* faceSeries() const { return face_; }
  PlotSeries* edgeSeries() const { return edge_; }
  PlotSeries* edgeReferenceSeries() const { return edge_ref_; }
  PlotSeries* edgeGeometricSeries() const { return edge_geo_; }
  /// The quasi-static contact radius of the axisymmetric references at
  /// penetration p (Hertz or Sneddon, d); nullopt where none applies.
  std::optional<double> quasiStaticRadius(double p) const;
  /// p(t) (t, p) and P(t) (t_P, P): the run file's series up to the frame shown.
  PlotSeries* penetrationSeries() const { return pen_; }
  PlotSeries* loadSeries() const { return load_; }
  /// The surface shear plot (shown for friction contact only).
  ShearPlot* shearPlot() const { return shear_plot_; }
  /// The pinned run's curves (empty and hidden without a reference).
  PlotSeries* pinnedStressSeries() const { return pin_stress_; }
  PlotSeries* pinnedDisplacementSeries() const { return pin_v_; }
  PlotSeries* pinnedEdgeSeries() const { return pin_edge_; }

  /// All visible series as CSV text (one block per plot).
  std::string csv() const;
  /// The plots: stress, surface, X(t), then p(t) and P(t) (hidden unless punchPlotsShown()).
  std::vector<Plot*> plots() const { return {stress_plot_, v_plot_, edge_plot_, pen_plot_, load_plot_}; }

  /// The contact-stress plot's x range: kContactReach times the contact's
  /// half-width either side (the run's edge or the reference's, the wider;
  /// at least kMinContactCells cells), rounded up to a tick step. The surface
  /// plot's: the P front, 1.1 c1 t.
  static constexpr double kContactReach = 3.0;
  static constexpr double kMinContactCells = 4.0;

private:
  void fit_x_axes(const Frame& frame, double reference_half_width);

  Scene scene_;
  std::optional<double> alpha_ref_;
  std::string ref_source_;
  bool wedge_rt_ = false;             // Robinson-Thompson stress (18) applies
  std::optional<double> wedge_alpha_; // its alpha, relation (19), for the scene's kappa, tan theta and V
  ui::AxisymReference axisym_ref_;    // Hertz or Sneddon (r-z, smooth), the exporter's too
  bool has_reference_ = false;
  Plot *stress_plot_, *v_plot_, *edge_plot_, *pen_plot_, *load_plot_;
  ShearPlot* shear_plot_;
  PlotSeries* stick_; // c(t), friction runs only
  QWidget* punch_column_;
  PlotSeries *stress_, *stress_ref_, *v_, *face_, *edge_, *edge_ref_, *edge_geo_, *pen_, *load_;
  PunchHistory punch_;
  bool punch_shown_ = false;
  size_t punch_drawn_ = static_cast<size_t>(-1); // samples drawn at the last showPunchUpTo
  PlotSeries *pin_stress_, *pin_v_, *pin_edge_;
};

} // namespace indentlab::gui
