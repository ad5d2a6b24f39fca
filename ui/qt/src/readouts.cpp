// The window's readouts (see readouts.hpp).

#include "indentlab/gui/readouts.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>

#include <QAbstractTextDocumentLayout>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QResizeEvent>
#include <QStatusBar>
#include <QTextDocument>

#include "indentlab/analytic.hpp"
#include "indentlab/diagnostics.hpp"
#include "indentlab/events.hpp"
#include "indentlab/gui/speed_gauge.hpp"

namespace indentlab::gui {

/// A label of one line of rich text that lays the text out when it is set
/// (or the label's size or font change) and paints that layout as QLabel
/// paints its own (Gui.SpeedLineIsPaintedAsQLabelPaintsIt compares them
/// pixel for pixel). QLabel lays its rich text out inside its paintEvent,
/// and the document's layout then asks for a repaint of the label after
/// the paint under way: a second paint and flush to the X server (a round
/// trip) in most redraws while a run goes. text() is the rich text shown;
/// QLabel's own document is built only when its size hint is asked for.
class RichTextLine : public QLabel {
public:
  explicit RichTextLine(QWidget* parent) : QLabel(parent) {
    setTextFormat(Qt::RichText);
    doc_.setUndoRedoEnabled(false);
    doc_.setDocumentMargin(0); // the root frame's margin, as QLabel sets it
    lay_out();
  }
  /// Shows `html`, laid out now.
  void showText(const QString& html) {
    if (html == text()) return;
    setText(html);
    doc_.setHtml(html);
  }

protected:
  void resizeEvent(QResizeEvent* event) override {
    QLabel::resizeEvent(event);
    lay_out();
  }
  void changeEvent(QEvent* event) override {
    QLabel::changeEvent(event);
    if (event->type() == QEvent::FontChange) lay_out();
  }
  // As QLabel::paintEvent draws rich text: the document in the contents
  // rectangle less the margin, centred vertically, clipped to that
  // rectangle, the palette's Text the label's foreground colour.
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    const QRectF cr = document_rect();
    const qreal h = doc_.documentLayout()->documentSize().height();
    const qreal yo = alignment() & Qt::AlignVCenter  ? std::max((cr.height() - h) / 2, qreal(0))
                     : alignment() & Qt::AlignBottom ? std::max(cr.height() - h, qreal(0))
                                                     : qreal(0);
    const QRect lr = QRectF(cr.x(), cr.y() + yo, cr.width(), cr.height()).toAlignedRect();
    QAbstractTextDocumentLayout::PaintContext context;
    context.palette = palette();
    if (foregroundRole() != QPalette::Text && isEnabled())
      context.palette.setColor(QPalette::Text, context.palette.color(foregroundRole()));
    p.translate(lr.topLeft());
    p.setClipRect(lr.translated(-lr.x(), -lr.y()));
    doc_.documentLayout()->draw(&p, context);
  }

private:
  QRectF document_rect() const {
    return QRectF(contentsRect().adjusted(margin(), margin(), -margin(), -margin()));
  }
  // What the layout depends on besides the text: the font, the alignment, the width.
  void lay_out() {
    doc_.setDefaultFont(font());
    QTextOption option = doc_.defaultTextOption();
    option.setAlignment(alignment());
    option.setWrapMode(QTextOption::ManualWrap);
    doc_.setDefaultTextOption(option);
    doc_.setTextWidth(document_rect().width());
  }
  QTextDocument doc_;
};

/// The speed readout's labels in a box of a size of its own: the speed's
/// line ("speed_readout", rich text: the number and the regime's word in
/// bold, the word in the regime's colour) changes every frame, and a label
/// in a layout posts a layout request to its parent on each change
/// (QWidget::updateGeometry), which relaid out the row, the field pane and
/// the splitter. The box has no layout: the speed's line fills its top, the
/// lines under it ("speed_levels": cR, c2, c1 and the reference, plain text,
/// set once a scene) the rest, and the box's size is the largest the labels
/// have asked for since the scene was set (grown, and relaid out, only when
/// a text needs more). The constant lines have a label of their own so that
/// the rich text laid out and painted every frame is the one line that
/// changes (its layout was a tenth of the GUI thread's instructions in a
/// running redraw when it held all three lines).
class SpeedTextBox : public QWidget {
public:
  explicit SpeedTextBox(QWidget* parent)
      : QWidget(parent), label_(new RichTextLine(this)), levels_(new QLabel(this)) {
    levels_->setObjectName("speed_levels");
    levels_->setTextFormat(Qt::PlainText);
  }
  RichTextLine* label() const { return label_; }
  QLabel* levels() const { return levels_; }
  QSize sizeHint() const override { return hint_; }
  QSize minimumSizeHint() const override { return hint_; }
  /// Starts the size over from the labels' present texts (a new scene).
  void refit() {
    fitted_.clear();
    hint_ = QSize();
    line_h_ = 0;
    fit();
  }
  /// Grows the size to hold the labels' present texts. Measured (a layout
  /// of the rich text, as costly as the relayout it saves) only when the
  /// speed's text differs from the last one measured in more than its digits.
  void fit() {
    QString shape = label_->text();
    for (QChar& c : shape)
      if (c.isDigit()) c = QLatin1Char('0');
    if (shape == fitted_) return;
    fitted_ = shape;
    line_h_ = std::max(line_h_, label_->sizeHint().height());
    const QSize lv = levels_->text().isEmpty() ? QSize() : levels_->sizeHint();
    const QSize need =
        hint_.expandedTo(QSize(std::max(label_->sizeHint().width(), lv.width()), line_h_ + lv.height()));
    place();
    if (need == hint_) return;
    hint_ = need;
    updateGeometry();
  }

protected:
  void resizeEvent(QResizeEvent*) override { place(); }

private:
  void place() {
    label_->setGeometry(0, 0, width(), std::min(height(), line_h_));
    levels_->setGeometry(0, label_->height(), width(), std::max(0, height() - label_->height()));
  }
  RichTextLine* label_;
  QLabel* levels_;
  QSize hint_;
  int line_h_ = 0; ///< the speed line's height, the largest asked for since the scene was set
  QString fitted_; ///< the last text measured, its digits as 0
};

/// A status bar label in a box of its own, at the fixed width of the
/// widest text it is to show: a label in the bar's layout posts a layout
/// request on every change of text (QLabel::setText calls updateGeometry
/// unless the label's size is fixed in both directions), and the bar's
/// relayout relaid out the whole window (QLayout::activate updates the
/// geometry of the widget it lays out). The box has no layout and its
/// label a fixed size (the box's): a new text only repaints the label.
class StatusTextBox : public QWidget {
public:
  explicit StatusTextBox(QLabel* label) : label_(label) { label_->setParent(this); }
  QSize sizeHint() const override { return hint_; }
  QSize minimumSizeHint() const override { return hint_; }
  /// Width to hold `widest` (its digits as 8s) in the label's font; the
  /// bar is relaid out only when that width or the font changes.
  void fitTo(QString widest) {
    for (QChar& c : widest)
      if (c.isDigit()) c = QLatin1Char('8');
    const QFont font = label_->font();
    if (widest == fitted_ && font == font_) return;
    fitted_ = widest;
    font_ = font;
    const QFontMetrics fm(font);
    const QSize hint(fm.horizontalAdvance(widest) + 2 * label_->margin() + 4,
                     fm.height() + 2 * label_->margin());
    if (hint == hint_) return;
    hint_ = hint;
    setFixedWidth(hint.width());
    updateGeometry();
  }

protected:
  void resizeEvent(QResizeEvent*) override { label_->setFixedSize(size()); }

private:
  QLabel* label_;
  QSize hint_;
  QString fitted_; ///< the widest text fitted, its digits as 8s
  QFont font_;     ///< the font it was fitted in
};

EdgeSpeedRow::EdgeSpeedRow(QWidget* parent) : QWidget(parent) {
  setObjectName("speed_row");
  auto* rl = new QHBoxLayout(this);
  rl->setContentsMargins(4, 0, 4, 2);
  gauge_ = new SpeedGauge(this);
  gauge_->setMinimumWidth(220);
  text_box_ = new SpeedTextBox(this);
  text_ = text_box_->label();
  text_->setObjectName("speed_readout");
  text_->setTextFormat(Qt::RichText); // short lines, no word wrap: a fixed height
  caption_ = new QLabel(gauge_->caption(), this);
  caption_->setObjectName("speed_caption");
  rl->addWidget(caption_);
  rl->addWidget(gauge_, 1);
  rl->addWidget(text_box_, 1);
}

void EdgeSpeedRow::setScene(const Scene& scene) {
  changing_ = scene.motion.kind == MotionKind::Impact || scene.motion.kind == MotionKind::Table;
  dt_ = scene.dt();
  dx_ = scene.grid.dx;
  kappa_ = scene.material.kappa;
  // The reference (relation (19): a root of an integral equation) and the
  // lines that name it depend on the scene alone: computed once here.
  reference_ = reference_contact_speed(scene);
  QString levels = tr("cR = %1, c2 = %2, c1 = 1")
                       .arg(analytic::rayleigh_speed(kappa_), 0, 'f', 4)
                       .arg(std::sqrt(kappa_), 0, 'f', 4);
  if (reference_)
    levels += tr("\nreference, %1: %2 c1")
                  .arg(QString::fromStdString(reference_contact_speed_source(scene)))
                  .arg(*reference_, 0, 'f', 4);
  gauge_->setMaterial(kappa_);
  gauge_->setSceneGeometry(scene.geometry);
  caption_->setText(gauge_->caption());
  gauge_->setSpeed(std::nullopt, reference_);
  text_box_->levels()->setText(levels);
  text_box_->label()->showText(QString());
  text_box_->refit();
}

void EdgeSpeedRow::showSpeed(const std::vector<double>& t, const std::vector<double>& X, size_t n) {
  // alpha = dX/dt (da/dt in r-z) at the newest sample shown: live_edge_speed
  // (speed_gauge.hpp), over at least the lessons' smoothing window
  // (2 kEdgeSpeedWindow) for an impact or a table, whose edge speed changes
  // through the run (supersonic, transonic, sub-Rayleigh, receding), and over
  // the last fifth of the time so far for a prescribed motion; either way
  // over at least one grid cell of the edge's motion.
  std::optional<double> alpha;
  if (n >= 3 && n <= t.size()) {
    const double t_now = t[n - 1];
    const double window = changing_ ? 2 * kEdgeSpeedWindow : std::max(0.2 * t_now, 8 * dt_);
    alpha = live_edge_speed(t, X, n, dx_, window);
  }
  gauge_->setSpeed(alpha, reference_);
  QString text;
  if (alpha) {
    const SpeedReadout r = speed_readout(*alpha, kappa_, 4);
    text = tr("%1 = <b>%2</b> c1 &nbsp; <span style='color:%3'><b>%4</b></span>")
               .arg(gauge_->speedSymbol(), r.number, r.colour.name(), r.word);
  } else {
    text = tr("%1: —").arg(gauge_->speedSymbol());
  }
  text_box_->label()->showText(text);
  text_box_->fit();
}

QString count_noun(long n, const QString& one, const QString& many) {
  return QStringLiteral("%1 %2").arg(n).arg(n == 1 ? one : many);
}

void AdvanceRate::sample(double wall, int step) {
  samples_.emplace_back(wall, step);
  // Keep the newest sample before the window too: the rate spans the whole window.
  size_t drop = 0;
  while (drop + 1 < samples_.size() && samples_[drop + 1].first <= wall - window_)
    ++drop;
  samples_.erase(samples_.begin(), samples_.begin() + static_cast<std::ptrdiff_t>(drop));
}

double AdvanceRate::rate() const {
  if (samples_.size() < 2) return 0;
  const auto& [t0, s0] = samples_.front();
  const auto& [t1, s1] = samples_.back();
  return t1 > t0 ? (s1 - s0) / (t1 - t0) : 0.0;
}

/// The widest rate the status bar holds, steps a second: 8 digits, 10 ns a
/// step. Near the smallest grid the scene validator allows (the damping
/// layer's 4 cells each side, 4 more beyond the contact region), fig2 on
/// 19 x 19 points steps 1.7e5 times a second (indentlab-batch, 2 cores under
/// a load of 3); the advance shown is at most about the solver's rate.
constexpr int kWidestStepRate = 99'999'999;

StatusReadouts::StatusReadouts(QStatusBar* bar)
    : state_(new QLabel), step_(new QLabel), rate_(new QLabel), fps_(new QLabel), contact_(new QLabel),
      step_box_(new StatusTextBox(step_)), rate_box_(new StatusTextBox(rate_)),
      fps_box_(new StatusTextBox(fps_)) {
  contact_->setObjectName("contact_status");
  rate_->setObjectName("rate_readout");
  contact_->setStyleSheet("QLabel { color: #7a3fb0; font-weight: bold; }");
  for (QWidget* w : std::initializer_list<QWidget*>{contact_, state_, step_box_, rate_box_, fps_box_})
    bar->addPermanentWidget(w);
}

void StatusReadouts::show(const StatusLine& s) {
  const Frame* f = s.frame;
  const int total = s.total_steps;
  state_->setText(s.state);
  step_->setText(tr("step %1/%2   t = %3").arg(f ? f->step : 0).arg(total).arg(f ? f->t : 0.0, 0, 'f', 4));
  // What the user sees advance, then what the solver could do (its stepping
  // time only): a paced run shows 30 frames a second whatever the capacity.
  rate_->setText(s.replay ? QString()
                          : tr("advancing %1 steps/s; solver capacity %2 steps/s")
                                .arg(s.advance_rate, 0, 'f', 0)
                                .arg(s.steps_per_second, 0, 'f', 0));
  rate_->setToolTip(s.replay ? QString()
                             : tr("The run shown advances %1 steps a second; the solver steps at %2 a second "
                                  "(%3 Mcell/s) over its stepping time alone, paced or not")
                                   .arg(s.advance_rate, 0, 'f', 0)
                                   .arg(s.steps_per_second, 0, 'f', 0)
                                   .arg(s.cells_per_second / 1e6, 0, 'f', 1));
  fps_->setText(tr("redraw %1/s").arg(s.redraw_rate, 0, 'f', 0));
  contact_->setText(s.contact);
  // The readouts that change every frame take the width of their widest text
  // in this run (digits as 8s), fixed: "step 99" -> "step 100" no longer
  // moves the labels beside them nor re-lays out the bar.
  step_box_->fitTo(tr("step %1/%2   t = %3").arg(total).arg(total).arg(std::max(1.0, s.t_end), 0, 'f', 4));
  rate_box_->fitTo(
      s.replay
          ? QString()
          : tr("advancing %1 steps/s; solver capacity %2 steps/s").arg(kWidestStepRate).arg(kWidestStepRate));
  fps_box_->fitTo(tr("redraw %1/s").arg(999));
}

QString StatusReadouts::contact() const {
  return contact_->text();
}

} // namespace indentlab::gui
