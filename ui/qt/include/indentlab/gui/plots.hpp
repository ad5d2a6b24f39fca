#pragma once
/// @file plots.hpp
/// Live plots (Qt Charts, issue 3 item 3): sigma_yy(x,0,t); surface v(x,0,t)
/// with the punch face f(x,t); X(t) with the reference alpha t of docs/method.md
/// section 4 where one applies and the geometric alpha0 line X0(t).
/// Surface curves are drawn mirrored to x < 0 (sigma_yy, v even in x).

#include <optional>
#include <string>
#include <vector>

#include <QWidget>

#include "indentlab/frame.hpp"
#include "indentlab/scene.hpp"

class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;

namespace indentlab::gui {

class PlotPanel : public QWidget {
  Q_OBJECT
public:
  explicit PlotPanel(QWidget* parent = nullptr);

  /// A new run: references, axes, and X(t) cleared.
  void setScene(const Scene& scene);
  /// The contact-edge history to show: the first n samples of (t, sub-grid X).
  void setEdgeHistory(const std::vector<double>& t, const std::vector<double>& X, size_t n);
  /// Surface curves of one frame.
  void showFrame(const Frame& frame);

  /// The series (tests compare them with a batch run; CSV export).
  QLineSeries* stressSeries() const { return stress_; }
  QLineSeries* stressReferenceSeries() const { return stress_ref_; }
  QLineSeries* displacementSeries() const { return v_; }
  QLineSeries* faceSeries() const { return face_; }
  QLineSeries* edgeSeries() const { return edge_; }
  QLineSeries* edgeReferenceSeries() const { return edge_ref_; }
  QLineSeries* edgeGeometricSeries() const { return edge_geo_; }

  /// All series as CSV text (one block per plot).
  std::string csv() const;
  /// The three chart views (PNG export of the plots).
  std::vector<QChartView*> views() const { return {stress_view_, v_view_, edge_view_}; }

private:
  QChartView* make_view(QChart* chart);
  void fit_x_axes(const Frame& frame);

  Scene scene_;
  std::optional<double> alpha_ref_;
  std::string ref_source_;
  bool wedge_rt_ = false; // Robinson-Thompson stress (18) applies
  QChartView *stress_view_, *v_view_, *edge_view_;
  QLineSeries *stress_, *stress_ref_, *v_, *face_, *edge_, *edge_ref_, *edge_geo_;
  QValueAxis *stress_x_, *stress_y_, *v_x_, *v_y_, *edge_x_, *edge_y_;
};

} // namespace indentlab::gui
