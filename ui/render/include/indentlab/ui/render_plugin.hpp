#pragma once
/// @file render_plugin.hpp
/// The offscreen renderer as a plugin of indentlab-batch and indentlab-sweep
/// (docs/engineering/reliability.md, "Memory caps"): VTK, Mesa/LLVM and ICU are about 210 of the 270 MiB the
/// batch runner mapped at start when it was linked with them. The render code
/// (frame export, paper figures) is built into a shared library,
/// libindentlab-render.so, that indentlab-batch opens with dlopen only when a
/// run asks for frames, a film or a paper figure; a run without them never
/// maps it. indentlab-sweep opens it the same way, for the regime map only.
///
/// The plugin links no copy of the solver: it uses the executable's (exported
/// with -rdynamic), so there is one solver and one exception hierarchy. Its
/// only symbol looked up by name is indentlab_render_api(), which returns a
/// table of functions whose version must equal kRenderApiVersion.

#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/sweep.hpp"
#include "indentlab/ui/paper_figure.hpp"

namespace indentlab::ui {

/// The --frames options as given on the command line ("" = not given).
struct FrameRequest {
  std::string dir, field, every, size, backend, layout, view, video, follow;
};

/// A frame exporter (FrameExporter) behind the plugin boundary.
class FrameSink {
public:
  virtual ~FrameSink() = default;
  /// "osmesa (llvmpipe ..., GL 4.5 ...)".
  virtual std::string backend_description() const = 0;
  /// A frame every N steps (the parsed --every).
  virtual int every() const = 0;
  /// Hook for RunOptions::after_step.
  virtual void after_step(const Simulation& sim, const RunRecorder& recorder) = 0;
  virtual std::size_t written_count() const = 0;
  /// FrameExporter::make_videos.
  virtual bool make_videos(std::string& message, const std::atomic<bool>* stop) const = 0;
};

/// Raise it with every change of this file.
constexpr int kRenderApiVersion = 4;

struct RenderApi {
  int version = kRenderApiVersion;
  /// Checks the --frames options before the run (InputError naming the option).
  void (*check_frames)(const FrameRequest& request) = nullptr;
  /// The exporter: creates the directory (IoError) and the renderer (RenderError).
  std::unique_ptr<FrameSink> (*make_frames)(const FrameRequest& request, const Scene& scene) = nullptr;
  /// make_paper_figure (paper_figure.hpp).
  PaperFigureResult (*make_paper_figure)(const std::string& name,
                                         const PaperFigureOptions& options) = nullptr;
  /// paper_figure_scenes (paper_figure.hpp): the runs' scenes, before any is run.
  std::vector<Scene> (*paper_figure_scenes)(const std::string& name,
                                            const std::vector<std::string>& sets) = nullptr;
  /// write_regime_map (regime_map.hpp): DIR/regime_map.svg and .png of a sweep.
  std::vector<std::string> (*write_regime_map)(const SweepSpec& spec, const std::string& dir,
                                               const std::string& backend) = nullptr;
};

} // namespace indentlab::ui

/// The plugin's entry point (looked up with dlsym).
extern "C" const indentlab::ui::RenderApi* indentlab_render_api();
