#include "indentlab/gui/quit_on_signals.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

#include <QApplication>
#include <QSocketNotifier>

namespace indentlab::gui {

namespace {

/// The self-pipe: [0] read by the GUI thread, [1] written by the handler.
int g_quit_pipe[2] = {-1, -1};
/// The signal read from the pipe (GUI thread only).
int g_quit_signal = 0;

extern "C" void on_quit_signal(int sig) {
  const int saved_errno = errno;
  const unsigned char number = static_cast<unsigned char>(sig);
  [[maybe_unused]] const ssize_t written = ::write(g_quit_pipe[1], &number, 1);
  errno = saved_errno;
}

} // namespace

bool quit_on_signals(QApplication& app) {
  if (g_quit_pipe[0] >= 0) return true;
  if (::pipe2(g_quit_pipe, O_CLOEXEC | O_NONBLOCK) != 0) return false;
  auto* notifier = new QSocketNotifier(g_quit_pipe[0], QSocketNotifier::Read, &app);
  QObject::connect(notifier, &QSocketNotifier::activated, &app, [notifier] {
    unsigned char number = 0;
    if (::read(g_quit_pipe[0], &number, 1) != 1) return;
    notifier->setEnabled(false);
    g_quit_signal = number;
    QApplication::closeAllWindows();
    QCoreApplication::exit(128 + number);
  });
  struct sigaction action = {};
  action.sa_handler = on_quit_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the handler runs once; a second signal takes the default action.
  action.sa_flags = SA_RESTART | SA_RESETHAND;
  for (const int sig : {SIGINT, SIGTERM, SIGHUP})
    sigaction(sig, &action, nullptr);
  return true;
}

int quit_signal() {
  return g_quit_signal;
}

} // namespace indentlab::gui
