// indentlab-sweep: parameter sweeps. Parses the command line and
// starts the sweep of the solver library (indentlab/sweep.hpp); no physics here.

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

#include "indentlab/error.hpp"
#include "indentlab/sweep.hpp"
#include "scene_args.hpp"
#ifdef INDENTLAB_HAVE_RENDER
#include "render_loader.hpp"
#endif

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_signal(int) {
  g_interrupted.store(true);
}

constexpr const char* kUsage = R"(usage: indentlab-sweep SPEC.json --out DIR [--jobs N] [--resume] [--quiet]
       indentlab-sweep SPEC.json --out DIR --emit slurm [--tasks N]

Runs a parameter sweep of IndentLab scenes (docs/sweeps.md): the product of
the SPEC's axes, one row per case in DIR/results.csv (and DIR/results.h5),
written as cases finish, and the regime map DIR/regime_map.png and .svg.

  SPEC.json         {"name", "base": scene | {"preset": NAME}, "set": {KEY: VALUE},
                     "axes": {KEY: [values] | {"from", "to", "steps", "scale": "linear"|"log"}},
                     "accuracy": relative target on the contact-edge speed}
  --out DIR         the sweep's directory (created)
  --jobs N          cases run in parallel (default: the machine's cores, %u);
                      each case is single-threaded when cases outnumber cores
  --resume          continue DIR: run only the cases without an ok row
  --emit slurm      write DIR/sweep.sbatch (a job array) instead of running;
                      then: sbatch DIR/sweep.sbatch
  --tasks N         array tasks for --emit slurm (default 16; at most the cases)
  --task K          (used by sweep.sbatch) run chunk K of --tasks into DIR/parts/
  --quiet           no progress on stderr
  --help            this text

Exit codes: 0 every case ok; 1 some case failed or was refused (its row says
why), or the table could not be written; 2 bad input; 130 interrupted (the
finished rows are kept; continue with --resume).
)";

struct Args {
  std::string spec, out, emit;
  int jobs = 0, tasks = 16, task = -1;
  bool resume = false, quiet = false, help = false, tasks_given = false;
};

int parse_int(const std::string& opt, const std::string& text, int lo, int hi) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || used == 0 || v < lo || v > hi)
    throw indentlab::InputError(opt, opt + " " + text + ": allowed range integer in [" + std::to_string(lo) +
                                         ", " + std::to_string(hi) + "]");
  return v;
}

Args parse(int argc, char** argv) {
  Args a;
  const indentlab::app::ArgReader args(argc, argv, true);
  auto value = [&](int& k, const std::string& opt) { return args.value(k, opt); };
  for (int k = 1; k < args.size(); ++k) {
    const std::string arg = args[k];
    if (arg == "--help" || arg == "-h")
      a.help = true;
    else if (arg == "--out" || arg == "-o")
      a.out = value(k, arg);
    else if (arg == "--jobs" || arg == "-j")
      a.jobs = parse_int(arg, value(k, arg), 1, 1024);
    else if (arg == "--resume")
      a.resume = true;
    else if (arg == "--quiet" || arg == "-q")
      a.quiet = true;
    else if (arg == "--emit")
      a.emit = value(k, arg);
    else if (arg == "--tasks") {
      a.tasks = parse_int(arg, value(k, arg), 1, 100000);
      a.tasks_given = true;
    } else if (arg == "--task")
      a.task = parse_int(arg, value(k, arg), 0, 99999);
    else if (!arg.empty() && arg[0] == '-')
      indentlab::app::unknown_option(arg);
    else if (a.spec.empty())
      a.spec = arg;
    else
      throw indentlab::InputError(arg, "more than one SPEC given");
  }
  if (a.help) return a;
  if (a.spec.empty())
    throw indentlab::InputError("SPEC", "missing; usage: indentlab-sweep SPEC.json --out DIR");
  if (a.out.empty()) throw indentlab::InputError("--out", "missing; give the sweep's directory");
  if (!a.emit.empty() && a.emit != "slurm")
    throw indentlab::InputError("--emit", "--emit " + a.emit + ": allowed: slurm");
  if (a.emit.empty() && a.tasks_given && a.task < 0)
    throw indentlab::InputError("--tasks", "only with --emit slurm or --task");
  if (!a.emit.empty() && (a.resume || a.task >= 0))
    throw indentlab::InputError("--emit", "--emit slurm writes the job; it takes no --resume or --task");
  return a;
}

/// The regime map, when this build has a renderer; a failure is reported, not fatal.
void draw_map(const indentlab::SweepSpec& spec, const std::string& dir, bool quiet) {
#ifdef INDENTLAB_HAVE_RENDER
  try {
    // The renderer plugin is opened here, after the cases (render_loader.hpp).
    const auto files = indentlab::app::render_api("the regime map").write_regime_map(spec, dir, "auto");
    if (!quiet)
      for (const auto& f : files)
        std::cerr << "sweep: wrote " << f << "\n";
  } catch (const std::exception& e) {
    std::cerr << "indentlab-sweep: regime map: " << e.what() << "\n";
  }
#else
  (void)spec;
  (void)dir;
  if (!quiet) std::cerr << "sweep: this build has no renderer (VTK); no regime map drawn\n";
#endif
}

} // namespace

int main(int argc, char** argv) {
  using namespace indentlab;
  Args args;
  SweepSpec spec;
  try {
    args = parse(argc, argv);
    if (args.help) {
      std::printf(kUsage, std::max(1u, std::thread::hardware_concurrency()));
      return 0;
    }
    spec = sweep_spec_from_file(args.spec);
    if (args.emit == "slurm") {
      std::error_code ec;
      const auto program = std::filesystem::canonical("/proc/self/exe", ec);
      const std::string path = emit_slurm(spec, args.out, args.tasks, program.string());
      std::cout << path << "\n";
      return 0;
    }
  } catch (const Error& e) {
    std::cerr << "indentlab-sweep: " << e.what() << "\n";
    return 2;
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  SweepOptions o;
  o.out_dir = args.out;
  o.jobs = args.jobs;
  o.resume = args.resume;
  o.cancel = &g_interrupted;
  o.task = args.task;
  o.tasks = args.task >= 0 ? args.tasks : 0;
  if (!args.quiet) o.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  SweepOutcome r;
  try {
    if (!args.quiet)
      std::cerr << "sweep: " << spec.case_count() << " cases"
                << (spec.name.empty() ? "" : " (" + spec.name + ")") << " into " << args.out << "\n";
    r = run_sweep(spec, o);
  } catch (const InputError& e) {
    std::cerr << "indentlab-sweep: " << e.what() << "\n";
    return 2;
  } catch (const Error& e) {
    std::cerr << "indentlab-sweep: " << e.what() << "\n";
    return 1;
  }
  if (r.cancelled) {
    std::cerr << "indentlab-sweep: interrupted after " << r.ran << " cases; continue with --resume\n";
    return 130;
  }
  if (r.complete) draw_map(spec, args.out, args.quiet);
  if (!args.quiet)
    std::cerr << "sweep: done: " << r.ran << " run, " << r.reused << " kept from before, " << r.not_ok
              << " failed or refused"
              << (r.complete ? "" : " (table incomplete: other array tasks still running)") << "\n";
  return r.not_ok > 0 ? 1 : 0;
}
