#pragma once
/// @file drawn_text.hpp
/// Where a widget painted its text (docs/gui.md, Layouts): every label of
/// the plots, the field view's overlays and the speed gauge is drawn through
/// a DrawnTextLog, which records the box the text fills and the rectangle it
/// was allowed, in widget pixels. text_layout_problems() checks such a list
/// for text over text and text cut at an edge; the layout tests run it at
/// the window sizes and in presenter mode.

#include <vector>

#include <QFont>
#include <QPointF>
#include <QRectF>
#include <QString>

class QPainter;

namespace indentlab::gui {

/// One piece of text as painted, widget pixels (after the painter's transform).
struct DrawnText {
  QString text;   ///< as drawn (after any eliding)
  QRectF box;     ///< the box its line(s) fill: advance width x line height(s)
  QRectF allowed; ///< the rectangle drawText clipped it to (the widget's when unclipped)
};

/// The texts of one paint, recorded as they are drawn.
class DrawnTextLog {
public:
  void clear() { items_.clear(); }
  /// QPainter::drawText(rect, flags, text), recorded: its box is the
  /// bounding rectangle Qt lays the text out in, its allowed rectangle
  /// `rect` (the widget's with Qt::TextDontClip).
  void draw(QPainter& p, const QRectF& rect, int flags, const QString& text, QRectF* bounding = nullptr);
  /// QPainter::drawText(baseline, text), recorded (unclipped).
  void draw(QPainter& p, const QPointF& baseline, const QString& text);
  const std::vector<DrawnText>& items() const { return items_; }
  void append(const std::vector<DrawnText>& more) { items_.insert(items_.end(), more.begin(), more.end()); }

private:
  void add(QPainter& p, const QString& text, const QRectF& box, const QRectF& allowed);
  std::vector<DrawnText> items_;
};

/// What is wrong with a layout of texts in a widget of rectangle `widget`:
/// one line per problem ("overlap: 'A' [x,y wxh] and 'B' [...]", "cut:
/// 'A' ..."), empty if none. Two boxes overlap when their intersection is
/// wider and taller than `slack` pixels; a text is cut when its box leaves
/// its allowed rectangle or the widget by more than `slack`. Texts with
/// empty text or empty boxes are ignored.
std::vector<QString> text_layout_problems(const std::vector<DrawnText>& texts, const QRectF& widget,
                                          double slack = 0.5);

/// `base` with its size multiplied by `factor` (point or pixel size, as it is
/// set): the labels of presenter mode.
QFont scaled_font(const QFont& base, double factor);

} // namespace indentlab::gui
