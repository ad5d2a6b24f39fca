// The main window's files: save and open (replay) a run, export the view and
// the plot data, and the settings kept between sessions (RunReplay,
// view_export, WindowSettings do the work; see main_window.hpp).

#include <exception>
#include <optional>
#include <string>

#include <QCheckBox>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>

#include "indentlab/files.hpp"
#include "indentlab/gui/field_bar.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/plots.hpp"
#include "indentlab/gui/run_toolbar.hpp"
#include "indentlab/gui/scene_panel.hpp"
#include "indentlab/ui/field_style.hpp"
#include "view_export.hpp"
#include "window_settings.hpp"

namespace indentlab::gui {

QString MainWindow::dialog_dir() const {
  return options_.use_settings ? WindowSettings::dialog_dir() : QString();
}

// --- files -------------------------------------------------------------------

bool MainWindow::saveRun(const QString& chosen) {
  // Open lists "*.h5": a name without a suffix gets it (the dialog may not add it).
  const QString path = QFileInfo(chosen).suffix().isEmpty() ? chosen + QStringLiteral(".h5") : chosen;
  try {
    if (replay_) {
      copy_file_atomically(replay_->path(), path.toStdString());
    } else {
      controller_.saveRun(path.toStdString());
    }
  } catch (const std::exception& e) {
    show_banner(tr("Save failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  statusBar()->showMessage(tr("Run saved to %1").arg(path), 5000);
  if (options_.use_settings) WindowSettings::remember_dialog_dir(path);
  return true;
}

bool MainWindow::openRun(const QString& path) {
  std::optional<RunReplay> replay;
  try {
    replay.emplace(path.toStdString());
  } catch (const std::exception& e) {
    show_banner(tr("Cannot open the run: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  controller_.stop();
  scene_ = replay->scene();
  panel_->setScene(scene_);
  start_run(true); // resets the views; the paused run is replaced by the replay below
  controller_.stop();
  replay_ = std::move(replay);
  const RunFile& file = replay_->file();
  // The field: the one shown if the file has it, else the first stored;
  // the next run (a preset, reset) computes it too.
  adopt_field(replay_->field(field_));
  // Frames: up to the history capacity, evenly spaced over the stored steps.
  replay_->make_frames(history_.capacity(), field_, history_);
  if (file.t_P.size() == file.t.size()) plots_->appendPunch(file.t, file.p, file.t_P, file.P);
  replay_fill_fields();
  if (file.snapshot_t.empty())
    show_banner(tr("This run holds no field snapshots: only the surface data is replayed "
                   "(record snapshots with output.snapshot_interval > 0)."));
  // A partial file in which a kill tore an object: the rest is replayed.
  if (!file.lost.empty())
    show_banner(
        tr("Part of this partial run file is lost: %1")
            .arg(QString::fromStdString(file.lost.front()) +
                 (file.lost.size() > 1 ? tr(" (and %1 more)").arg(file.lost.size() - 1) : QString())));
  slider_->blockSignals(true);
  slider_->setRange(0, static_cast<int>(history_.size()) - 1);
  slider_->setValue(slider_->maximum());
  slider_->blockSignals(false);
  live_ = true;
  show_index(slider_->maximum());
  on_state(controller_.state());
  if (options_.use_settings) WindowSettings::remember_dialog_dir(path);
  return true;
}

std::vector<std::pair<QString, QSize>> MainWindow::exportSizes(QSize shown) {
  auto named = [](const QString& what, QSize s) {
    return std::pair{tr("%1 (%2 x %3)").arg(what).arg(s.width()).arg(s.height()), s};
  };
  return {named(tr("As shown"), shown), named(tr("Twice"), shown * 2), named(tr("Three times"), shown * 3),
          named(tr("Full HD"), QSize(1920, 1080)), named(tr("4K"), QSize(3840, 2160))};
}

bool MainWindow::exportView(const QString& path, QSize size) {
  try {
    QImage image = view_->grabView(size);
    // What the picture shows, in the PNG's text: the colour bar's field.
    if (view_->hasFrame())
      image.setText(QStringLiteral("Field"),
                    (difference_shown_ ? tr("difference of ") : QString()) +
                        QString::fromUtf8(ui::field_title(view_->frame().field, view_->frame().geometry)));
    write_png(image, path.toStdString());
  } catch (const std::exception& e) {
    show_banner(tr("Export failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  statusBar()->showMessage(tr("View exported to %1").arg(path), 5000);
  return true;
}

bool MainWindow::exportPlotData(const QString& path) {
  try {
    write_text(plots_->csv(), path.toStdString());
  } catch (const std::exception& e) {
    show_banner(tr("Export failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  statusBar()->showMessage(tr("Plot data exported to %1").arg(path), 5000);
  return true;
}

void MainWindow::load_settings() {
  const WindowSettings s = WindowSettings::load();
  toolbar_->stepsPerFrame()->setValue(s.steps_per_frame);
  toolbar_->paced()->setChecked(s.paced);
  field_bar_->selectField(static_cast<FieldKind>(s.field));
  field_bar_->wavefronts()->setChecked(s.wavefronts);
  field_bar_->rayleigh()->setChecked(s.rayleigh);
  field_bar_->mirror()->setChecked(s.mirror);
  state_restored_ = restoreState(s.state);
}

void MainWindow::save_settings() {
  WindowSettings s;
  s.steps_per_frame = toolbar_->stepsPerFrame()->value();
  s.paced = toolbar_->paced()->isChecked();
  s.field = static_cast<int>(field_);
  s.wavefronts = field_bar_->wavefronts()->isChecked();
  s.rayleigh = field_bar_->rayleigh()->isChecked();
  s.mirror = field_bar_->mirror()->isChecked();
  s.geometry = saveGeometry();
  s.state = saveState();
  s.save();
}

} // namespace indentlab::gui
