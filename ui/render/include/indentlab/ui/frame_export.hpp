#pragma once
/// @file frame_export.hpp
/// Headless frame export of a run (indentlab-batch --frames): numbered
/// PNG frames of chosen fields every N steps and at the last step, drawn by
/// FieldScene (and SurfacePlots for the "plots" layout) through an
/// OffscreenRenderer; optionally a film assembled by ffmpeg.
/// Files: DIR/<field>_<step, 5 digits>.png, e.g. out/sigma_yy_00010.png, the
/// field named in the scene's geometry (field_name: out/sigma_zz_00010.png,
/// u_r_00010.png in r-z; docs/axisymmetric.md).

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/ui/field_scene.hpp"

namespace indentlab::ui {

struct FrameExportOptions {
  std::string dir; ///< output directory (created)
  std::vector<FieldKind> fields{FieldKind::SigmaYY};
  int every = 10; ///< a frame every N steps (and the last step)
  int width = 1280, height = 720;
  std::string backend = "auto"; ///< osmesa | egl | auto
  std::string layout = "field"; ///< field | plots
  /// section: the (x, y) or (r, z) plane, mirrored (FieldScene); revolved:
  /// the axisymmetric solid revolved with a quarter cut (RevolvedScene;
  /// geometry = axisymmetric only, else the exporter throws InputError("--view")).
  std::string view_mode = "section";
  /// --follow: auto (a sliding punch's frames follow it, a window of
  /// grid.width; follow_view.hpp), off (the whole width), or the window's
  /// width in d (> 0; a punch that does not slide is never followed).
  std::string follow = "auto";
  std::string video; ///< FILE.mp4 or "" for none
  int fps = 20;      ///< frames per second of the film
  ViewOptions view = default_export_view();

  static ViewOptions default_export_view();
};

/// Parsers for the command-line values; throw InputError naming `option`.
std::vector<FieldKind> parse_field_list(const std::string& value, const std::string& option);
int parse_positive_int(const std::string& value, const std::string& option);
void parse_size(const std::string& value, const std::string& option, int& width, int& height);
std::string parse_backend(const std::string& value, const std::string& option);
std::string parse_layout(const std::string& value, const std::string& option);
std::string parse_view_mode(const std::string& value, const std::string& option);
/// auto, off, or a finite width > 0 (d) as written.
std::string parse_follow(const std::string& value, const std::string& option);

/// Path of the frame of `field` at `step`, the field named by field_name(field, geometry).
std::string frame_path(const std::string& dir, FieldKind field, int step,
                       Geometry geometry = Geometry::Plane);
/// Is ffmpeg on PATH?
bool ffmpeg_available();

class FrameExporter {
public:
  /// Creates the directory (IoError) and the offscreen renderer (RenderError).
  FrameExporter(const FrameExportOptions& options, const Scene& scene);
  ~FrameExporter();
  FrameExporter(const FrameExporter&) = delete;
  FrameExporter& operator=(const FrameExporter&) = delete;

  /// "osmesa (llvmpipe ..., GL 4.5 ...)".
  std::string backend_description() const;
  /// Hook for RunOptions::after_step: writes the frames due at this step.
  void after_step(const Simulation& sim, const RunRecorder& recorder);
  /// Write the frames of the current state now (whatever the step).
  void write_frames(const Simulation& sim, const RunRecorder* recorder);
  const std::vector<std::string>& written() const;
  /// Assemble the film(s) with ffmpeg: with one field, options.video; with
  /// several, <stem>_<field>.mp4 (the field named as in the frames' files). Returns false with a message
  /// (ffmpeg missing, or it failed); `message` always says what was done.
  /// When `*stop` turns true (a signal to the runner) ffmpeg is killed, its
  /// temporary removed, and false returned with "--video: interrupted while
  /// making 'FILE'; ...". ffmpeg is killed when the thread that called
  /// this ends (PR_SET_PDEATHSIG; the runner's main thread: with the process).
  bool make_videos(std::string& message, const std::atomic<bool>* stop = nullptr) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace indentlab::ui
