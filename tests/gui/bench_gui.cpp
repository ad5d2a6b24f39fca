// bench_gui: the solver's throughput with the GUI attached against run_scene
// headless on the same scene, and the redraw rate the GUI sustains at the
// default grid (issue 3, "done when"). Not a test; run under a display:
//   xvfb-run -a -s "-screen 0 1600x1200x24" build/tests/gui/bench_gui [t_end]
// Both runs record the HDF5 file (as the GUI always does) and use the scene's
// threads (scheme.threads = 0: all cores).

#include <algorithm>
#include <chrono>
#include <vector>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QSlider>
#include <QSurfaceFormat>

#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/vtk_widget.hpp"
#include <nlohmann/json.hpp>

#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"

using namespace indentlab;

namespace {

struct GuiRun {
  double seconds = 0;
  long redraws = 0, renders = 0, frames = 0;
};

GuiRun run_gui(const Scene& scene, int steps_per_frame, bool paced) {
  gui::MainWindowOptions o;
  o.use_settings = false;
  o.autostart = false;
  gui::MainWindow w(scene, o);
  w.resize(1400, 900);
  w.show();
  QElapsedTimer settle;
  settle.start();
  while (settle.elapsed() < 300) QApplication::processEvents(QEventLoop::AllEvents, 20);
  w.controller().setStepsPerFrame(steps_per_frame);
  const long redraws0 = w.redraws();
  const long renders0 = w.fieldView()->renders();
  const auto start = std::chrono::steady_clock::now();
  w.runOrPause();
  w.controller().setPaced(paced);
  while (w.controller().state() == gui::RunState::Running)
    QApplication::processEvents(QEventLoop::AllEvents, 5);
  GuiRun r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.redraws = w.redraws() - redraws0;
  r.renders = w.fieldView()->renders() - renders0;
  r.frames = w.controller().framesPublished();
  w.close();
  return r;
}

/// Redraw rate with the solver idle: scrub between frames of a finished run,
/// each step waiting for the field view's render (FieldScene update, VTK
/// render and blit, three charts).
double idle_redraw_rate(const Scene& scene, double seconds) {
  gui::MainWindowOptions o;
  o.use_settings = false;
  o.autostart = false;
  gui::MainWindow w(scene, o);
  w.resize(1400, 900);
  w.show();
  w.runOrPause(); // paced: every frame is kept for the slider
  while (w.controller().state() == gui::RunState::Running) QApplication::processEvents(QEventLoop::AllEvents, 5);
  QApplication::processEvents();
  QSlider* slider = w.timeSlider();
  const int n = slider->maximum();
  if (n < 2) return 0;
  long count = 0;
  QElapsedTimer clock;
  clock.start();
  while (static_cast<double>(clock.elapsed()) < seconds * 1000) {
    const long before = w.fieldView()->renders();
    slider->setValue(count % 2 ? n : n / 2);
    while (w.fieldView()->renders() == before) QApplication::processEvents(QEventLoop::AllEvents, 1);
    ++count;
  }
  const double rate = static_cast<double>(count) / (static_cast<double>(clock.elapsed()) / 1000.0);
  w.close();
  return rate;
}

} // namespace

int main(int argc, char** argv) {
  // As the indentlab executable does: OpenMP threads sleep instead of
  // spinning between parallel regions (read by libgomp at load: re-execute).
  // indentlab-batch, started from here, inherits the same policy.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "passive", 1);
    execv("/proc/self/exe", argv);
  }
  QSurfaceFormat::setDefaultFormat(gui::VtkWidget::defaultFormat());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const double t_end = argc > 1 ? std::atof(argv[1]) : 20.0;

  Scene scene = scene_from_preset("fig2"); // the default grid: dx = d/50, 101 x 101 nodes
  scene.time.t_end = t_end;
  // Slow enough that the contact region (X0 = V t / tan theta) stays within
  // x <= 1, inside the domain, until t_end.
  const double V = std::min(scene.motion.V, scene.punch.tan_theta / t_end);
  scene.motion.V = V;
  validate(scene);
  const std::string tmp = QDir::tempPath().toStdString() + "/bench_gui_headless.h5";

  // Headless: the batch runner itself (indentlab-batch, which calls
  // run_scene on its main thread), recording the HDF5 file as the GUI's
  // worker does; interleaved with the GUI runs so that the load of a shared
  // machine hits both alike; medians of `reps` runs.
  const int reps = 3;
  std::vector<double> head, gui1, gui10;
  std::vector<double> fps1, fps10;
  nlohmann::json summary;
  for (int r = 0; r < reps; ++r) {
    QProcess batch;
    batch.start(QStringLiteral(INDENTLAB_BATCH_EXE),
                {"--preset", "fig2", "--set", QString("time.t_end=%1").arg(t_end), "--set",
                 QString("motion.V=%1").arg(V, 0, 'g', 17), "--output",
                 QString::fromStdString(tmp), "--summary", "-", "--quiet"});
    if (!batch.waitForFinished(600000) || batch.exitCode() != 0) {
      std::fprintf(stderr, "bench_gui: indentlab-batch failed\n");
      return 1;
    }
    summary = nlohmann::json::parse(batch.readAllStandardOutput().toStdString());
    std::remove(tmp.c_str());
    head.push_back(summary["wall_seconds"].get<double>());
    const GuiRun g1 = run_gui(scene, 1, false);
    gui1.push_back(g1.seconds);
    fps1.push_back(static_cast<double>(g1.renders) / g1.seconds);
    const GuiRun g10 = run_gui(scene, 10, false);
    gui10.push_back(g10.seconds);
    fps10.push_back(static_cast<double>(g10.renders) / g10.seconds);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double cells = summary["cell_updates_per_second"].get<double>() * summary["wall_seconds"].get<double>();
  std::printf("scene fig2 (default grid), %d x %d nodes, %d steps (t_end = %g), medians of %d runs\n",
              summary["nx"].get<int>(), summary["ny"].get<int>(), summary["steps"].get<int>(), t_end, reps);
  std::printf("headless indentlab-batch:             %.3f s wall, %.2f Mcell/s\n", median(head),
              cells / median(head) / 1e6);
  std::printf("GUI attached, 1 step/frame, unpaced:  %.3f s wall, %.2f Mcell/s = %.0f %% of headless, "
              "%.1f redraws/s\n",
              median(gui1), cells / median(gui1) / 1e6, 100 * median(head) / median(gui1), median(fps1));
  std::printf("GUI attached, 10 steps/frame, unpaced: %.3f s wall, %.2f Mcell/s = %.0f %% of headless, "
              "%.1f redraws/s\n",
              median(gui10), cells / median(gui10) / 1e6, 100 * median(head) / median(gui10), median(fps10));
  {
    Scene paced = scene_from_preset("fig2");
    paced.time.t_end = 1.5; // 150 steps at <= 30 frames/s: about 5 s
    const GuiRun g = run_gui(paced, 1, true);
    std::printf("GUI paced (<= %.0f frames/s, 1 step/frame), default grid: %ld field renders in %.2f s = "
                "%.1f redraws/s\n",
                gui::RunController::max_fps, g.renders, g.seconds, static_cast<double>(g.renders) / g.seconds);
  }
  std::printf("redraw rate, solver idle (scrubbing), default grid, 1400x900 window: %.1f redraws/s\n",
              idle_redraw_rate(scene_from_preset("fig2"), 5.0));
  return 0;
}
