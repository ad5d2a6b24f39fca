// The field the main window shows (see main_window.hpp, field()): one owner,
// MainWindow::field_. The field list, the worker's frames, a replay's frames
// and the settings take it from there, and every change goes through
// adopt_field; the view, its colour bar and the exported PNG draw the frame,
// whose field is then the same.

#include <QCheckBox>
#include <QStatusBar>
#include <QStringList>

#include "indentlab/gui/field_bar.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/plots.hpp"
#include "indentlab/ui/field_style.hpp"

namespace indentlab::gui {

void MainWindow::adopt_field(FieldKind field) {
  field_ = field;
  field_bar_->selectField(field);
  controller_.setField(field);
}

void MainWindow::setField(FieldKind field) {
  if (replay_) { // a replay shows only the fields its snapshots hold
    const FieldKind stored = replay_->field(field);
    if (stored != field)
      statusBar()->showMessage(tr("This run stores no snapshots of %1: %2 is shown")
                                   .arg(QString::fromUtf8(ui::field_title(field, scene_.geometry)),
                                        QString::fromUtf8(ui::field_title(stored, scene_.geometry))),
                               8000);
    field = stored;
  }
  if (!field_bar_->selectField(field)) { // not a field of this geometry: the list keeps field_
    field_bar_->selectField(field_);
    return;
  }
  adopt_field(field);
  if (replay_) { // recompute the replay frames' field from the snapshots
    replay_fill_fields();
    show_index(shown_);
  }
}

void MainWindow::show_scene_geometry() {
  if (field_bar_->fieldsGeometry() != scene_.geometry) { // sigma_tt listed in r-z only
    field_bar_->loadFields(scene_.geometry);
    adopt_field(field_bar_->field()); // field_, or the geometry's default if it is not listed
  }
  field_bar_->setSliding(scene_.sliding()); // a live run's and a replay's alike
  const bool axisym = scene_.geometry == Geometry::Axisymmetric;
  view_->setAxisymmetric(axisym, scene_.punch.shape == PunchShape::Sphere ? scene_.punch.radius : 0.0);
  // Painter mode: through OSMesa where it works (setRevolvedView says if not).
  field_bar_->revolvedBox()->setEnabled(axisym);
  if (!axisym) field_bar_->revolvedBox()->setChecked(false);
}

void MainWindow::replay_fill_fields() {
  for (size_t k = 0; k < history_.size(); ++k) {
    const std::string error = replay_->fill_field(history_[k], k, field_);
    if (!error.empty()) show_banner(QString::fromStdString(error));
  }
}

void MainWindow::show_field(const Frame& f) {
  reference_shown_ = reference_.frame_at(f.t);
  plots_->showReferenceFrame(reference_shown_);
  difference_shown_ = false;
  const QString why = difference_ && reference_.pinned()
                          ? ReferencePin::difference(f, reference_shown_, difference_frame_)
                          : QString();
  // A live run's frames from before the field was changed keep the field
  // they were computed with (the solver's state of then is gone): said.
  const QString older = f.field != field_ ? tr("this frame holds %1 (shown before the field changed)")
                                                .arg(QString::fromUtf8(ui::field_title(f.field, f.geometry)))
                                          : QString();
  if (!difference_ || !reference_.pinned() || !why.isEmpty()) {
    QStringList caption;
    if (!older.isEmpty()) caption << older;
    if (!why.isEmpty()) caption << tr("no difference: %1").arg(why);
    view_->setCaption(caption.join(QStringLiteral("; ")));
    view_->setDifferenceMode(false);
    view_->showFrame(f);
    return;
  }
  difference_shown_ = true;
  view_->setCaption(tr("difference: this run − %1").arg(reference_.label()));
  view_->setDifferenceMode(true);
  view_->showFrame(difference_frame_);
}

} // namespace indentlab::gui
