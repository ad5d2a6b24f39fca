#pragma once
/// @file args.hpp
/// indentlab-batch's command line: its options around the shared scene
/// options (scene_args.hpp), read and checked for combinations; nothing is
/// loaded or run here.

#include <string>
#include <utility>
#include <vector>

#include "scene_args.hpp"

namespace indentlab::app::batch {

struct Args {
  indentlab::app::SceneArgs scene; ///< SCENE.json | --preset NAME, --set KEY=VALUE (scene_args.hpp)
  std::string output, summary, accuracy, precision;
  std::vector<std::pair<double, double>> receivers;
  bool quiet = false, print_scene = false, help = false;
  // Frame export (--frames ...): the raw values, checked in check_frames().
  std::string frames, field, every, size, backend, layout, view, video, follow;
  std::string first_frame_option; ///< the first frame option seen (for "needs --frames")
  std::string paper_figure;       ///< --paper-figure DIR
};

/// Reads argv. Throws InputError naming the option: a missing or empty
/// value, an unknown option, a frame option without --frames, --paper-figure
/// with a scene file, --frames, --output or --print-scene.
Args parse(int argc, char** argv);

/// --help's text.
void print_usage();

} // namespace indentlab::app::batch
