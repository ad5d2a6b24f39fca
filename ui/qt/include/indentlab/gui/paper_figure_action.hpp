#pragma once
/// @file paper_figure_action.hpp
/// File > Paper figure... (docs/paper_figures.md): asks for one of the paper's
/// figures (fig2 ... fig7, the current preset preselected) and a directory,
/// then runs `indentlab-batch --preset figN --paper-figure DIR` in the
/// background, i.e. the same library code (ui/render paper_figure.hpp) in a
/// child process: the figure's PNG is drawn offscreen (OSMesa/EGL), which
/// needs the GL shims of a headless executable and cannot share the GUI's Qt
/// OpenGL context, and a fine grid must not block the window. A progress
/// dialog shows the child's progress and can cancel it (SIGTERM: the batch
/// finishes its step and stops).

#include <functional>
#include <string>

class QAction;
class QMainWindow;
class QProcess;
class QString;
class QWidget;

namespace indentlab::gui {

/// Add the action to the window's File menu (created when the menu bar has
/// none) and return it (owned by the window; object name "paper_figure").
/// `current_preset` gives the preset shown in the window ("fig3", ...).
QAction* add_paper_figure_action(QMainWindow* window, std::function<std::string()> current_preset);

/// Start `program --preset <figure> --paper-figure <dir>` (program empty:
/// batch_executable()) with a progress dialog on `window` that can cancel
/// it; when it ends, with `report`, a message box says what was written or
/// shows the error. The process (a child of `window`) deletes itself when it
/// has finished.
QProcess* start_paper_figure(QWidget* window, const QString& figure, const QString& dir, bool report = true,
                             const std::string& program = "");

/// The batch executable the action runs: indentlab-batch beside this
/// executable if it exists, else "indentlab-batch" (looked up on PATH).
std::string batch_executable();

} // namespace indentlab::gui
