/// @file run_scene.cpp
/// run_scene (runner.hpp): a scene validated, stepped to t_end with its
/// recorder, and summed up; what is recorded survives a divergence or a
/// lack of memory, marked incomplete.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <new>

#include "indentlab/error.hpp"
#include "indentlab/runner.hpp"

namespace indentlab {

using Clock = std::chrono::steady_clock;

RunSummary run_scene(const Scene& scene, const RunOptions& options) {
  const auto start = Clock::now();
  const auto warnings = validate(scene);
  Simulation sim(scene);
  RunRecorder recorder(sim, options.output, SnapshotCompression::Apart, options.results);
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  // Validation, allocation and the file's creation are timed apart from the
  // stepping: the stepping rate is that of the steps (with their recording).
  const double setup = elapsed();
  auto with_rate = [&](RunSummary r) {
    r.precision_choice = options.precision_choice;
    r.setup_seconds = setup;
    const double stepping = r.wall_seconds - setup;
    r.cell_updates_per_second = stepping > 0 ? sim.cell_updates() / stepping : 0.0;
    return r;
  };
  try {
    // Steps between the points where fields are read (snapshots, and
    // after_step when it asks for fields) go in one pass of temporal
    // blocking (Simulation::advance); fields_every = 1 steps one by one.
    auto on_step = [&] {
      recorder.record(sim);
      if (options.after_step) options.after_step(sim, recorder);
    };
    // Receivers read the field at their nodes every step: the pass samples
    // those nodes at each level (Simulation::set_probes).
    sim.set_probes(recorder.receivers().probes(sim));
    const bool fields_each_step = options.fields_every == 1;
    // The path (step by step or blocked, and the steps per pass) is chosen
    // again before each pass: it follows the active region's growth.
    while (!sim.finished()) {
      if (options.cancel && options.cancel->load(std::memory_order_relaxed)) break;
      const int block = fields_each_step ? 1 : sim.time_block();
      auto until_multiple = [&](int every) { return every > 0 ? every - sim.step_index() % every : block; };
      const int n = std::min({block, until_multiple(recorder.snapshot_every()),
                              until_multiple(std::max(0, options.fields_every))});
      if (n <= 1) {
        sim.step();
        on_step();
      } else {
        sim.advance(n, on_step);
      }
    }
  } catch (const RunError&) {
    RunSummary partial = with_rate(recorder.summary(sim, elapsed()));
    partial.complete = false;
    // The step that diverged counts in sim.step_index() but was not recorded.
    partial.steps = static_cast<int>(recorder.t().size());
    recorder.finish(partial);
    throw;
  } catch (const std::bad_alloc&) {
    // Out of memory mid-run: keep what was recorded, marked incomplete, if
    // that can still be done; the original error is what the caller sees.
    recorder.release_memory_reserve();
    try {
      RunSummary partial = recorder.summary(sim, elapsed());
      partial.precision_choice = options.precision_choice;
      partial.complete = false;
      partial.steps = static_cast<int>(recorder.t().size());
      recorder.finish(partial);
    } catch (...) {
    }
    throw;
  }
  RunSummary summary = with_rate(recorder.summary(sim, elapsed()));
  summary.warnings = warnings;
  recorder.finish(summary);
  return summary;
}

} // namespace indentlab
