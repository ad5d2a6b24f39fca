#pragma once
// The time readout under the field view (main_window.cpp).

#include <QLabel>

namespace indentlab::gui {

/// The time readout under the view: a fixed size (the widest text of a run
/// up to 10^7 steps), made again when the font changes (presenter mode).
/// Its text changes every frame, and a label whose minimum and maximum
/// sizes differ invalidates its parent's layout on each change
/// (QWidget::updateGeometry), which relays out the field pane and the
/// splitter (QLabel::sizeHint, QBoxLayout::heightForWidth in a profile of
/// idle redraws).
class TimeReadout : public QLabel {
public:
  explicit TimeReadout(QWidget* parent);

protected:
  void changeEvent(QEvent* event) override;

private:
  void fit();
};

} // namespace indentlab::gui
