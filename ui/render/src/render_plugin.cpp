/// @file render_plugin.cpp
/// libindentlab-render.so, the renderer plugin of indentlab-batch and
/// indentlab-sweep (render_plugin.hpp): the frame exporter, the paper
/// figures and the regime map behind a table of functions.

#include "indentlab/ui/render_plugin.hpp"

#include "indentlab/error.hpp"
#include "indentlab/ui/frame_export.hpp"
#include "indentlab/ui/regime_map.hpp"

namespace indentlab::ui {
namespace {

/// The frame-export options from the command line; InputError names the option.
FrameExportOptions frame_options(const FrameRequest& a) {
  FrameExportOptions o;
  o.dir = a.dir;
  if (!a.field.empty()) o.fields = parse_field_list(a.field, "--field");
  if (!a.every.empty()) o.every = parse_positive_int(a.every, "--every");
  if (!a.size.empty()) parse_size(a.size, "--size", o.width, o.height);
  if (!a.backend.empty()) o.backend = parse_backend(a.backend, "--backend");
  if (!a.layout.empty()) o.layout = parse_layout(a.layout, "--layout");
  if (!a.view.empty()) o.view_mode = parse_view_mode(a.view, "--view");
  if (!a.follow.empty()) o.follow = parse_follow(a.follow, "--follow");
  if (!a.video.empty()) {
    const auto dot = a.video.rfind('.');
    if (dot == std::string::npos || a.video.substr(dot) != ".mp4")
      throw InputError("--video", "the film is an .mp4 file; got '" + a.video + "'");
    o.video = a.video;
  }
  return o;
}

class Sink final : public FrameSink {
public:
  Sink(const FrameExportOptions& options, const Scene& scene)
      : every_(options.every), exporter_(options, scene) {}
  std::string backend_description() const override { return exporter_.backend_description(); }
  int every() const override { return every_; }
  void after_step(const Simulation& sim, const RunRecorder& recorder) override {
    exporter_.after_step(sim, recorder);
  }
  std::size_t written_count() const override { return exporter_.written().size(); }
  bool make_videos(std::string& message, const std::atomic<bool>* stop) const override {
    return exporter_.make_videos(message, stop);
  }

private:
  int every_;
  FrameExporter exporter_;
};

void check_frames(const FrameRequest& request) {
  (void)frame_options(request);
}

std::unique_ptr<FrameSink> make_frames(const FrameRequest& request, const Scene& scene) {
  return std::make_unique<Sink>(frame_options(request), scene);
}

PaperFigureResult paper_figure(const std::string& name, const PaperFigureOptions& options) {
  return make_paper_figure(name, options);
}

std::vector<std::string> regime_map(const SweepSpec& spec, const std::string& dir,
                                    const std::string& backend) {
  return write_regime_map(spec, dir, backend);
}

std::vector<Scene> figure_scenes(const std::string& name, const std::vector<std::string>& sets) {
  return paper_figure_scenes(name, sets);
}

const RenderApi g_api{kRenderApiVersion, &check_frames,  &make_frames,
                      &paper_figure,     &figure_scenes, &regime_map};

} // namespace
} // namespace indentlab::ui

extern "C" __attribute__((visibility("default"))) const indentlab::ui::RenderApi* indentlab_render_api() {
  return &indentlab::ui::g_api;
}
