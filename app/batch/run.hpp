#pragma once
/// @file run.hpp
/// indentlab-batch's two stages after the command line: prepare (the scene
/// loaded, resolved and validated, every output path and budget checked, so
/// that bad input exits 2 before any work) and run (the run, its summary,
/// frames and films; exit 0, 1 or 128 + a signal).

#include <optional>
#include <string>
#include <vector>

#include "args.hpp"
#include "indentlab/scene.hpp"
#ifdef INDENTLAB_HAVE_RENDER
#include "indentlab/ui/render_plugin.hpp"
#endif

namespace indentlab::app::batch {

/// A run ready to start.
struct Prepared {
  Scene scene;                       ///< resolved (--set, --accuracy, --receiver) and validated
  std::vector<std::string> warnings; ///< validation's, and --accuracy's caveat
  std::string plan;                  ///< --accuracy: the grid and precision chosen, and why ("" without)
  std::string precision_choice;      ///< --accuracy: the precision and why, for the summary ("" without)
};

/// Reads argv and prepares the run. Returns the exit code when the program
/// is done here (--help, --print-scene, --paper-figure, bad input: 2, a
/// missing renderer: 1), else nothing and `run` filled.
std::optional<int> prepare(int argc, char** argv, Args& args, Prepared& run);

/// Runs the prepared scene: progress, frames, the summary, films. Returns the exit code.
int run_batch(const Args& args, const Prepared& run);

#ifdef INDENTLAB_HAVE_RENDER
/// --paper-figure DIR: the figure's runs and files. Returns the exit code.
int paper_figure_main(const Args& args);

/// The frame-export options as given; the renderer plugin parses them.
ui::FrameRequest frame_request(const Args& a);
#endif

} // namespace indentlab::app::batch
