#include "indentlab/gui/trace_plot.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "indentlab/geometry_words.hpp"

namespace indentlab::gui {

namespace {
const QColor kColours[] = {QColor("#1f77b4"), QColor("#d62728"), QColor("#2ca02c"), QColor("#9467bd"),
                           QColor("#ff7f0e"), QColor("#17becf"), QColor("#8c564b"), QColor("#e377c2")};
QString num(double v) {
  return QString::number(v, 'g', 3);
}
} // namespace

QString receiver_name(std::size_t r) {
  return QStringLiteral("Rx%1").arg(r + 1);
}

TracePlot::TracePlot(QWidget* parent) : QWidget(parent) {
  setObjectName("trace_plot");
  auto* l = new QVBoxLayout(this);
  l->setContentsMargins(0, 0, 0, 0);
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Receivers show"), this));
  component_box_ = new QComboBox(this);
  component_box_->addItem(tr("u (along x)"), 0);
  component_box_->addItem(tr("v (into the solid)"), 1);
  component_box_->setCurrentIndex(1);
  bar->addWidget(component_box_);
  bar->addStretch(1);
  receiver_box_ = new QComboBox(this);
  receiver_box_->setObjectName("receiver_list");
  receiver_box_->setToolTip(tr("The receiver to remove"));
  remove_ = new QPushButton(tr("Remove"), this);
  remove_->setObjectName("remove_receiver");
  remove_->setToolTip(tr("Remove the receiver chosen (the run restarts without it)"));
  // Their own row, the list no wider than it must be: the dock keeps its width.
  receiver_box_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  receiver_box_->setMinimumContentsLength(8);
  auto* edit = new QHBoxLayout;
  edit->addWidget(receiver_box_, 1);
  edit->addWidget(remove_);
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (receiver_box_->currentIndex() >= 0)
      emit removeRequested(static_cast<std::size_t>(receiver_box_->currentIndex()));
  });
  l->addLayout(bar);
  l->addLayout(edit);
  plot_ = new Plot(tr("Receiver traces"), tr("t (d/c1)"), tr("v (d)"), this);
  l->addWidget(plot_, 1);
  connect(component_box_, &QComboBox::currentIndexChanged, this,
          [this](int idx) { setComponent(component_box_->itemData(idx).toInt()); });
}

void TracePlot::setScene(const Scene& scene) {
  geometry_ = scene.geometry;
  const GeometryWords& w = geometry_words(geometry_);
  component_box_->setItemText(0, QString::fromUtf8(w.u_caption));
  component_box_->setItemText(1, QString::fromUtf8(w.v_caption));
  positions_ = scene.receivers;
  arrivals_.clear();
  for (const auto& [x, y] : positions_)
    arrivals_.push_back(predicted_arrivals(scene, x, y));
  t_.clear();
  u_.clear();
  v_.clear();
  events_.clear();
  t_end_ = scene.time.t_end;
  plot_->setXRange(0.0, t_end_);
  plot_->resetAutoRanges();
  rebuild_series();
  update_markers();
  update_labels();
  receiver_box_->clear();
  for (std::size_t r = 0; r < positions_.size(); ++r)
    receiver_box_->addItem(
        receiver_name(r) +
        QStringLiteral(" (%1, %2)").arg(num(positions_[r].first), num(positions_[r].second)));
  receiver_box_->setEnabled(!positions_.empty());
  remove_->setEnabled(!positions_.empty());
}

void TracePlot::rebuild_series() {
  for (PlotSeries* s : series_)
    plot_->removeSeries(s);
  series_.clear();
  const std::size_t n = count();
  const auto& src = component_ == 0 ? u_ : v_;
  for (std::size_t r = 0; r < n; ++r) {
    PlotSeries* s = plot_->addSeries(
        receiver_name(r) +
            QStringLiteral(" (%1, %2)").arg(num(positions_[r].first), num(positions_[r].second)),
        kColours[r % 8]);
    QList<QPointF> pts;
    pts.reserve(static_cast<qsizetype>(t_.size()));
    for (std::size_t k = 0; k < t_.size(); ++k)
      pts.append(QPointF(t_[k], src[k * n + r]));
    s->replace(std::move(pts));
    series_.push_back(s);
  }
}

void TracePlot::append(const std::vector<double>& t, const std::vector<double>& u,
                       const std::vector<double>& v) {
  const std::size_t n = count();
  if (n == 0 || t.empty() || u.size() != t.size() * n || v.size() != t.size() * n) return;
  t_.insert(t_.end(), t.begin(), t.end());
  u_.insert(u_.end(), u.begin(), u.end());
  v_.insert(v_.end(), v.begin(), v.end());
  const auto& src = component_ == 0 ? u : v;
  for (std::size_t k = 0; k < t.size(); ++k)
    for (std::size_t r = 0; r < n; ++r)
      series_[r]->append(QPointF(t[k], src[k * n + r]));
}

void TracePlot::setEvents(const std::vector<Event>& events) {
  if (events.size() == events_.size()) return;
  events_ = events;
  update_markers();
}

void TracePlot::update_markers() {
  std::vector<PlotMarker> m;
  for (std::size_t r = 0; r < arrivals_.size(); ++r) {
    const QColor c = kColours[r % 8];
    const QString suffix = arrivals_.size() > 1 ? QString::number(r + 1) : QString();
    m.push_back({arrivals_[r].p, QStringLiteral("P") + suffix, c, Qt::DashLine});
    m.push_back({arrivals_[r].s, QStringLiteral("S") + suffix, c, Qt::DashDotLine});
    m.push_back({arrivals_[r].rayleigh, QStringLiteral("R") + suffix, c, Qt::DotLine});
  }
  for (const Event& e : events_)
    m.push_back({e.t, QString::fromStdString(e.label), QColor("#ff7f0e"), Qt::SolidLine});
  std::vector<PlotMarker> inside;
  for (const auto& k : m)
    if (k.x >= 0 && k.x <= t_end_) inside.push_back(k);
  plot_->setMarkers(std::move(inside));
}

void TracePlot::setComponent(int c) {
  const int next = c == 0 ? 0 : 1;
  if (component_box_->currentIndex() != next) component_box_->setCurrentIndex(next);
  if (next == component_) return;
  component_ = next;
  plot_->resetAutoRanges();
  rebuild_series();
  update_labels();
}

void TracePlot::setUnits(const std::optional<UnitScale>& units) {
  units_ = units;
  update_labels();
}

void TracePlot::update_labels() {
  QString x = tr("t (d/c1)");
  const GeometryWords& w = geometry_words(geometry_);
  QString y = tr("%1 (d)").arg(QString::fromUtf8(component_ == 0 ? w.u : w.v));
  if (units_) {
    x += tr("; 1 d/c1 = %1")
             .arg(QString::fromStdString(format_si(units_->factor(Quantity::Time), Quantity::Time)));
    y += tr("; 1 d = %1")
             .arg(QString::fromStdString(format_si(units_->factor(Quantity::Length), Quantity::Length)));
  }
  plot_->setXLabel(x);
  plot_->setYLabel(y);
  plot_->setTitle(count() == 0 ? tr("Receiver traces: click on the field to place one")
                               : tr("Receiver traces; dashed P, dash-dot S, dotted R: predicted arrivals"));
}

std::vector<double> TracePlot::trace(std::size_t r, int c) const {
  std::vector<double> out;
  const std::size_t n = count();
  if (r >= n) return out;
  const auto& src = c == 0 ? u_ : v_;
  for (std::size_t k = 0; k < t_.size(); ++k)
    out.push_back(src[k * n + r]);
  return out;
}

} // namespace indentlab::gui
