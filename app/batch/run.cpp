/// @file run.cpp
/// indentlab-batch's run (run.hpp): the progress line, the frames, the run
/// with each failure's exit code, the summary and the films.

#include "run.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <new>

#include <nlohmann/json.hpp>

#include "indentlab/error.hpp"
#include "indentlab/files.hpp"
#include "indentlab/runner.hpp"
#include "signals.hpp"
#ifdef INDENTLAB_HAVE_RENDER
#include "render_loader.hpp"
#endif

namespace indentlab::app::batch {

namespace {

#ifdef INDENTLAB_HAVE_RENDER
using Exporter = std::unique_ptr<ui::FrameSink>;
#else
/// No renderer: never any frames.
struct NoFrames {
  explicit operator bool() const { return false; }
};
using Exporter = NoFrames;
#endif

/// The frame exporter for --frames (none without); an exit code when it cannot be made.
std::optional<int> make_exporter(const Args& args, const Scene& scene, Exporter& exporter) {
#ifdef INDENTLAB_HAVE_RENDER
  if (args.frames.empty()) return std::nullopt;
  try {
    exporter = render_api().make_frames(frame_request(args), scene);
  } catch (const InputError& e) {
    std::cerr << "indentlab-batch: " << e.what() << "\n";
    return 2;
  } catch (const Error& e) {
    std::cerr << "indentlab-batch: frames: " << e.what() << "\n";
    return 1;
  }
  if (!args.quiet) std::cerr << "frames: backend " << exporter->backend_description() << "\n";
#else
  (void)args;
  (void)scene;
  (void)exporter;
#endif
  return std::nullopt;
}

/// The progress line on stderr (at most twice a second, after the first second).
class Progress {
public:
  explicit Progress(bool quiet) : quiet_(quiet) {}
  void after_step(const Simulation& sim) {
    if (quiet_) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (el < 1.0 || el - last_ < 0.5) return;
    last_ = el;
    shown_ = true;
    const double frac = static_cast<double>(sim.step_index()) / sim.steps();
    std::fprintf(stderr, "\rstep %d/%d  t = %.4f  X = %.5f  P = %.4g  %3.0f%%  eta %.0f s   ",
                 sim.step_index(), sim.steps(), sim.time(), sim.edge_subgrid(), sim.load(), 100 * frac,
                 frac > 0 ? el * (1 - frac) / frac : 0.0);
  }
  /// Ends the progress line, if one was shown, before a message.
  void end_line() const {
    if (shown_) std::fputc('\n', stderr);
  }

private:
  bool quiet_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_ = 0;
  bool shown_ = false;
};

/// run_scene with each failure's message and exit code (1, or 2 for bad input).
std::optional<int> run_or_exit_code(const Args& args, const Scene& scene, const RunOptions& options,
                                    const Progress& progress, RunSummary& summary) {
  try {
    summary = run_scene(scene, options);
    progress.end_line();
    return std::nullopt;
  } catch (const InputError& e) {
    progress.end_line();
    std::cerr << "indentlab-batch: " << e.what() << "\n";
    return 2;
  } catch (const IoError& e) {
    // The path was checked above: this is a fault of the surroundings.
    progress.end_line();
    std::cerr << "indentlab-batch: " << e.what() << "\n";
    return 1;
  } catch (const Error& e) {
    progress.end_line();
    std::cerr << "indentlab-batch: run failed: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    progress.end_line();
    std::string kept;
    for (const std::string& p : {args.output, args.output + ".partial"})
      if (!args.output.empty() && kept.empty() && path_kind(p) == PathKind::Regular)
        kept = "; what was computed is in '" + p + "' (complete = 0)";
    std::cerr << "indentlab-batch: out of memory during the run"
              << (kept.empty() ? "; no file written" : kept) << "\n";
    return 1;
  } catch (const std::exception& e) {
    progress.end_line();
    std::cerr << "indentlab-batch: run failed: " << e.what() << "\n";
    return 1;
  }
}

/// --summary PATH|-: false (its line printed) when it cannot be written.
bool write_summary(const std::string& path, const RunSummary& summary) {
  if (path.empty()) return true;
  const std::string text = summary_to_json(summary).dump(2) + "\n";
  if (path == "-") {
    std::cout << text;
    return true;
  }
  try {
    write_file_atomically(path, text);
  } catch (const std::exception& e) {
    std::cerr << "indentlab-batch: --summary: " << e.what() << "\n";
    return false;
  }
  return true;
}

#ifdef INDENTLAB_HAVE_RENDER
/// The frames' count and --video's films; an exit code when they fail or a signal stops ffmpeg.
std::optional<int> finish_frames(const Args& args, ui::FrameSink& exporter) {
  if (!args.quiet) std::cerr << "frames: wrote " << exporter.written_count() << " to " << args.frames << "\n";
  std::string message;
  g_film_stage.store(true);
  const bool ok = exporter.make_videos(message, &g_film_stop);
  g_film_stage.store(false);
  if (!ok && g_film_stop.load()) {
    // "--video: interrupted while making ..." with the signal named.
    const int sig = received_signal();
    const std::string said = "interrupted";
    if (const auto at = message.find(said); at != std::string::npos)
      message.insert(at + said.size(), std::string(" by ") + signal_name(sig));
    std::cerr << "indentlab-batch: " << message << "\n";
    return 128 + sig;
  }
  if (!message.empty()) std::cerr << (ok ? "" : "indentlab-batch: ") << message << "\n";
  if (!ok && !g_interrupted.load()) return 1;
  return std::nullopt;
}
#endif

} // namespace

int run_batch(const Args& args, const Prepared& run) {
  if (!args.quiet && !run.plan.empty()) std::cerr << "indentlab-batch: " << run.plan << "\n";
  if (!args.quiet)
    for (const auto& w : run.warnings)
      std::cerr << "indentlab-batch: warning: " << w << "\n";
  Exporter exporter;
  if (const auto code = make_exporter(args, run.scene, exporter)) return *code;

  Progress progress(args.quiet);
  RunOptions options;
  options.output = args.output;
  options.precision_choice = run.precision_choice;
  options.cancel = &g_interrupted;
  // The progress line reads only the surface state: fields are needed at the
  // frames alone, so the steps between go blocked in time.
  options.fields_every = 0;
#ifdef INDENTLAB_HAVE_RENDER
  if (exporter) options.fields_every = exporter->every();
#endif
  options.after_step = [&](const Simulation& sim, const RunRecorder& recorder) {
#ifdef INDENTLAB_HAVE_RENDER
    if (exporter) exporter->after_step(sim, recorder);
#else
    (void)recorder;
#endif
    progress.after_step(sim);
  };

  RunSummary summary;
  if (const auto code = run_or_exit_code(args, run.scene, options, progress, summary)) return *code;
  summary.warnings = run.warnings;
  if (!write_summary(args.summary, summary)) return 1;
#ifdef INDENTLAB_HAVE_RENDER
  if (exporter)
    if (const auto code = finish_frames(args, *exporter)) return *code;
#endif
  // A signal after the last step changes nothing: the run is complete.
  if (g_interrupted.load() && !summary.complete) {
    const int sig = received_signal();
    std::cerr << "indentlab-batch: interrupted by " << signal_name(sig) << " at step " << summary.steps
              << "; partial results written\n";
    return 128 + sig;
  }
  return 0;
}

} // namespace indentlab::app::batch
