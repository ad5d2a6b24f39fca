// FrameExporter: frames (and films) of a run, see frame_export.hpp.

#include "indentlab/ui/frame_export.hpp"

#include <sys/resource.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "child_process.hpp"
#include "indentlab/error.hpp"
#include "indentlab/files.hpp"
#include "indentlab/frame.hpp"
#include "indentlab/ui/field_style.hpp"
#include "indentlab/ui/offscreen.hpp"
#include "indentlab/ui/revolved_scene.hpp"
#include "indentlab/ui/surface_plots.hpp"

namespace indentlab::ui {

using detail::find_on_path;
using detail::last_line_of;
using detail::run_program;

ViewOptions FrameExportOptions::default_export_view() {
  ViewOptions v;
  v.show_wavefronts = true;
  v.show_rayleigh = true;
  v.show_mach_lines = true;
  return v;
}

std::vector<FieldKind> parse_field_list(const std::string& value, const std::string& option) {
  std::vector<FieldKind> fields;
  std::stringstream ss(value);
  std::string name;
  while (std::getline(ss, name, ',')) {
    try {
      fields.push_back(field_from_string(name));
    } catch (const InputError& e) {
      std::string msg = e.what();
      if (msg.rfind("field: ", 0) == 0) msg = msg.substr(7);
      throw InputError(option, msg);
    }
  }
  INDENTLAB_VERIFY(!fields.empty(), option, "needs at least one field name");
  return fields;
}

int parse_positive_int(const std::string& value, const std::string& option) {
  size_t used = 0;
  long v = 0;
  try {
    v = std::stol(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  INDENTLAB_VERIFY(used == value.size() && v >= 1 && v <= 1000000000, option,
                   "must be a positive integer, got '" << value << "'");
  return static_cast<int>(v);
}

void parse_size(const std::string& value, const std::string& option, int& width, int& height) {
  const auto x = value.find('x');
  bool ok = x != std::string::npos;
  int w = 0, h = 0;
  if (ok) {
    try {
      size_t u1 = 0, u2 = 0;
      const std::string a = value.substr(0, x), b = value.substr(x + 1);
      w = std::stoi(a, &u1);
      h = std::stoi(b, &u2);
      ok = u1 == a.size() && u2 == b.size();
    } catch (const std::exception&) {
      ok = false;
    }
  }
  INDENTLAB_VERIFY(ok && w >= 16 && h >= 16 && w <= 8192 && h <= 8192, option,
                   "must be WIDTHxHEIGHT with 16..8192 pixels each, e.g. 1280x720; got '" << value << "'");
  width = w;
  height = h;
}

std::string parse_backend(const std::string& value, const std::string& option) {
  INDENTLAB_VERIFY(value == "osmesa" || value == "egl" || value == "auto", option,
                   "'" << value << "' is not a backend; allowed: osmesa, egl, auto");
  return value;
}

std::string parse_layout(const std::string& value, const std::string& option) {
  INDENTLAB_VERIFY(value == "field" || value == "plots", option,
                   "'" << value << "' is not a layout; allowed: field, plots");
  return value;
}

std::string parse_view_mode(const std::string& value, const std::string& option) {
  INDENTLAB_VERIFY(value == "section" || value == "revolved", option,
                   "'" << value << "' is not a view; allowed: section, revolved");
  return value;
}

std::string parse_follow(const std::string& value, const std::string& option) {
  if (value == "auto" || value == "off") return value;
  char* end = nullptr;
  const double w = std::strtod(value.c_str(), &end);
  INDENTLAB_VERIFY(!value.empty() && end == value.c_str() + value.size() && std::isfinite(w) && w > 0, option,
                   "'" << value << "' is not a window; allowed: auto, off, or its width in d (> 0)");
  return value;
}

std::string frame_path(const std::string& dir, FieldKind field, int step, Geometry geometry) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%05d.png", field_name(field, geometry), step);
  return (std::filesystem::path(dir) / name).string();
}

bool ffmpeg_available() {
  return !find_on_path("ffmpeg").empty();
}

struct FrameExporter::Impl {
  FrameExportOptions options;
  Geometry geometry = Geometry::Plane; // names the files (field_name)
  double t_end = 1;
  std::unique_ptr<OffscreenRenderer> renderer;
  FieldScene scene;
  std::unique_ptr<RevolvedScene> revolved; // the revolved view only
  double sphere_radius = 0;                // > 0: the punch is a ball (revolved view)
  std::unique_ptr<SurfacePlots> plots;
  Frame frame;
  std::vector<std::string> written;
  int last_written_step = -1;
};

FrameExporter::FrameExporter(const FrameExportOptions& options, const Scene& scene)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->geometry = scene.geometry;
  impl_->t_end = scene.time.t_end;
  // Impacts and load-unload tables: p and P in the time label, and a p(t), P(t) chart.
  const bool punch = scene.motion.kind == MotionKind::Impact || scene.motion.kind == MotionKind::Table;
  impl_->options.view.show_punch_state = impl_->options.view.show_punch_state || punch;
  // A sliding punch: the frames follow it (follow_view.hpp) unless --follow off.
  const std::string follow = parse_follow(options.follow, "--follow");
  impl_->options.view.follow_punch = scene.sliding() && follow != "off";
  if (follow != "auto" && follow != "off")
    impl_->options.view.follow_width = std::strtod(follow.c_str(), nullptr);
  const bool revolved = options.view_mode == "revolved";
  if (revolved && scene.geometry != Geometry::Axisymmetric)
    throw InputError(
        "--view",
        "revolved needs geometry = axisymmetric (the scene is plane strain); allowed here: section");
  try {
    make_directories(options.dir);
  } catch (const IoError& e) {
    throw InputError("--frames", e.what());
  }
  impl_->renderer = std::make_unique<OffscreenRenderer>(options.width, options.height, options.backend);
  vtkRenderWindow* win = impl_->renderer->window();
  if (revolved) {
    impl_->revolved = std::make_unique<RevolvedScene>();
    if (scene.punch.shape == PunchShape::Sphere) impl_->sphere_radius = scene.punch.radius;
  }
  if (options.layout == "plots") {
    if (revolved) {
      impl_->revolved->set_viewport(0.0, 0.0, 0.6, 1.0);
      impl_->revolved->attach(win);
    } else {
      impl_->scene.set_viewport(0.0, 0.0, 0.6, 1.0);
      impl_->scene.attach(win);
    }
    impl_->plots = std::make_unique<SurfacePlots>(punch);
    impl_->plots->set_scene(scene);
    impl_->plots->attach(win, {0.6, 0.0, 1.0, 1.0});
  } else if (revolved) {
    impl_->revolved->attach(win);
  } else {
    impl_->scene.attach(win);
  }
}

FrameExporter::~FrameExporter() = default;

std::string FrameExporter::backend_description() const {
  return impl_->renderer->backend_description();
}
const std::vector<std::string>& FrameExporter::written() const {
  return impl_->written;
}

void FrameExporter::after_step(const Simulation& sim, const RunRecorder& recorder) {
  const int step = sim.step_index();
  if (step % impl_->options.every == 0 || sim.finished()) write_frames(sim, &recorder);
}

void FrameExporter::write_frames(const Simulation& sim, const RunRecorder* recorder) {
  const int step = sim.step_index();
  if (step == impl_->last_written_step) return;
  impl_->last_written_step = step;
  for (FieldKind field : impl_->options.fields) {
    fill_frame(sim, field, impl_->frame);
    if (impl_->revolved)
      impl_->revolved->update(impl_->frame, impl_->options.view, impl_->sphere_radius);
    else
      impl_->scene.update(impl_->frame, impl_->options.view);
    if (impl_->plots) {
      static const std::vector<double> none;
      // The punch's p(t) first: an impact's a(t) reference follows it.
      if (recorder)
        impl_->plots->update_punch(recorder->t(), recorder->penetration(), recorder->load(),
                                   recorder->load_lag(), impl_->t_end);
      impl_->plots->update(impl_->frame, recorder ? recorder->t() : none, recorder ? recorder->edge() : none,
                           impl_->t_end);
    }
    const std::string path = frame_path(impl_->options.dir, field, step, impl_->geometry);
    impl_->renderer->render_png(path);
    impl_->written.push_back(path);
  }
}

// Each film is written by ffmpeg to FILE.mp4.partial in the film's own
// directory and renamed to FILE.mp4 only when ffmpeg exited 0 (synced
// first): a failed, killed or capped ffmpeg leaves no file that looks like a
// film; the temporary is removed, and so it is when `*stop` turns true (a
// signal to the runner: ffmpeg is killed). A stale temporary of an earlier
// run killed with SIGKILL is overwritten (ffmpeg -y). docs/engineering/reliability.md,
// "Memory caps" and the fault table.
bool FrameExporter::make_videos(std::string& message, const std::atomic<bool>* stop) const {
  const auto& o = impl_->options;
  if (o.video.empty()) {
    message = "";
    return true;
  }
  std::string done;
  auto failed = [&](const std::string& film, const std::string& why) {
    message = "--video: cannot make '" + film + "': " + why + "; " +
              (done.empty() ? std::string("no film written") : "only " + done + " written") +
              ", the frames are in " + o.dir;
    return false;
  };
  for (FieldKind field : o.fields) {
    const std::string name = field_name(field, impl_->geometry);
    std::filesystem::path out(o.video);
    if (o.fields.size() > 1)
      out = out.parent_path() / (out.stem().string() + "_" + name + out.extension().string());
    const std::string film = out.string(), partial = film + ".partial";
    if (!ffmpeg_available()) return failed(film, "ffmpeg is not installed (not on PATH)");
    try {
      check_replaceable(film);
    } catch (const IoError& e) {
      return failed(film, e.what());
    }
    const std::string pattern = (std::filesystem::path(o.dir) / (name + "_*.png")).string();
    // Under an address-space limit ffmpeg, a process of its own under the
    // same limit, takes one malloc arena and a fixed number of threads, as
    // indentlab-batch's estimate of it assumes (ffmpeg_need in batch_main:
    // with its defaults, one arena and thread per core, x264 failed to open
    // its encoder at 459 MiB; docs/engineering/reliability.md, "Memory caps").
    rlimit cap{};
    const bool capped = ::getrlimit(RLIMIT_AS, &cap) == 0 && cap.rlim_cur != RLIM_INFINITY;
    std::vector<std::string> argv = {"ffmpeg", "-nostdin", "-y", "-loglevel", "error"};
    if (capped) argv.insert(argv.end(), {"-threads", "2", "-filter_threads", "1"});
    argv.insert(argv.end(), {"-framerate", std::to_string(o.fps), "-pattern_type", "glob", "-i", pattern,
                             "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264"});
    if (capped) argv.insert(argv.end(), {"-threads", "2"});
    // The container is named (-f mp4): the temporary's name does not end in .mp4.
    argv.insert(argv.end(), {"-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", partial});
    const std::vector<std::string> env =
        capped ? std::vector<std::string>{"MALLOC_ARENA_MAX=1"} : std::vector<std::string>{};
    std::string output;
    bool stopped = false;
    const std::string why = run_program(argv, env, output, stop, stopped);
    if (stopped) {
      std::error_code ec;
      std::filesystem::remove(partial, ec);
      message = "--video: interrupted while making '" + film + "'; " +
                (done.empty() ? std::string("no film written") : "only " + done + " written") +
                ", the frames are in " + o.dir;
      return false;
    }
    if (!why.empty()) {
      std::error_code ec;
      std::filesystem::remove(partial, ec);
      const std::string said = last_line_of(output);
      return failed(film, "ffmpeg failed (" + why + (said.empty() ? "" : ": " + said) + ")");
    }
    try {
      sync_file(partial);
    } catch (const IoError& e) {
      std::error_code ec;
      std::filesystem::remove(partial, ec);
      return failed(film, e.what());
    }
    if (std::rename(partial.c_str(), film.c_str()) != 0) {
      const std::string cause = std::strerror(errno);
      std::error_code ec;
      std::filesystem::remove(partial, ec);
      return failed(film, "cannot rename '" + partial + "' to it: " + cause);
    }
    sync_parent_dir(film);
    done += (done.empty() ? "" : ", ") + film;
  }
  message = "video: wrote " + done;
  return true;
}

} // namespace indentlab::ui
