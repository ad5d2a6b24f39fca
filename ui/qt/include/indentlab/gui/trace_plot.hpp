#pragma once
/// @file trace_plot.hpp
/// Receiver traces (docs/receivers.md): u or v at each receiver against t in
/// a gui::Plot, with the predicted P, S and Rayleigh arrivals of each
/// receiver and the run's events (events.hpp) as vertical markers.

#include <optional>
#include <vector>

#include <QWidget>

#include "indentlab/events.hpp"
#include "indentlab/gui/plot.hpp"
#include "indentlab/receivers.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/units.hpp"

class QComboBox;
class QPushButton;

namespace indentlab::gui {

/// A receiver's name on the field and in the legend: "Rx1" for receiver 0
/// (the arrivals are "P1", "S1" and "R1", Rayleigh's, at receiver 1).
QString receiver_name(std::size_t r);

class TracePlot : public QWidget {
  Q_OBJECT
public:
  explicit TracePlot(QWidget* parent = nullptr);

  /// A new run: the receivers and their predicted arrivals; traces cleared.
  /// The components are named in the scene's geometry (u, v or u_r, u_z).
  void setScene(const Scene& scene);
  /// Append samples: t (n times) and, per sample, count() values of u and of v
  /// (row-major, sample k of receiver r at k * count() + r).
  void append(const std::vector<double>& t, const std::vector<double>& u, const std::vector<double>& v);
  /// Events to mark on the time axis (with the arrivals).
  void setEvents(const std::vector<Event>& events);
  /// 0: u, 1: v.
  void setComponent(int c);
  int component() const { return component_; }
  /// SI scale named in the axis labels (nullopt: dimensionless only).
  void setUnits(const std::optional<UnitScale>& units);

  std::size_t count() const { return positions_.size(); }
  const std::vector<double>& t() const { return t_; }
  /// Samples of receiver r, component c (0: u, 1: v), one per t().
  std::vector<double> trace(std::size_t r, int c) const;
  const std::vector<Arrivals>& arrivals() const { return arrivals_; }
  const std::vector<Event>& events() const { return events_; }
  Plot* plot() const { return plot_; }
  QComboBox* componentBox() const { return component_box_; }

signals:
  /// The user asked to remove receiver r (the list "receiver_list" and the
  /// button "remove_receiver" beside the component).
  void removeRequested(std::size_t r);

private:
  void rebuild_series();
  void update_markers();
  void update_labels();

  Plot* plot_ = nullptr;
  QComboBox* component_box_ = nullptr;
  QComboBox* receiver_box_ = nullptr;
  QPushButton* remove_ = nullptr;
  std::vector<PlotSeries*> series_;
  PointTable positions_;
  std::vector<Arrivals> arrivals_;
  std::vector<Event> events_;
  std::vector<double> t_, u_, v_;
  double t_end_ = 1;
  int component_ = 1;
  Geometry geometry_ = Geometry::Plane; // names the components (u_r, u_z in r-z)
  std::optional<UnitScale> units_;
};

} // namespace indentlab::gui
