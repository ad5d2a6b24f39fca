// The time readout under the field view (see time_readout.hpp).

#include "time_readout.hpp"

#include <algorithm>

#include <QEvent>
#include <QFontMetrics>

#include "indentlab/gui/main_window.hpp"

namespace indentlab::gui {

TimeReadout::TimeReadout(QWidget* parent) : QLabel(MainWindow::tr("t = 0"), parent) {
  setObjectName("time_readout");
  fit();
}

void TimeReadout::changeEvent(QEvent* event) {
  QLabel::changeEvent(event);
  if (event->type() == QEvent::FontChange) fit();
}

void TimeReadout::fit() {
  const QFontMetrics fm(font());
  const int wide =
      fm.horizontalAdvance(MainWindow::tr("t = %1  (step %2)").arg(8888.8888, 0, 'f', 4).arg(8888888));
  setFixedSize(std::max(150, wide + 8), fm.height() + 2);
}

} // namespace indentlab::gui
