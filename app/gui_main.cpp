// indentlab: the interactive visualiser. Parses the command line,
// builds the scene and starts the main window; no physics and no drawing here.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <tuple>
#include <unistd.h>
#include <utility>
#include <vector>

#include <QApplication>
#include <QDockWidget>
#include <QSurfaceFormat>

#include "indentlab/error.hpp"
#include "indentlab/gui/field_view.hpp"
#include "indentlab/gui/main_window.hpp"
#include "indentlab/gui/quit_on_signals.hpp"
#include "indentlab/gui/regime_tab.hpp"
#include "indentlab/gui/teach_tools.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "indentlab/sweep.hpp"
#include "scene_args.hpp"

namespace {

constexpr const char* kUsage =
    R"(usage: indentlab [SCENE.json | --preset NAME] [--set KEY=VALUE]... [--field NAME]
                 [--paused] [--reference-set KEY=VALUE]... [--difference] [--presenter] [--revolved]
                 [--sweep DIR] [--screenshot FILE.png [--steps N] [--size WxH]]

The IndentLab visualiser: a rigid punch indenting an elastic half-space
(J. Aboudi 1977), simulated and shown live. Dimensionless units (c1 = 1,
lengths in d, time in d/c1, stresses in lam + 2 mu).

%s  --set KEY=VALUE     change one scene key, dotted (repeatable), as for
                        indentlab-batch: --set punch.tan_theta=0.2
  --field NAME        field shown: %s
  --paused            open the window without starting the run
  --presenter         presenter mode (F11): larger fonts, panels hidden, full screen
  --reference-set KEY=VALUE
                      compare runs: first run the scene with this key changed
                        (repeatable; --steps N steps of it, or all), pin it as
                        the reference (dashed in the plots), then the scene
  --difference        with a reference: show field(run) - field(reference)
  --painter-view      no OpenGL at all: the field drawn with QPainter, the
                        revolved view rendered offscreen (OSMesa). Without it
                        the section is painted with QPainter anyway on a
                        software renderer (llvmpipe, softpipe, swrast,
                        SwiftShader) and drawn by VTK on a GPU or with
                        INDENTLAB_FIELD_GL=glx|egl (docs/gui.md, Field view)
  --revolved          axisymmetric scenes: open the revolved 3-D view (a quarter
                        cut away) instead of the (r, z) section
  --sweep DIR         open a saved sweep (indentlab-sweep's DIR, or its SPEC
                        file with results.csv beside it) in the Regime tab
  --screenshot FILE   run --steps N steps (default: the whole run), write a
                        PNG of the window to FILE and exit (no settings read)
  --size WxH          window size for --screenshot (default 1500x950)
  --help              this text

Keys: Space run/pause, . step, Ctrl+R reset, Left/Right/Home/End scrub,
F reset the view, Ctrl+S save run, Ctrl+O open run, Ctrl+E export PNG,
Ctrl+Shift+E export CSV, F11 presenter mode, Ctrl+Q quit. A click on the
field places a receiver (its trace, with the predicted arrivals, in the
Receivers panel).
)";

struct Args {
  indentlab::app::SceneArgs scene; ///< SCENE.json | --preset NAME, --set KEY=VALUE (scene_args.hpp)
  std::string field, screenshot, sweep;
  std::vector<std::string> reference_sets;
  int steps = -1, width = 1500, height = 950;
  bool paused = false, help = false, difference = false, painter_view = false, presenter = false,
       revolved = false;
};

/// "N" as a whole number of steps, 0 or more (no sign, no trailing text).
int parse_steps(const std::string& v) {
  const auto bad = [&] {
    return indentlab::InputError("--steps", "'" + v + "': give a whole number of steps, 0 or more");
  };
  if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos) throw bad();
  try {
    return std::stoi(v);
  } catch (const std::exception&) {
    throw bad();
  }
}

/// "WxH", 200 to 8192 pixels each (no trailing text).
std::pair<int, int> parse_size(const std::string& v) {
  int w = 0, h = 0, used = 0;
  if (std::sscanf(v.c_str(), "%dx%d%n", &w, &h, &used) != 2 || used != static_cast<int>(v.size()) ||
      w < 200 || h < 200 || w > 8192 || h > 8192)
    throw indentlab::InputError("--size", "'" + v + "': give WxH, 200 to 8192 pixels each (e.g. 1500x950)");
  return {w, h};
}

Args parse(int argc, char** argv) {
  using indentlab::app::take_scene_arg;
  Args a;
  const indentlab::app::ArgReader args(argc, argv);
  auto value = [&](int& k, const std::string& opt, const std::string& takes) {
    return args.value(k, opt, takes);
  };
  bool size_given = false, steps_given = false;
  for (int k = 1; k < args.size(); ++k) {
    const std::string arg = args[k];
    if (arg == "--help" || arg == "-h")
      a.help = true;
    else if (take_scene_arg(args, k, a.scene))
      continue;
    else if (arg == "--field")
      a.field = value(k, arg, "one of " + indentlab::app::join_names(indentlab::field_names()));
    else if (arg == "--paused")
      a.paused = true;
    else if (arg == "--presenter")
      a.presenter = true;
    else if (arg == "--reference-set")
      a.reference_sets.push_back(value(k, arg, "KEY=VALUE"));
    else if (arg == "--difference")
      a.difference = true;
    else if (arg == "--painter-view")
      a.painter_view = true;
    else if (arg == "--revolved")
      a.revolved = true;
    else if (arg == "--screenshot")
      a.screenshot = value(k, arg, "a PNG file to write");
    else if (arg == "--sweep")
      a.sweep = value(k, arg, "a sweep directory or its SPEC file");
    else if (arg == "--steps") {
      a.steps = parse_steps(value(k, arg, "a whole number of steps, 0 or more"));
      steps_given = true;
    } else if (arg == "--size") {
      std::tie(a.width, a.height) = parse_size(value(k, arg, "WxH, e.g. 1500x950"));
      size_given = true;
    } else
      indentlab::app::unknown_option(arg);
  }
  indentlab::app::check_scene_args(a.scene);
  if (a.help) return a;
  // Options that mean nothing without the one they belong to are refused,
  // not ignored (as the batch runner's frame options without --frames).
  if (steps_given && a.screenshot.empty() && a.reference_sets.empty())
    throw indentlab::InputError("--steps", "only with --screenshot FILE or --reference-set KEY=VALUE");
  if (size_given && a.screenshot.empty())
    throw indentlab::InputError("--size", "only with --screenshot FILE");
  return a;
}

/// The scenes and the field of a visualiser session, checked.
struct Prepared {
  indentlab::Scene scene, reference;
  indentlab::FieldKind field = indentlab::FieldKind::SigmaYY;
};

/// Loads and validates the scene and the reference, and checks what the
/// options ask of them; throws InputError naming the option (exit 2).
Prepared prepare(const Args& args) {
  using namespace indentlab;
  Prepared p;
  p.scene = app::load_scene(args.scene);
  validate(p.scene);
  p.reference = p.scene;
  for (const auto& s : args.reference_sets)
    apply_set(p.reference, s);
  validate(p.reference);
  if (args.difference && args.reference_sets.empty())
    throw InputError("--difference", "needs a reference (--reference-set KEY=VALUE)");
  if (!args.field.empty()) {
    try {
      p.field = field_from_string(args.field);
    } catch (const InputError&) {
      throw InputError("--field",
                       "'" + args.field + "' is not a field; allowed: " + app::join_names(field_names()));
    }
  }
  // --steps runs the scene for the screenshot, else the reference.
  if (args.steps >= 0) {
    const bool of_scene = !args.screenshot.empty();
    const int most = of_scene ? p.scene.steps() : p.reference.steps();
    if (args.steps > most)
      throw InputError("--steps", std::to_string(args.steps) + ": allowed 0.." + std::to_string(most) +
                                      (of_scene ? " (the scene's steps)" : " (the reference's steps)"));
  }
  if (args.revolved && p.scene.geometry != Geometry::Axisymmetric)
    throw InputError("--revolved", "needs geometry = axisymmetric (the scene is plane strain)");
  if (!args.sweep.empty()) {
    const std::filesystem::path path(args.sweep);
    try {
      sweep_spec_from_file((std::filesystem::is_directory(path) ? path / "sweep.json" : path).string());
    } catch (const Error& e) {
      throw InputError("--sweep", e.what());
    }
  }
  return p;
}

/// The window, as the options ask; QApplication's exit code, or the
/// screenshot's (0, or 1 if it failed), or 1 or 2 for an option that fails
/// once the window exists.
int start_window(int argc, char** argv, const Args& args, const Prepared& p) {
  using namespace indentlab;
  // VTK needs an OpenGL 3.2 core context; set before QApplication exists.
  QSurfaceFormat::setDefaultFormat(gui::FieldView::surfaceFormat());
  QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
  QApplication app(argc, argv);
  QApplication::setOrganizationName("IndentLab");
  QApplication::setApplicationName("indentlab");
  QApplication::setApplicationVersion("0.1.0");

  const bool shot = !args.screenshot.empty();
  // SIGINT, SIGTERM, SIGHUP: close the windows (the run's temporary file is
  // removed with them) and exit 128 + the signal; a screenshot's own loop
  // ends with the window, and no PNG is written.
  gui::quit_on_signals(app);
  gui::MainWindowOptions options;
  options.use_settings = !shot;
  options.autostart = !shot && !args.paused;
  options.painter_view = args.painter_view;
  gui::MainWindow window(p.scene, options);
  if (!args.field.empty()) window.setField(p.field);
  if (shot) window.resize(args.width, args.height);
  window.show();
  if (args.presenter) window.teachTools()->setPresenterMode(true);
  if (args.revolved && !window.setRevolvedView(true)) {
    std::cerr << "indentlab: --revolved: the 3-D view needs an OpenGL 3.2 context (none here)\n";
    return 1;
  }
  if (!args.sweep.empty()) {
    if (!window.regimeTab()->load(QString::fromStdString(args.sweep))) {
      std::cerr << "indentlab: --sweep: " << window.regimeTab()->statusText().toStdString() << "\n";
      return 2;
    }
    window.regimeTab()->dock()->raise();
  }
  if (!args.reference_sets.empty()) {
    if (!window.pinReferenceRun(p.reference, p.scene, args.steps)) {
      std::cerr << "indentlab: the reference run failed\n";
      return 1;
    }
    if (args.difference) window.setDifference(true);
    if (options.autostart) window.runOrPause();
  }
  if (shot) {
    const int steps = args.steps >= 0 ? args.steps : p.scene.steps();
    const bool written = window.screenshot(QString::fromStdString(args.screenshot), steps);
    if (const int sig = gui::quit_signal()) return 128 + sig;
    if (!written) {
      std::cerr << "indentlab: screenshot failed\n";
      return 1;
    }
    return 0;
  }
  return QApplication::exec();
}

} // namespace

int main(int argc, char** argv) {
  using namespace indentlab;
  // The solver's OpenMP threads should sleep between parallel regions, not
  // spin: spinning workers take the CPU from the GUI thread and from the HDF5
  // writes on a machine with few cores (a run can be several times slower).
  // libgomp reads the policy when it is loaded, before main: re-execute once
  // with it set, unless the user chose one.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "passive", 1);
    execv("/proc/self/exe", argv);
    // If that fails, run on with the default policy.
  }
  // Mesa's llvmpipe (software OpenGL) rasterises in the thread that draws
  // rather than in threads of its own (one per core): the field view's render
  // then takes the GUI thread's time only, and the solver keeps the other
  // cores (measured, docs/engineering/redraw_rate.md: the same CPU per redraw either way). Read
  // when the GL display is opened; a value the user set is kept.
  setenv("LP_NUM_THREADS", "0", 0);
  Args args;
  Prepared prepared;
  try {
    args = parse(argc, argv);
    if (args.help) {
      std::printf(kUsage, app::scene_options_help().c_str(), app::join_names(field_names()).c_str());
      return 0;
    }
    prepared = prepare(args);
  } catch (const Error& e) {
    std::cerr << "indentlab: " << e.what() << "\n";
    return 2;
  }
  return start_window(argc, argv, args, prepared);
}
