#pragma once
/// @file quit_on_signals.hpp
/// SIGINT, SIGTERM and SIGHUP end the visualiser as closing its windows does:
/// the run stops after its step, the settings are saved and the windows are
/// destroyed, which removes the run's temporary file (RunController); the
/// event loop then returns 128 + the signal, as indentlab-batch exits. A
/// second signal takes the default action at once.
///
/// The handler does nothing but write the signal's number to a pipe (one
/// write(2), async-signal-safe); a QSocketNotifier on the pipe's other end
/// does the rest on the GUI thread, in the event loop.

class QApplication;

namespace indentlab::gui {

/// Installs the handlers for `app`'s event loop (call once, after the
/// QApplication exists). False, the signals left as they were, if the pipe
/// cannot be made.
bool quit_on_signals(QApplication& app);

/// The signal that has asked the visualiser to quit (its windows are closed
/// by then), 0 while none has: for code that runs its own loop of
/// processEvents() rather than the event loop (--screenshot).
int quit_signal();

} // namespace indentlab::gui
