#pragma once
/// @file gui_harness.hpp
/// What the GUI tests share: pumping the event loop, a main window opened
/// paused, without the user's settings, with its step-0 frame shown, and a
/// pixel-for-pixel comparison of two pictures.

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>

#include <memory>

#include "indentlab/gui/main_window.hpp"
#include "indentlab/scene.hpp"

namespace indentlab::gui::testing {

/// Processes Qt events for `ms` milliseconds.
inline void pump(int ms) {
  QElapsedTimer c;
  c.start();
  while (c.elapsed() < ms)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
}

/// Pixels of `a` and `b` that differ in any channel (both 32-bit images);
/// -1 if their sizes differ.
inline long differing_pixels(const QImage& a, const QImage& b) {
  if (a.size() != b.size()) return -1;
  long n = 0;
  for (int y = 0; y < a.height(); ++y) {
    const auto* p = reinterpret_cast<const QRgb*>(a.constScanLine(y));
    const auto* q = reinterpret_cast<const QRgb*>(b.constScanLine(y));
    for (int x = 0; x < a.width(); ++x)
      n += p[x] != q[x];
  }
  return n;
}

/// Opens `scene` paused (no autostart, no QSettings) at width x height pixels.
/// The paused run publishes its step-0 frame; on a loaded machine it may take
/// longer than the first 200 ms to be shown, so this waits for it (a
/// condition, up to 30 s): the tests' histories start at step 0.
inline std::unique_ptr<MainWindow> open_window(const Scene& scene, int width = 1280, int height = 860) {
  MainWindowOptions o;
  o.use_settings = false;
  o.autostart = false;
  auto w = std::make_unique<MainWindow>(scene, o);
  w->resize(width, height);
  w->show();
  QElapsedTimer c;
  c.start();
  while (c.elapsed() < 200)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  while (w->shownFrame() == nullptr && c.elapsed() < 30000)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  return w;
}

} // namespace indentlab::gui::testing
