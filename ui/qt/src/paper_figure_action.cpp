// File > Paper figure... (see paper_figure_action.hpp).

#include "indentlab/gui/paper_figure_action.hpp"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QProgressDialog>
#include <QRegularExpression>

#include <algorithm>
#include <memory>

#include "indentlab/ui/paper_figure.hpp"

namespace indentlab::gui {

std::string batch_executable() {
  const QString beside = QDir(QCoreApplication::applicationDirPath()).filePath("indentlab-batch");
  return QFileInfo(beside).isExecutable() ? beside.toStdString() : std::string("indentlab-batch");
}

namespace {

QMenu* file_menu(QMainWindow* window) {
  for (QAction* a : window->menuBar()->actions())
    if (a->menu() && a->text().remove('&') == QStringLiteral("File")) return a->menu();
  return window->menuBar()->addMenu(QObject::tr("&File"));
}

} // namespace

QProcess* start_paper_figure(QWidget* window, const QString& figure, const QString& dir, bool report,
                             const std::string& program) {
  auto* process = new QProcess(window);
  auto* progress = new QProgressDialog(QObject::tr("Running %1 at its accuracy-first grid…").arg(figure),
                                       QObject::tr("Cancel"), 0, 0, window);
  progress->setWindowTitle(QObject::tr("Paper figure"));
  progress->setMinimumDuration(0);
  auto errors = std::make_shared<QString>();
  QObject::connect(progress, &QProgressDialog::canceled, process, &QProcess::terminate);
  QObject::connect(process, &QProcess::readyReadStandardError, progress, [=] {
    const QString text = QString::fromUtf8(process->readAllStandardError());
    *errors += text;
    // Progress lines end in '\r' updates: show the latest one.
    const QString last = text.split(QRegularExpression("[\r\n]"), Qt::SkipEmptyParts).value(-1).trimmed();
    if (!last.isEmpty()) progress->setLabelText(last);
  });
  QObject::connect(process, &QProcess::finished, window, [=](int code, QProcess::ExitStatus status) {
    progress->close();
    progress->deleteLater();
    process->deleteLater();
    const QString png = QDir(dir).filePath(figure + ".png");
    if (!report) return;
    if (status == QProcess::NormalExit && code == 0)
      QMessageBox::information(window, QObject::tr("Paper figure"),
                               QObject::tr("Wrote %1 (and .svg, .csv, the run files) in %2.").arg(png, dir));
    else
      QMessageBox::warning(window, QObject::tr("Paper figure"),
                           QObject::tr("%1 did not finish (exit %2):\n%3")
                               .arg(figure)
                               .arg(code)
                               .arg(errors->right(2000).trimmed()));
  });
  QObject::connect(process, &QProcess::errorOccurred, window, [=](QProcess::ProcessError e) {
    if (e != QProcess::FailedToStart) return; // the others end in finished()
    progress->close();
    progress->deleteLater();
    process->deleteLater();
    if (report)
      QMessageBox::warning(
          window, QObject::tr("Paper figure"),
          QObject::tr("cannot start %1: %2").arg(process->program(), process->errorString()));
  });
  process->start(QString::fromStdString(program.empty() ? batch_executable() : program),
                 {"--preset", figure, "--paper-figure", dir});
  return process;
}

QAction* add_paper_figure_action(QMainWindow* window, std::function<std::string()> current_preset) {
  QAction* act = file_menu(window)->addAction(QObject::tr("Paper figure…"));
  act->setObjectName("paper_figure");
  act->setToolTip(QObject::tr("Regenerate one of the paper's figures (PNG, SVG, CSV) with indentlab-batch"));
  QObject::connect(act, &QAction::triggered, window, [window, current_preset] {
    QStringList names;
    for (const auto& n : ui::paper_figure_names())
      names << QString::fromStdString(n);
    QString now = QString::fromStdString(current_preset ? current_preset() : std::string());
    if (now == "fig5_smooth") now = "fig5";
    bool ok = false;
    const QString figure =
        QInputDialog::getItem(window, QObject::tr("Paper figure"), QObject::tr("Figure:"), names,
                              std::max(0, static_cast<int>(names.indexOf(now))), false, &ok);
    if (!ok || figure.isEmpty()) return;
    const QString dir =
        QFileDialog::getExistingDirectory(window, QObject::tr("Directory for %1").arg(figure));
    if (dir.isEmpty()) return;
    start_paper_figure(window, figure, dir);
  });
  return act;
}

} // namespace indentlab::gui
