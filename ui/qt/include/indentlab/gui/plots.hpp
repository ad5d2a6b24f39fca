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
/// Compare runs (issue 11, item 3): a pinned reference run's curves stay in
/// all three plots, dashed, while the current run draws over them.

#include <optional>
#include <string>
#include <vector>

#include <QWidget>

#include "indentlab/frame.hpp"
#include "indentlab/gui/plot.hpp"
#include "indentlab/scene.hpp"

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
  /// The pinned run's curves (empty and hidden without a reference).
  PlotSeries* pinnedStressSeries() const { return pin_stress_; }
  PlotSeries* pinnedDisplacementSeries() const { return pin_v_; }
  PlotSeries* pinnedEdgeSeries() const { return pin_edge_; }

  /// All visible series as CSV text (one block per plot).
  std::string csv() const;
  /// The three plots (stress, surface, X(t)).
  std::vector<Plot*> plots() const { return {stress_plot_, v_plot_, edge_plot_}; }

private:
  void fit_x_axes(const Frame& frame);

  Scene scene_;
  std::optional<double> alpha_ref_;
  std::string ref_source_;
  bool wedge_rt_ = false; // Robinson-Thompson stress (18) applies
  bool has_reference_ = false;
  Plot *stress_plot_, *v_plot_, *edge_plot_;
  PlotSeries *stress_, *stress_ref_, *v_, *face_, *edge_, *edge_ref_, *edge_geo_;
  PlotSeries *pin_stress_, *pin_v_, *pin_edge_;
};

} // namespace indentlab::gui
