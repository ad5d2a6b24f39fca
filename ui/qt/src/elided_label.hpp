#pragma once
/// @file elided_label.hpp
/// A one-line label for texts of any length (a status line naming paths):
/// it shows its text elided in the middle to the width it is given
/// (QFontMetrics::elidedText, Qt::ElideMiddle), the whole text in its
/// tooltip. Its size hints depend on its font only, not on the text, so a
/// long text neither widens the window nor makes a scroll area around it
/// scroll, and a text of any length takes one line.

#include <QLabel>
#include <QString>

namespace indentlab::gui {

class ElidedLabel : public QLabel {
public:
  explicit ElidedLabel(QWidget* parent = nullptr);
  /// Shows `text` (plain, one line), elided to the label's width; the
  /// tooltip holds it whole.
  void setFullText(const QString& text);
  /// The text given, not elided.
  const QString& fullText() const { return full_; }
  /// One line of the font; 20 average characters wide.
  QSize sizeHint() const override;
  /// One line of the font; as wide as the ellipsis and a character each side.
  QSize minimumSizeHint() const override;

protected:
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;

private:
  void elide();
  QSize one_line(int text_width) const;
  QString full_;
};

} // namespace indentlab::gui
