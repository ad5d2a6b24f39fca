// bench_gui: the redraw rate of the main window per window size and grid, the
// cost of one redraw split into its parts, and the solver's throughput with
// the GUI attached against indentlab-batch on the same scene.
// Not a test (it prints figures); run under a display:
//   xvfb-run -a -s "-screen 0 1600x1200x24" build/tests/gui/bench_gui [reps] [--size WxH]
//       [--grid default|fine|DX] [--phase idle,paced,unpaced] [--redraws N]
// Grids: the default scene's own (fig2, d/100) and 4x finer (d/400).
// --redraws N: the idle phase draws N redraws instead of for 3 s (for
// callgrind: `--collect-atstart=no --toggle-collect=*idle_redraws*`; the
// running phases: `--toggle-collect=*running_redraws* --separate-threads=yes`).
// The field view's context: INDENTLAB_FIELD_GL=egl|glx|painter (default glx,
// else egl; egl or glx also make VTK draw the section on a software
// renderer, where it is painted by default); printed in the first line with
// the GL renderer and what draws the section. For a before/after of the
// section's drawing, interleave runs with INDENTLAB_FIELD_GL=glx (VTK) and
// without (QPainter under llvmpipe).
//   ... bench_gui [reps] --views   (axisymmetric: the section against the revolved 3-D view)
//   ... bench_gui [reps] --plots   (the plots' CPU per frame, background cache on and off)
//   ... --exact-curves: the plots stroke every point of their curves, not
//       thinned to the pixel columns (Plot::setCurveThinning(false)), for a
//       before/after in one build
//   ... --exact-lines: the section's lines stroked through every vertex the
//       view's thinning keeps, not straightened (FieldView::setLineStraightening(false))
// The machine may be shared: every figure is the median of `reps` runs
// (default 3), and the GUI runs are interleaved with the batch runs so that
// the load of the machine hits both alike.
//
// Figures, for each window size and grid:
//  - idle: the solver idle, scrubbing between two frames of a finished run,
//    each step waiting for the field view's render (what the window can draw);
//  - paced: the solver running in the GUI's default mode (paced to at most
//    RunController::max_fps frames a second, 1 step a frame);
//  - unpaced: the solver running flat out, the GUI drawing what it can;
//    solver throughput against indentlab-batch of the same scene (both record
//    the HDF5 file, both use the scene's threads), over the same span in
//    both: the summary's wall_seconds, from before the first step to after
//    the last (with the recording and, in the window, the frames), without
//    the file's finish (the last snapshot's write, the fsync: a quarter of
//    a second at d/400), which batch's summary leaves out; the whole runs
//    too (the window from start to finished, batch's process from start to
//    exit);
//  - cpu: CPU time per idle redraw of the whole process and of the GUI
//    thread alone (the rest: llvmpipe's rasterising threads), steadier than
//    wall time when the machine is loaded (the load average is printed);
//  - parts: CPU time of one redraw split into the field view's update (data
//    to image), its repaint (draw + compose + flush), the plots' update and
//    their repaint, each forced synchronously.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <dirent.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QImage>
#include <QProcess>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTimer>

#include <nlohmann/json.hpp>

#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/plots.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"

using namespace indentlab;
using Clock = std::chrono::steady_clock;

namespace {

struct Size {
  int w, h;
};

struct Grid {
  const char* name;
  double dx;
  double t_end; // long enough for a few seconds of running at this grid
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// CPU time of this process (all its threads: GUI, llvmpipe's, solver), s.
/// On a loaded machine the CPU time of a redraw is the steadier figure.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// CPU time of the children this process has waited for (indentlab-batch), s.
double children_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  auto s = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return s(u.ru_utime) + s(u.ru_stime);
}

/// CPU time of the X server of $DISPLAY (Xvfb: it copies every repainted
/// pixel), s; 0 if not found.
double xserver_cpu_seconds() {
  static long pid = -1;
  if (pid < 0) {
    pid = 0;
    const char* display = std::getenv("DISPLAY");
    const std::string want = display ? display : "";
    if (DIR* d = opendir("/proc")) {
      while (dirent* e = readdir(d)) {
        const long p = std::atol(e->d_name);
        if (p <= 0) continue;
        std::ifstream in("/proc/" + std::string(e->d_name) + "/cmdline");
        std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        for (char& c : cmd)
          if (c == '\0') c = ' ';
        if (cmd.find("Xvfb") != std::string::npos && !want.empty() &&
            cmd.find(want + " ") != std::string::npos) {
          pid = p;
          break;
        }
      }
      closedir(d);
    }
  }
  if (pid <= 0) return 0;
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(in, line);
  const size_t close = line.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  double ticks = 0;
  for (int k = 3; k <= 15 && rest >> field; ++k)
    if (k == 14 || k == 15) ticks += std::atof(field.c_str()); // utime, stime
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double load_average() {
  std::ifstream in("/proc/loadavg");
  double l = 0;
  in >> l;
  return l;
}

void pump(int ms) {
  QElapsedTimer c;
  c.start();
  while (c.elapsed() < ms)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
}

/// Run the event loop until done() holds, sleeping between events as the
/// application's own loop does (a loop of processEvents() without waiting
/// would keep the GUI thread busy and take a core from the solver and from
/// llvmpipe). `wake` is a signal after which done() is checked; a 50 ms
/// timer checks too.
template <class Sender, class Signal, class Done>
void wait_until(const Sender* sender, Signal wake, Done done) {
  if (done()) return;
  QEventLoop loop;
  auto check = [&] {
    if (done()) loop.quit();
  };
  const auto c = QObject::connect(sender, wake, &loop, check, Qt::QueuedConnection);
  QTimer tick;
  QObject::connect(&tick, &QTimer::timeout, &loop, check);
  tick.start(50);
  loop.exec();
  QObject::disconnect(c);
}

/// The default scene at grid spacing dx, run to t_end; the punch slowed so
/// that its contact region (X0 = V t / tan theta) stays within x <= 1.
Scene bench_scene(const Grid& g) {
  Scene s = scene_from_preset("fig2");
  s.grid.dx = g.dx;
  s.time.t_end = g.t_end;
  s.motion.V = std::min(s.motion.V, s.punch.tan_theta / g.t_end);
  validate(s);
  return s;
}

bool g_exact_curves = false; // --exact-curves: the plots stroke every point (Plot::setCurveThinning)
bool g_exact_lines =
    false; // --exact-lines: the section's lines not straightened (FieldView::setLineStraightening)

struct Window {
  gui::MainWindow w;
  Window(const Scene& scene, Size size) : w(scene, options()) {
    if (g_exact_curves)
      for (gui::Plot* p : w.plots()->plots())
        p->setCurveThinning(false);
    if (g_exact_lines) w.fieldView()->setLineStraightening(false);
    w.resize(size.w, size.h);
    w.show();
    pump(300);
  }
  static gui::MainWindowOptions options() {
    gui::MainWindowOptions o;
    o.use_settings = false;
    o.autostart = false;
    return o;
  }
};

struct RunFigures {
  double seconds = 0, redraws_per_second = 0;
  /// The run's own summary wall_seconds: from the worker's first frame to
  /// its last step (the steps, their recording, the frames), as
  /// indentlab-batch's summary times its steps; 0 if the run left none.
  double stepping_seconds = 0;
  long redraws = 0;
  double solver_cpu = 0;         // CPU s of every thread but the GUI thread (the solver's worker)
  double gui_cpu = 0;            // CPU s of the GUI thread
  double x_cpu = 0;              // CPU s of the X server (it copies every repainted pixel)
  long passes = 0;               // the worker's passes (RunController::passes)
  int longest_pass = 0;          // steps of its longest pass
  long published = 0, taken = 0; // frames the worker filled, frames the GUI took
  long stocked = 0;              // frames filled into buffers the frame stock wrote ahead
};

/// Start the window's run and wait for its end.
/// Not inlined: callgrind's --toggle-collect=*running_redraws* counts this alone.
__attribute__((noinline)) void running_redraws(gui::MainWindow& w, bool paced) {
  w.runOrPause();
  w.controller().setPaced(paced);
  wait_until(&w.controller(), &gui::RunController::stateChanged,
             [&] { return w.controller().state() != gui::RunState::Running; });
}

/// Run the scene to its end in the window; field renders per second.
RunFigures run_in_window(const Scene& scene, Size size, bool paced) {
  Window win(scene, size);
  gui::MainWindow& w = win.w;
  w.controller().setStepsPerFrame(1);
  const long renders0 = w.fieldView()->renders();
  const auto t0 = Clock::now();
  const double p0 = cpu_seconds(), g0 = thread_cpu_seconds(), x0 = xserver_cpu_seconds();
  running_redraws(w, paced);
  RunFigures r;
  r.seconds = seconds_since(t0);
  r.gui_cpu = thread_cpu_seconds() - g0;
  r.solver_cpu = cpu_seconds() - p0 - r.gui_cpu;
  r.x_cpu = xserver_cpu_seconds() - x0;
  r.redraws = w.fieldView()->renders() - renders0;
  if (const gui::RunController::Results* res = w.controller().results())
    r.stepping_seconds = res->summary.wall_seconds;
  r.redraws_per_second = static_cast<double>(r.redraws) / r.seconds;
  r.passes = w.controller().passes();
  r.longest_pass = w.controller().longestPass();
  r.published = w.controller().framesPublished();
  r.taken = w.controller().framesTaken();
  r.stocked = w.controller().framesStocked();
  w.close();
  return r;
}

struct IdleFigures {
  double redraws_per_second = 0, cpu_ms = 0; // cpu_ms: process CPU time per redraw
  double gui_ms = 0;                         // GUI thread CPU time per redraw
  double x_ms = 0;                           // X server CPU time per redraw
  double scene_ms = 0, render_ms = 0, plots_update_ms = 0, plots_paint_ms = 0;
};

/// `count` redraws (or as many as fit in `seconds` if count is 0) of the
/// finished run scrubbed between two of its frames; the number drawn.
/// Not inlined: callgrind's --toggle-collect=*idle_redraws* counts this alone.
__attribute__((noinline)) long idle_redraws(gui::MainWindow& w, long count, double seconds) {
  QSlider* slider = w.timeSlider();
  const int n = slider->maximum();
  long done = 0;
  QElapsedTimer clock;
  clock.start();
  while (count > 0 ? done < count : static_cast<double>(clock.elapsed()) < seconds * 1000) {
    const long before = w.fieldView()->renders();
    slider->setValue(done % 2 ? n : n / 2);
    wait_until(w.fieldView(), &gui::FieldView::rendered, [&] { return w.fieldView()->renders() != before; });
    ++done;
  }
  return done;
}

long g_idle_redraws = 0; // --redraws N

/// Solver idle: a finished run scrubbed between two of its frames.
IdleFigures idle_in_window(const Scene& scene, Size size, double seconds) {
  Window win(scene, size);
  gui::MainWindow& w = win.w;
  w.runOrPause(); // paced: every frame is kept for the slider
  wait_until(&w.controller(), &gui::RunController::stateChanged,
             [&] { return w.controller().state() != gui::RunState::Running; });
  pump(100);
  IdleFigures out;
  QSlider* slider = w.timeSlider();
  const int n = slider->maximum();
  if (n < 2) return out;
  QElapsedTimer clock;
  clock.start();
  const double cpu0 = cpu_seconds(), g0 = thread_cpu_seconds(), x0 = xserver_cpu_seconds();
  const long count = idle_redraws(w, g_idle_redraws, seconds);
  out.redraws_per_second = static_cast<double>(count) / (static_cast<double>(clock.elapsed()) / 1000.0);
  out.cpu_ms = 1e3 * (cpu_seconds() - cpu0) / static_cast<double>(std::max(1L, count));
  out.gui_ms = 1e3 * (thread_cpu_seconds() - g0) / static_cast<double>(std::max(1L, count));
  out.x_ms = 1e3 * (xserver_cpu_seconds() - x0) / static_cast<double>(std::max(1L, count));

  // The parts of one redraw, each forced synchronously (repaint()).
  slider->setValue(n);
  pump(50);
  const Frame last = *w.shownFrame();
  slider->setValue(n / 2);
  pump(50);
  const Frame mid = *w.shownFrame();
  std::vector<double> scene_ms, render_ms, pu_ms, pp_ms;
  for (int k = 0; k < 40; ++k) {
    const Frame& f = k % 2 ? last : mid;
    double t0 = cpu_seconds();
    w.fieldView()->showFrame(f);
    scene_ms.push_back(1e3 * (cpu_seconds() - t0));
    t0 = cpu_seconds();
    w.fieldView()->repaint();
    render_ms.push_back(1e3 * (cpu_seconds() - t0));
    t0 = cpu_seconds();
    w.plots()->showFrame(f);
    pu_ms.push_back(1e3 * (cpu_seconds() - t0));
    t0 = cpu_seconds();
    w.plots()->repaint();
    pp_ms.push_back(1e3 * (cpu_seconds() - t0));
  }
  out.scene_ms = median(scene_ms);
  out.render_ms = median(render_ms);
  out.plots_update_ms = median(pu_ms);
  out.plots_paint_ms = median(pp_ms);
  w.close();
  return out;
}

/// Axisymmetric: CPU ms of one field-view update and repaint, the
/// (r, z) section against the revolved 3-D view, alternating between two
/// frames of an indent_cone run, the two views interleaved round by round.
void views_in_window(Size size, int reps) {
  Scene scene = scene_from_preset("indent_cone");
  scene.grid.width = scene.grid.depth = 4; // 201 x 201 nodes at d/50
  scene.time.t_end = 3;
  validate(scene);
  Window win(scene, size);
  gui::MainWindow& w = win.w;
  if (w.fieldView()->painterMode()) {
    std::printf("bench_gui --views: no OpenGL context, no 3-D view\n");
    return;
  }
  w.controller().setStepsPerFrame(20);
  w.runOrPause();
  while (w.controller().state() == gui::RunState::Running)
    QApplication::processEvents(QEventLoop::AllEvents, 5);
  QSlider* slider = w.timeSlider();
  const int n = slider->maximum();
  slider->setValue(n);
  pump(50);
  const Frame last = *w.shownFrame();
  slider->setValue(n / 2);
  pump(50);
  const Frame mid = *w.shownFrame();
  std::vector<double> up[2], paint[2];
  for (int r = 0; r < reps; ++r)
    for (int view = 0; view < 2; ++view) {
      w.setRevolvedView(view == 1);
      pump(50);
      for (int k = 0; k < 20; ++k) {
        double t0 = cpu_seconds();
        w.fieldView()->showFrame(k % 2 ? last : mid);
        up[view].push_back(1e3 * (cpu_seconds() - t0));
        t0 = cpu_seconds();
        w.fieldView()->repaint();
        paint[view].push_back(1e3 * (cpu_seconds() - t0));
      }
    }
  std::printf(
      "%dx%d window, field view %dx%d, %d x %d nodes (%s): CPU ms per update / repaint, medians of %d\n",
      size.w, size.h, w.fieldView()->width(), w.fieldView()->height(), last.nx, last.ny, "indent_cone",
      20 * reps);
  std::printf("  section   %6.2f / %6.2f\n  revolved  %6.2f / %6.2f\n", median(up[0]), median(paint[0]),
              median(up[1]), median(paint[1]));
  w.close();
}

/// --contexts: the field view's EGL context against its GLX one, the two
/// views side by side in one process (a render of each in turn, so that the
/// load of the machine hits both alike): CPU ms of the process and of this
/// thread per render of a field view of w x h (the field view's size in a
/// 1500 x 950 window: about 1001 x 411), two frames of the default scene.
void contexts_ab(int w, int h, int reps) {
  Scene s = scene_from_preset("fig2");
  s.time.t_end = 0.6;
  validate(s);
  Simulation sim(s);
  Frame a, b;
  while (!sim.finished()) {
    sim.step();
    if (sim.step_index() == s.steps() / 2) fill_frame(sim, FieldKind::SigmaYY, a);
  }
  fill_frame(sim, FieldKind::SigmaYY, b);
  gui::FieldView egl(nullptr, gui::FieldView::Backend::Egl), glx(nullptr, gui::FieldView::Backend::Glx);
  std::printf("--contexts: %s against %s, %dx%d, %d renders each, interleaved\n",
              egl.backendName().toStdString().c_str(), glx.backendName().toStdString().c_str(), w, h, reps);
  std::vector<double> cpu[2], thread[2];
  gui::FieldView* views[2] = {&egl, &glx};
  for (gui::FieldView* v : views) {
    v->resize(w, h);
    v->showFrame(a);
    (void)v->grabView(); // first render: shader compilation
  }
  for (int k = 0; k < reps; ++k)
    for (int i = 0; i < 2; ++i) {
      views[i]->showFrame(k % 2 ? a : b);
      const double c0 = cpu_seconds(), t0 = thread_cpu_seconds();
      (void)views[i]->grabView();
      cpu[i].push_back(1e3 * (cpu_seconds() - c0));
      thread[i].push_back(1e3 * (thread_cpu_seconds() - t0));
    }
  for (int i = 0; i < 2; ++i)
    std::printf(
        "  %-4s CPU ms per update + render + read-back + labels: process %.2f, this thread %.2f (medians)\n",
        views[i]->backendName().toStdString().c_str(), median(cpu[i]), median(thread[i]));
}

/// --plots: the live plots' CPU cost per frame, the background cache on and
/// off (Plot::setBackgroundCache), interleaved frame by frame: a finished
/// paced run's frames (about 120 over the whole run) shown in order (as a running solver sends them; the
/// automatic ranges then move only now and then), each frame's plot update
/// (PlotPanel::showFrame) and repaint forced synchronously with the cache on
/// and with it off, in alternating order. GUI-thread CPU ms (QPainter draws
/// in this thread), medians over the frames.
void plots_in_window(const Scene& scene, Size size, const char* grid) {
  Window win(scene, size);
  gui::MainWindow& w = win.w;
  w.controller().setStepsPerFrame(std::max(1, static_cast<int>(scene.steps() / 120)));
  w.runOrPause();
  wait_until(&w.controller(), &gui::RunController::stateChanged,
             [&] { return w.controller().state() != gui::RunState::Running; });
  pump(100);
  QSlider* slider = w.timeSlider();
  const int n = slider->maximum();
  const auto plots = w.plots()->plots();
  std::vector<long> rebuilt(plots.size(), 0);
  auto set_cache = [&](bool on) {
    for (gui::Plot* p : plots)
      p->setBackgroundCache(on);
  };
  std::vector<double> up[2], paint[2], render[2];
  std::vector<std::vector<double>> per_plot[2] = {std::vector<std::vector<double>>(plots.size()),
                                                  std::vector<std::vector<double>>(plots.size())};
  long builds0 = 0, builds1 = 0;
  QImage img(plots[0]->size(), QImage::Format_ARGB32_Premultiplied);
  for (gui::Plot* p : plots)
    builds0 += p->backgroundBuilds();
  for (int k = 1; k <= n; ++k) {
    slider->setValue(k);
    pump(5);
    const Frame f = *w.shownFrame();
    for (int pass = 0; pass < 2; ++pass) {
      const int on = (k + pass) % 2; // alternate which goes first
      set_cache(on == 1);
      double t0 = thread_cpu_seconds();
      w.plots()->showFrame(f);
      up[on].push_back(1e3 * (thread_cpu_seconds() - t0));
      std::vector<long> b(plots.size());
      for (size_t i = 0; i < plots.size(); ++i)
        b[i] = plots[i]->backgroundBuilds();
      t0 = thread_cpu_seconds();
      w.plots()->repaint();
      paint[on].push_back(1e3 * (thread_cpu_seconds() - t0));
      for (size_t i = 0; i < plots.size(); ++i)
        rebuilt[i] += plots[i]->backgroundBuilds() - b[i];
      // The plots' paint alone (no flush to the window): rendered into an image.
      double sum = 0;
      for (size_t i = 0; i < plots.size(); ++i)
        if (plots[i]->isVisible()) {
          gui::Plot* p = plots[i];
          if (img.size() != p->size()) img = QImage(p->size(), QImage::Format_ARGB32_Premultiplied);
          t0 = thread_cpu_seconds();
          p->render(&img);
          const double ms = 1e3 * (thread_cpu_seconds() - t0);
          sum += ms;
          per_plot[on][i].push_back(ms);
        }
      render[on].push_back(sum);
    }
  }
  set_cache(true);
  for (gui::Plot* p : plots)
    builds1 += p->backgroundBuilds();
  int shown = 0;
  for (gui::Plot* p : plots)
    shown += p->isVisible();
  std::printf("%dx%d window, %s, %d frames in order, %d plots of %dx%d, curves %s: GUI-thread CPU ms per "
              "frame (medians)\n",
              size.w, size.h, grid, n, shown, plots[0]->width(), plots[0]->height(),
              g_exact_curves ? "with every point" : "thinned to the pixel columns");
  std::printf("  cache off: update %.3f, repaint %.3f, paint into an image %.3f\n"
              "  cache on:  update %.3f, repaint %.3f, paint into an image %.3f\n"
              "  (background rebuilt %ld times in %d frames, all plots, window's own repaints included)\n",
              median(up[0]), median(paint[0]), median(render[0]), median(up[1]), median(paint[1]),
              median(render[1]), builds1 - builds0, n);
  for (int on = 0; on < 2; ++on) {
    std::printf("  paint into an image per plot, cache %s:", on ? "on " : "off");
    for (const auto& v : per_plot[on])
      if (!v.empty()) std::printf(" %.3f", median(v));
    std::printf("\n");
  }
  std::printf("  rebuilt in the measured repaints, per plot (stress, surface, X(t), p, P):");
  for (long r : rebuilt)
    std::printf(" %ld", r);
  std::printf("\n");
  w.close();
}

/// indentlab-batch on the same scene, recording the HDF5 file: its summary's
/// wall_seconds (set-up and steps: the file's finish, its last snapshot and
/// fsync, come after); *cpu its CPU time, *process its wall from start to
/// exit (with the process's start and the file's finish).
double batch_seconds(const Scene& scene, nlohmann::json& summary, double* cpu, double* process) {
  const double c0 = children_cpu_seconds();
  const auto t0 = Clock::now();
  const std::string tmp = QDir::tempPath().toStdString() + "/bench_gui_headless.h5";
  QProcess batch;
  batch.start(QStringLiteral(INDENTLAB_BATCH_EXE),
              {"--preset", "fig2", "--set", QString("grid.dx=%1").arg(scene.grid.dx, 0, 'g', 17), "--set",
               QString("time.t_end=%1").arg(scene.time.t_end, 0, 'g', 17), "--set",
               QString("motion.V=%1").arg(scene.motion.V, 0, 'g', 17), "--output",
               QString::fromStdString(tmp), "--summary", "-", "--quiet"});
  if (!batch.waitForFinished(600000) || batch.exitCode() != 0) {
    std::fprintf(stderr, "bench_gui: indentlab-batch failed\n");
    std::exit(1);
  }
  *process = seconds_since(t0);
  summary = nlohmann::json::parse(batch.readAllStandardOutput().toStdString());
  std::filesystem::remove(tmp);
  std::filesystem::remove(std::filesystem::path(tmp).replace_extension(".xdmf"));
  *cpu = children_cpu_seconds() - c0;
  return summary["wall_seconds"].get<double>();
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
  // As the indentlab executable does (app/gui_main.cpp):
  // Mesa's llvmpipe (software OpenGL) rasterises in the thread that draws
  // rather than in threads of its own (one per core): the field view's render
  // then takes the GUI thread's time only, and the solver keeps the other
  // cores (measured, docs/engineering/redraw_rate.md: the same CPU per redraw either way). Read
  // when the GL display is opened; a value the user set is kept.
  setenv("LP_NUM_THREADS", "0", 0);
  QSurfaceFormat::setDefaultFormat(gui::FieldView::surfaceFormat());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  // bench_gui [reps] [--size WxH] [--grid default|fine]: all sizes and grids
  // unless narrowed (e.g. to interleave two builds run by run).
  int reps = 3;
  std::vector<Size> sizes = {{1400, 900}, {1500, 950}};
  // The default scene's own grid (fig2: dx = d/100, 201 x 201 nodes and the
  // absorbing layer; the solver runs one thread below 1e5 cells) and 4x
  // finer (dx = d/400, 16x the cells, the solver on every core); --grid DX
  // for any other (d/50: the paper's grid). Runs of about 6000 and 2000
  // steps: a few seconds of batch time each on a quiet machine.
  std::vector<Grid> grids = {{"d/100 (default)", 0.01, 30.0}, {"d/400 (4x finer)", 0.0025, 2.5}};
  bool run_idle = true, run_paced = true, run_unpaced = true;
  bool views = false, contexts = false, plots = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--views") {
      views = true;
    } else if (a == "--plots") {
      plots = true;
    } else if (a == "--exact-curves") {
      g_exact_curves = true;
    } else if (a == "--exact-lines") {
      g_exact_lines = true;
    } else if (a == "--contexts") {
      contexts = true;
    } else if (a == "--size" && k + 1 < argc) {
      Size s{};
      if (std::sscanf(argv[++k], "%dx%d", &s.w, &s.h) == 2 && s.w > 0 && s.h > 0) sizes = {s};
    } else if (a == "--grid" && k + 1 < argc) {
      const std::string g = argv[++k];
      if (g == "default")
        grids.resize(1);
      else if (g == "fine")
        grids.erase(grids.begin());
      else {
        static std::string name;
        const double dx = std::atof(g.c_str());
        if (!(dx > 0.001 && dx <= 0.05)) {
          std::fprintf(stderr, "bench_gui: --grid must be default, fine or a dx in (0.001, 0.05]\n");
          return 2;
        }
        name = "d/" + std::to_string(static_cast<int>(std::lround(1 / dx)));
        // t_end: about as many cell updates as the d/100 run's 6000 steps.
        grids = {{name.c_str(), dx, std::min(60.0, 30.0 * std::pow(dx / 0.01, 3))}};
      }
    } else if (a == "--phase" && k + 1 < argc) {
      // A comma-separated list of idle, paced, unpaced (e.g. for a profile).
      const std::string ph = "," + std::string(argv[++k]) + ",";
      run_idle = ph.find(",idle,") != std::string::npos;
      run_paced = ph.find(",paced,") != std::string::npos;
      run_unpaced = ph.find(",unpaced,") != std::string::npos;
    } else if (a == "--redraws" && k + 1 < argc) {
      g_idle_redraws = std::max(1, std::atoi(argv[++k]));
    } else {
      reps = std::max(1, std::atoi(argv[k]));
    }
  }

  std::printf("bench_gui: medians of %d runs, interleaved; load average %.1f on %ld cores\n", reps,
              load_average(), sysconf(_SC_NPROCESSORS_ONLN));
  if (contexts) {
    contexts_ab(1001, 411, 20 * reps);
    std::printf("load average at the end: %.1f\n", load_average());
    return 0;
  }
  if (plots) {
    for (const Grid& g : grids) {
      const Scene scene = bench_scene(g);
      for (const Size& s : sizes) // the whole run, about 120 frames
        for (int r = 0; r < reps; ++r)
          plots_in_window(scene, s, g.name);
    }
    std::printf("load average at the end: %.1f\n", load_average());
    return 0;
  }
  if (views) {
    for (const Size& s : sizes)
      views_in_window(s, reps);
    std::printf("load average at the end: %.1f\n", load_average());
    return 0;
  }
  {
    gui::FieldView probe; // which context the field view gets here
    const char* lp = std::getenv("LP_NUM_THREADS");
    const char* env = std::getenv("INDENTLAB_FIELD_GL");
    std::printf("field view: %s (GL renderer %s), section drawn by %s, its lines %s; INDENTLAB_FIELD_GL %s; "
                "LP_NUM_THREADS %s\n",
                probe.backendName().toStdString().c_str(),
                probe.glRenderer().isEmpty() ? "none" : probe.glRenderer().toStdString().c_str(),
                probe.sectionPainted() ? "QPainter" : "VTK",
                g_exact_lines ? "not straightened" : "straightened", env ? env : "unset", lp ? lp : "unset");
  }
  std::printf("%-10s %-17s %6s %6s %6s %5s %7s %7s %7s %7s %6s %5s | %5s %5s %5s %5s\n", "window", "grid",
              "idle/s", "cpu ms", "gui ms", "X ms", "paced/s", "unpaced", "u-cpu", "solver", "cpu %", "gui %",
              "v-up", "v-pt", "p-up", "p-pt");
  for (const Grid& g : grids) {
    const Scene scene = bench_scene(g);
    Scene paced_scene = scene; // paced: about 4 s of run
    paced_scene.time.t_end = std::min(g.t_end, 120 * scene.dt());
    for (const Size& s : sizes) {
      std::vector<double> idle, cpu, gms, xms, paced, unpaced, ucpu, wall_share, whole_share, cpu_share,
          gui_load, a, b, c, d, batch_steps, window_steps;
      for (int r = 0; r < reps; ++r) {
        if (run_unpaced) {
          nlohmann::json summary;
          double head_cpu = 0, head_process = 0;
          const double head = batch_seconds(scene, summary, &head_cpu, &head_process);
          const RunFigures u = run_in_window(scene, s, false);
          const double steps = summary["steps"].get<double>();
          std::printf(
              "  (run %d: %s %dx%d: indentlab-batch %.2f s stepping (%.2f s process) %.2f s CPU, %.0f "
              "steps/s; "
              "GUI unpaced %.2f s stepping (%.2f s start to finished), %.0f steps/s, solver %.2f s CPU, GUI "
              "thread %.2f s CPU, X server %.2f s CPU; GUI/batch %.0f %% stepping, %.0f %% whole run, %.0f "
              "%% "
              "CPU; %.1f redraws/s; worker: %ld passes (longest %d steps), %ld frames filled, "
              "%ld taken, %ld in written-ahead buffers; load %.1f)\n",
              r + 1, g.name, s.w, s.h, head, head_process, head_cpu, steps / head, u.stepping_seconds,
              u.seconds, steps / u.stepping_seconds, u.solver_cpu, u.gui_cpu, u.x_cpu,
              100 * head / u.stepping_seconds, 100 * head_process / u.seconds, 100 * head_cpu / u.solver_cpu,
              u.redraws_per_second, u.passes, u.longest_pass, u.published, u.taken, u.stocked,
              load_average());
          unpaced.push_back(u.redraws_per_second);
          // CPU ms per redraw while running: the GUI thread's (the solver's is the rest).
          ucpu.push_back(1e3 * u.gui_cpu / static_cast<double>(std::max(1L, u.redraws)));
          wall_share.push_back(100 * head / u.stepping_seconds);
          batch_steps.push_back(head);
          window_steps.push_back(u.stepping_seconds);
          whole_share.push_back(100 * head_process / u.seconds);
          cpu_share.push_back(100 * head_cpu / u.solver_cpu);
          gui_load.push_back(100 * u.gui_cpu / u.seconds);
        }
        if (run_paced) paced.push_back(run_in_window(paced_scene, s, true).redraws_per_second);
        if (run_idle) {
          const IdleFigures i = idle_in_window(paced_scene, s, 3.0);
          idle.push_back(i.redraws_per_second);
          cpu.push_back(i.cpu_ms);
          gms.push_back(i.gui_ms);
          xms.push_back(i.x_ms);
          a.push_back(i.scene_ms);
          b.push_back(i.render_ms);
          c.push_back(i.plots_update_ms);
          d.push_back(i.plots_paint_ms);
        }
      }
      if (run_unpaced) {
        std::printf(
            "  => %s %dx%d: the GUI's solver at %.0f %% of indentlab-batch (stepping wall, median of %d; "
            "target >= 90 %%), the whole run at %.0f %%, %.0f %% by CPU time, %.1f redraws a second "
            "unpaced; load %.1f\n",
            g.name, s.w, s.h, median(wall_share), reps, median(whole_share), median(cpu_share),
            median(unpaced), load_average());
        // Batch's own time can move between runs (the machine's cores change
        // state): the medians of each set the one against the other too.
        std::printf("  => %s %dx%d: medians of the steps' wall time, batch %.3f s, window %.3f s: %.0f %%\n",
                    g.name, s.w, s.h, median(batch_steps), median(window_steps),
                    100 * median(batch_steps) / median(window_steps));
      }
      char window[32];
      std::snprintf(window, sizeof window, "%dx%d", s.w, s.h);
      std::printf(
          "%-10s %-17s %6.1f %6.2f %6.2f %5.2f %7.1f %7.1f %7.2f %6.0f%% %5.0f%% %4.0f%% | %5.2f %5.2f "
          "%5.2f %5.2f\n",
          window, g.name, median(idle), median(cpu), median(gms), median(xms), median(paced), median(unpaced),
          median(ucpu), median(wall_share), median(cpu_share), median(gui_load), median(a), median(b),
          median(c), median(d));
    }
  }
  std::printf(
      "idle/s: redraws a second, solver idle; cpu ms, gui ms, X ms: CPU time per idle redraw of this "
      "process\n"
      "(every thread: GUI, llvmpipe's), of its GUI thread alone and of the X server; paced/s, unpaced:\n"
      "redraws a second while the solver runs (paced: the GUI's default, at most 30 frames a second; "
      "unpaced:\n"
      "flat out); u-cpu: GUI thread CPU ms per redraw while running unpaced; solver: the GUI's solver steps "
      "a\n"
      "second / indentlab-batch's on the same scene, over the steps (unpaced; the target is >= 90 %%); cpu "
      "%%: "
      "indentlab-batch\n"
      "CPU time / the GUI run's CPU time of every thread but the GUI thread (solver, llvmpipe); gui %%: GUI\n"
      "thread CPU / wall while running unpaced; v-up, v-pt, p-up, p-pt: CPU ms of the field view's update\n"
      "and repaint, the plots' update and repaint.\n");
  std::printf("load average at the end: %.1f\n", load_average());
  return 0;
}
