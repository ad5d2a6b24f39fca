// indentlab-batch: the headless runner (issue 2, item 4). Parses the command
// line, builds the scene, starts the run; no physics here.

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "indentlab/error.hpp"
#include "indentlab/runner.hpp"
#include "indentlab/scene.hpp"

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_sigint(int) { g_interrupted.store(true); }

constexpr const char* kUsage = R"(usage: indentlab-batch [SCENE.json | --preset NAME] [--set KEY=VALUE]...
                       [--output RUN.h5] [--summary PATH|-] [--quiet]

Runs one IndentLab scene headless: the dynamic indentation of an elastic
half-space by a rigid punch (J. Aboudi 1977), dimensionless units (c1 = 1,
lengths in d, time in d/c1, stresses in lam + 2 mu).

  SCENE.json          scene file (JSON); without it and without --preset: fig2
  --preset NAME       a built-in scene: %s
  --set KEY=VALUE     change one scene key, dotted (repeatable), e.g.
                        --set punch.tan_theta=0.2 --set grid.dx=0.01
                        --set scheme.surface=paper --set time.t_end=2
  --output RUN.h5     write the run (HDF5, with an XDMF sidecar for ParaView
                        when snapshots are asked for: --set output.snapshot_interval=0.1)
  --summary PATH|-    write the summary JSON object to PATH, or stdout with -
                        keys: contact_speed (alpha/c1, fitted over the second
                        half), contact_speed_reference ((19), (P) or alpha0, else
                        null), regime, edge, load, t_end, steps, nx, ny, dx, dt,
                        wall_seconds, cell_updates_per_second, and more
  --print-scene       print the resolved scene JSON and exit
  --quiet             no progress line and no warnings on stderr
  --help              this text

Exit codes: 0 success; 1 failure during the run (the file written so far is
kept, marked incomplete); 2 bad input (message on stderr); 130 interrupted
(Ctrl-C: the current step is finished and what was computed is written).
)";

struct Args {
  std::string scene_file, preset, output, summary;
  std::vector<std::string> sets;
  bool quiet = false, print_scene = false, help = false;
};

Args parse(int argc, char** argv) {
  Args a;
  auto value = [&](int& k, const std::string& opt) -> std::string {
    if (k + 1 >= argc) throw indentlab::InputError(opt, "needs a value");
    return argv[++k];
  };
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--help" || arg == "-h") a.help = true;
    else if (arg == "--preset") a.preset = value(k, arg);
    else if (arg == "--set") a.sets.push_back(value(k, arg));
    else if (arg == "--output" || arg == "-o") a.output = value(k, arg);
    else if (arg == "--summary") a.summary = value(k, arg);
    else if (arg == "--quiet" || arg == "-q") a.quiet = true;
    else if (arg == "--print-scene") a.print_scene = true;
    else if (!arg.empty() && arg[0] == '-') throw indentlab::InputError(arg, "unknown option; see --help");
    else if (a.scene_file.empty()) a.scene_file = arg;
    else throw indentlab::InputError(arg, "more than one scene file given");
  }
  if (!a.scene_file.empty() && !a.preset.empty())
    throw indentlab::InputError("--preset", "give either a scene file or --preset, not both");
  return a;
}

std::string preset_list() {
  std::string s;
  for (const auto& n : indentlab::preset_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

} // namespace

int main(int argc, char** argv) {
  using namespace indentlab;
  Args args;
  Scene scene;
  std::vector<std::string> warnings;
  try {
    args = parse(argc, argv);
    if (args.help) {
      std::printf(kUsage, preset_list().c_str());
      return 0;
    }
    scene = !args.scene_file.empty() ? scene_from_file(args.scene_file)
                                     : scene_from_preset(args.preset.empty() ? "fig2" : args.preset);
    for (const auto& s : args.sets) apply_set(scene, s);
    warnings = validate(scene);
    if (args.print_scene) {
      std::cout << scene_to_json_text(scene) << "\n";
      return 0;
    }
  } catch (const Error& e) {
    std::cerr << "indentlab-batch: " << e.what() << "\n";
    return 2;
  }
  if (!args.quiet)
    for (const auto& w : warnings) std::cerr << "indentlab-batch: warning: " << w << "\n";

  std::signal(SIGINT, on_sigint);
  std::signal(SIGTERM, on_sigint);
  const auto start = std::chrono::steady_clock::now();
  double last_progress = 0;
  bool progress_shown = false;
  RunOptions options;
  options.output = args.output;
  options.cancel = &g_interrupted;
  options.after_step = [&](const Simulation& sim, const RunRecorder&) {
    if (args.quiet) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (el < 1.0 || el - last_progress < 0.5) return;
    last_progress = el;
    progress_shown = true;
    const double frac = static_cast<double>(sim.step_index()) / sim.steps();
    std::fprintf(stderr, "\rstep %d/%d  t = %.4f  X = %.5f  P = %.4g  %3.0f%%  eta %.0f s   ",
                 sim.step_index(), sim.steps(), sim.time(), sim.edge_subgrid(), sim.load(), 100 * frac,
                 frac > 0 ? el * (1 - frac) / frac : 0.0);
  };

  RunSummary summary;
  try {
    summary = run_scene(scene, options);
  } catch (const InputError& e) {
    if (progress_shown) std::fputc('\n', stderr);
    std::cerr << "indentlab-batch: " << e.what() << "\n";
    return 2;
  } catch (const IoError& e) {
    if (progress_shown) std::fputc('\n', stderr);
    std::cerr << "indentlab-batch: " << e.what() << "\n";
    return summary.steps == 0 ? 2 : 1;
  } catch (const Error& e) {
    if (progress_shown) std::fputc('\n', stderr);
    std::cerr << "indentlab-batch: run failed: " << e.what() << "\n";
    return 1;
  }
  if (progress_shown) std::fputc('\n', stderr);
  summary.warnings = warnings;
  if (!args.summary.empty()) {
    const std::string text = summary_to_json(summary).dump(2) + "\n";
    if (args.summary == "-") {
      std::cout << text;
    } else {
      std::ofstream out(args.summary);
      if (!(out << text)) {
        std::cerr << "indentlab-batch: cannot write summary to '" << args.summary << "'\n";
        return 1;
      }
    }
  }
  if (g_interrupted.load()) {
    std::cerr << "indentlab-batch: interrupted at step " << summary.steps << "; partial results written\n";
    return 130;
  }
  return 0;
}
