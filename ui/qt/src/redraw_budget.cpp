// The redraw budget (see redraw_budget.hpp).

#include "indentlab/gui/redraw_budget.hpp"

#include "indentlab/gui/frame_stock.hpp"

#include <algorithm>
#include <ctime>
#include <thread>

namespace indentlab::gui {

RedrawBudget::RedrawBudget() {
  clock_.start();
  fps_clock_.start();
}

int RedrawBudget::wait_ms(bool running, bool paced, const Scene& scene) {
  // The waits count from the start of the last redraw, not from now: a frame
  // that arrives when the last redraw began kCoalesceMs ago or more is taken
  // at once (waiting a fixed kCoalesceMs after every frame held a 24 ms
  // redraw to 1000 / (24 + 16) = 25 redraws a second).
  const double since = static_cast<double>(clock_.elapsed() - last_redraw_ms_);
  double wait = kCoalesceMs - since;
  if (running) {
    // At most kMaxRunningRate redraws a second (more are hardly seen, and they cost
    // the solver its share of the cores, the caches and the X server). Where
    // the solver leaves a core free (one thread below 1e5 cells, or fewer
    // threads than cores), redraws may take most of the GUI thread's time up
    // to that rate; else also at most a share of the wall time: two fifths
    // unpaced (docs/engineering/redraw_rate.md, "The budget after the
    // compressor thread"). Without the rate's bound there, a cheaper redraw
    // would only mean more of them for the same share of a core.
    const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const double cells = static_cast<double>(scene.nx()) * scene.ny();
    const int solver_threads = cells < 1e5 ? 1 : scene.scheme.threads > 0 ? scene.scheme.threads : cores;
    // Measured, where a sample exists: the solver's threads are often fewer
    // busy cores than threads (a small active region, the output's
    // compression on one core), and then a core is free after all.
    const double busy = others_busy_cores();
    const bool core_free = busy >= 0 ? busy < cores - 0.75 : solver_threads < cores;
    const double duty = core_free ? 1.25 : paced ? 2.0 : 2.5;
    wait = std::max({wait, std::min(1000.0, duty * cost_ms_ - since), 1000.0 / kMaxRunningRate - since});
  }
  return static_cast<int>(std::clamp(wait, 0.0, 1000.0));
}

double RedrawBudget::others_busy_cores() {
  // Cores busy outside the GUI thread: (process CPU - this thread's CPU -
  // the frame stock's idle-priority CPU, time a core would have idled) /
  // wall, over windows of at least 250 ms; -1 before the first window.
  timespec proc{}, self{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &proc);
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &self); // called on the GUI thread
  const double others_s = static_cast<double>(proc.tv_sec - self.tv_sec) +
                          1e-9 * static_cast<double>(proc.tv_nsec - self.tv_nsec) -
                          FrameStock::cpu_seconds_all();
  const qint64 now = clock_.elapsed();
  if (cpu_sample_ms_ < 0 || now - cpu_sample_ms_ >= 250) {
    if (cpu_sample_ms_ >= 0)
      others_cores_ = (others_s - cpu_sample_others_s_) / (1e-3 * static_cast<double>(now - cpu_sample_ms_));
    cpu_sample_ms_ = now;
    cpu_sample_others_s_ = others_s;
  }
  return others_cores_;
}

void RedrawBudget::redraw_started() {
  started_ns_ = clock_.nsecsElapsed();
  last_redraw_ms_ = clock_.elapsed();
}

void RedrawBudget::redraw_drawn() {
  ++redraws_;
  ++fps_count_;
  if (fps_clock_.elapsed() >= 1000) {
    fps_ = 1000.0 * static_cast<double>(fps_count_) / static_cast<double>(fps_clock_.restart());
    fps_count_ = 0;
  }
}

void RedrawBudget::rendered() {
  if (started_ns_ < 0) return;
  const double ms = static_cast<double>(clock_.nsecsElapsed() - started_ns_) / 1e6;
  cost_ms_ = 0.7 * cost_ms_ + 0.3 * ms;
  started_ns_ = -1;
}

} // namespace indentlab::gui
