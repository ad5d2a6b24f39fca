// The Regime tab's files and cases: open a case in the main view, save and
// load a sweep directory (see regime_tab.hpp).

#include <filesystem>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSpinBox>
#include <QTemporaryDir>

#include "indentlab/accuracy.hpp"
#include "indentlab/error.hpp"
#include "indentlab/files.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/plot.hpp"
#include "indentlab/gui/regime_tab.hpp"
#include "indentlab/gui/scene_panel.hpp"
#include "regime_tab_rows.hpp"

namespace indentlab::gui {

namespace fs = std::filesystem;
using regime::fmt;
using regime::one_per_case;

bool RegimeTab::openCase(long index) {
  if (!spec_ || index < 0 || index >= spec_->case_count()) return false;
  SweepCase c;
  try {
    c = sweep_case(*spec_, index);
  } catch (const std::exception& e) {
    set_status(tr("Case %1 cannot be opened: %2").arg(index).arg(QString::fromStdString(e.what())));
    return false;
  }
  if (!c.refusal.empty()) {
    set_status(tr("Case %1 is refused: %2").arg(index).arg(QString::fromStdString(c.refusal)));
    return false;
  }
  QStringList what;
  for (std::size_t a = 0; a < spec_->axes.size() && a < c.values.size(); ++a)
    what << QStringLiteral("%1 = %2").arg(QString::fromStdString(spec_->axes[a].key),
                                          QString::fromStdString(c.values[a].is_string()
                                                                     ? c.values[a].get<std::string>()
                                                                     : c.values[a].dump()));
  window_->setScene(c.scene);
  opened_ = index;
  opened_scene_ = scene_to_json_text(window_->scenePanel()->scene());
  opened_what_ = what.join(QStringLiteral(", "));
  update_base();
  set_status(tr("Case %1 open in the main view: %2 (dx = %3)")
                 .arg(index)
                 .arg(what.join(QStringLiteral(", ")))
                 .arg(c.scene.grid.dx, 0, 'g', 4));
  redraw();
  emit caseOpened(index);
  return true;
}

bool RegimeTab::save(const QString& dir) {
  if (!spec_) {
    set_status(tr("Nothing to save: run or load a sweep first"));
    return false;
  }
  try {
    const fs::path d(dir.toStdString());
    make_directories(d.string());
    write_file_atomically((d / "sweep.json").string(), sweep_spec_text(*spec_));
    write_sweep_csv((d / "results.csv").string(), sweep_columns(*spec_), rows_);
    write_sweep_h5((d / "results.h5").string(), *spec_, rows_);
  } catch (const std::exception& e) {
    set_status(tr("Save failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  set_status(tr("Saved %1 rows of %2 cases to %3").arg(rows_.size()).arg(spec_->case_count()).arg(dir));
  return true;
}

bool RegimeTab::load(const QString& path) {
  SweepSpec spec;
  std::vector<SweepRow> rows;
  try {
    const fs::path p(path.toStdString());
    const bool is_dir = fs::is_directory(p);
    const fs::path spec_path = is_dir ? p / "sweep.json" : p;
    const fs::path table = (is_dir ? p : p.parent_path()) / "results.csv";
    spec = sweep_spec_from_file(spec_path.string());
    if (fs::exists(table)) rows = read_sweep_csv(table.string(), sweep_columns(spec));
  } catch (const std::exception& e) {
    set_status(tr("Cannot load the sweep: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  controller_.stop();
  coalesce_.stop();
  work_.reset();
  spec_ = std::move(spec);
  rows_ = one_per_case(rows);
  opened_ = -1;
  progress_.clear();
  plot_->resetAutoRanges();
  show_spec_in_controls(*spec_);
  set_status(tr("Loaded %1 rows of %2 cases from %3").arg(rows_.size()).arg(spec_->case_count()).arg(path));
  update_buttons();
  redraw();
  return true;
}

void RegimeTab::show_spec_in_controls(const SweepSpec& spec) {
  second_->setChecked(spec.axes.size() >= 2);
  for (std::size_t a = 0; a < spec.axes.size() && a < 2; ++a) {
    const SweepAxis& ax = spec.axes[a];
    AxisControls& c = axis_[a];
    c.key->setCurrentText(QString::fromStdString(ax.key));
    if (!ax.numeric()) continue;
    c.from->setText(fmt(ax.values.front().get<double>()));
    c.to->setText(fmt(ax.values.back().get<double>()));
    c.steps->setValue(static_cast<int>(std::min<std::size_t>(ax.values.size(), 400)));
    bool log = false;
    if (spec.document.contains("axes") && spec.document["axes"].contains(ax.key)) {
      const auto& d = spec.document["axes"][ax.key];
      log = d.is_object() && d.value("scale", std::string("linear")) == "log";
    }
    c.scale->setCurrentIndex(log ? 1 : 0);
  }
  use_accuracy_->setChecked(spec.accuracy.has_value());
  if (spec.accuracy) accuracy_->setValue(*spec.accuracy);
}

} // namespace indentlab::gui
