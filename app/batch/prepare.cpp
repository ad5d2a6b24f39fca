/// @file prepare.cpp
/// indentlab-batch before the run (run.hpp): the scene and every check that
/// makes bad input exit 2 before any work.

#include "run.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include <unistd.h>

#include "indentlab/accuracy.hpp"
#include "indentlab/error.hpp"
#include "indentlab/files.hpp"
#include "indentlab/precision_choice.hpp"
#ifdef INDENTLAB_HAVE_RENDER
#include "budget.hpp"
#include "indentlab/ui/offscreen.hpp"
#include "render_loader.hpp"
#endif

namespace indentlab::app::batch {

namespace {

/// Refuses, before the run, an output path that cannot be written or that a
/// renamed ".partial" would wrongly replace (files.hpp): a missing parent
/// directory, a parent that is not a directory or not writable, a directory,
/// a symbolic link, a device or a FIFO. `direct_ok`: a character device or
/// FIFO (behind a link or not) is written directly (--summary /dev/stdout).
void check_writable(const std::string& option, const std::string& path, bool direct_ok) {
  const PathKind k = target_kind(path);
  if (direct_ok && (k == PathKind::CharDevice || k == PathKind::Fifo)) return;
  try {
    check_replaceable(path);
  } catch (const IoError& e) {
    throw InputError(option, e.what());
  }
  const std::string dir = std::filesystem::path(path).parent_path().string();
  if (::access(dir.empty() ? "." : dir.c_str(), W_OK) != 0)
    throw InputError(option, "cannot write '" + path + "': directory '" +
                                 (dir.empty() ? std::string(".") : dir) + "': " + std::strerror(errno));
}

#ifdef INDENTLAB_HAVE_RENDER
/// Opens the renderer plugin (one malloc arena under a cap); false, with
/// its one line printed, where it is missing or broken.
bool open_renderer() {
  one_arena_under_a_cap();
  try {
    (void)render_api();
    return true;
  } catch (const ui::RenderError& e) {
    std::cerr << "indentlab-batch: " << e.what() << "\n";
    return false;
  }
}
#endif

/// --paper-figure: its budget and summary path checked, then the figure.
int paper_figure(const Args& args) {
#ifdef INDENTLAB_HAVE_RENDER
  // The renderer is opened only for what draws (render_loader.hpp): a
  // missing or broken one is a fault of the installation, exit 1.
  if (!open_renderer()) return 1;
  check_paper_figure_budget(render_api().paper_figure_scenes(
      args.scene.preset.empty() ? "fig2" : args.scene.preset, args.scene.sets));
  if (!args.summary.empty() && args.summary != "-") check_writable("--summary", args.summary, true);
  return paper_figure_main(args);
#else
  (void)args;
  throw InputError("--paper-figure", "this build has no renderer (VTK was not found when it was built)");
#endif
}

/// --precision P: scheme.precision, checked.
void apply_precision_option(const std::string& precision, Scene& scene) {
  if (precision.empty()) return;
  if (precision != "double" && precision != "float")
    throw InputError("--precision", "--precision " + precision + ": expected double or float");
  scene.scheme.precision = precision == "float" ? Precision::Float : Precision::Double;
}

/// The precision was given on the command line: --precision or --set scheme.precision=.
bool precision_given(const Args& args) {
  if (!args.precision.empty()) return true;
  for (const std::string& s : args.scene.sets)
    if (s.rfind("scheme.precision=", 0) == 0) return true;
  return false;
}

/// --accuracy A: grid.dx, grid.width, grid.depth and boundary.far by the
/// rule of docs/sweeps.md, and the precision by precision_choice.hpp unless
/// given on the command line; the rule's caveat as a warning, the plan.
void apply_accuracy(const Args& args, Prepared& run) {
  char* end = nullptr;
  const double acc = std::strtod(args.accuracy.c_str(), &end);
  if (end == args.accuracy.c_str() || *end != '\0')
    throw InputError("--accuracy", "--accuracy " + args.accuracy + ": expected a number in [1e-4, 0.1]");
  ResolutionPlan plan;
  try {
    plan = plan_resolution(run.scene, acc);
  } catch (const InputError& e) {
    if (e.key() != "accuracy") throw;
    throw InputError("--accuracy", std::string("--") + e.what());
  }
  run.scene = apply_resolution(run.scene, plan);
  if (precision_given(args)) {
    run.precision_choice = std::string(to_string(run.scene.scheme.precision)) + ": given on the command line";
  } else {
    const PrecisionChoice choice = choose_precision(run.scene, plan);
    run.scene.scheme.precision = choice.precision;
    run.precision_choice = choice.reason;
  }
  char grid[200];
  std::snprintf(grid, sizeof grid, "dx = %.6g (%.0f cells across the contact), width %.6g, depth %.6g; ",
                plan.dx, plan.cells, plan.width, plan.depth);
  run.plan = "--accuracy " + args.accuracy + ": " + grid + run.precision_choice;
  if (!plan.caveat.empty()) run.warnings.push_back("--accuracy: " + plan.caveat);
}

/// The frames' budget and options, with the renderer opened for them; false
/// (its line printed) when the renderer cannot be opened.
bool check_frames(const Args& args, const Scene& scene) {
  if (args.frames.empty()) return true;
#ifdef INDENTLAB_HAVE_RENDER
  // Their address space is checked before the renderer is opened.
  check_frame_budget(scene, args);
  if (!open_renderer()) return false;
  render_api().check_frames(frame_request(args));
  return true;
#else
  (void)scene;
  throw InputError("--frames", "this build has no renderer (VTK was not found when it was built)");
#endif
}

/// The stages of prepare() that may throw InputError.
std::optional<int> prepare_or_throw(int argc, char** argv, Args& args, Prepared& run) {
  args = parse(argc, argv);
  if (args.help) {
    print_usage();
    return 0;
  }
  if (!args.paper_figure.empty()) return paper_figure(args);
  run.scene = load_scene(args.scene);
  apply_precision_option(args.precision, run.scene);
  Prepared accuracy;
  if (!args.accuracy.empty()) {
    accuracy.scene = run.scene;
    apply_accuracy(args, accuracy);
    run.scene = accuracy.scene;
    run.plan = accuracy.plan;
    run.precision_choice = accuracy.precision_choice;
  }
  run.scene.receivers.insert(run.scene.receivers.end(), args.receivers.begin(), args.receivers.end());
  run.warnings = validate(run.scene);
  run.warnings.insert(run.warnings.end(), accuracy.warnings.begin(), accuracy.warnings.end());
  if (!check_frames(args, run.scene)) return 1;
  if (!args.summary.empty() && args.summary != "-") check_writable("--summary", args.summary, true);
  if (!args.output.empty()) check_writable("--output", args.output, false);
  if (args.print_scene) {
    std::cout << scene_to_json_text(run.scene) << "\n";
    return 0;
  }
  return std::nullopt;
}

} // namespace

std::optional<int> prepare(int argc, char** argv, Args& args, Prepared& run) {
  try {
    return prepare_or_throw(argc, argv, args, run);
  } catch (const Error& e) {
    std::cerr << "indentlab-batch: " << e.what() << "\n";
    return 2;
  }
}

#ifdef INDENTLAB_HAVE_RENDER
ui::FrameRequest frame_request(const Args& a) {
  return {a.frames, a.field, a.every, a.size, a.backend, a.layout, a.view, a.video, a.follow};
}
#endif

} // namespace indentlab::app::batch
