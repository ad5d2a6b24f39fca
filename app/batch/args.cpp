/// @file args.cpp
/// indentlab-batch's command line (args.hpp).

#include "args.hpp"

#include <cmath>
#include <cstdio>

#include "indentlab/error.hpp"

namespace indentlab::app::batch {

namespace {

constexpr const char* kUsage = R"(usage: indentlab-batch [SCENE.json | --preset NAME] [--set KEY=VALUE]...
                       [--output RUN.h5] [--summary PATH|-] [--accuracy A]
                       [--precision double|float] [--quiet]
                       [--receiver X,Y]...
                       [--frames DIR [--field NAME[,NAME...]] [--every N] [--size WxH]
                        [--backend osmesa|egl|auto] [--layout field|plots] [--view section|revolved]
                        [--follow auto|off|W] [--video FILE.mp4]]
       indentlab-batch --preset figN --paper-figure DIR [--set KEY=VALUE]... [--summary PATH|-]

Runs one IndentLab scene headless: the dynamic indentation of an elastic
half-space by a rigid punch (J. Aboudi 1977), dimensionless units (c1 = 1,
lengths in d, time in d/c1, stresses in lam + 2 mu).

%s  --set KEY=VALUE     change one scene key, dotted (repeatable), e.g.
                        --set punch.tan_theta=0.2 --set grid.dx=0.01
                        --set scheme.surface=paper --set time.t_end=2
  --accuracy A        relative target on the contact-edge speed (1e-4..0.1):
                        grid.dx, grid.width, grid.depth and boundary.far are
                        chosen by the rule of docs/sweeps.md (after --set),
                        and the precision: float where its measured extra
                        error on that grid is within a tenth of A, else
                        double (docs/reference/accuracy.md); printed before
                        the run and in the summary (precision_choice)
  --precision P       double or float: the arithmetic (scheme.precision),
                        which --accuracy then keeps
  --receiver X,Y      a receiver at (X, Y) (d, x >= 0, y into the solid),
                        repeatable; u and v (and output.receiver_fields) are
                        sampled there every step into /receivers/ of the run
                        file, with the predicted P, S, Rayleigh arrivals (also
                        in the summary); same as --set receivers=[[X,Y],...]
  --output RUN.h5     write the run (HDF5, with an XDMF sidecar for ParaView
                        when snapshots are asked for: --set output.snapshot_interval=0.1)
  --summary PATH|-    write the summary JSON object to PATH, or stdout with -
                        keys: contact_speed (alpha/c1, fitted over the second
                        half), contact_speed_reference ((19), (P) or alpha0, else
                        null), regime, edge, load, t_end, steps, nx, ny, dx, dt,
                        wall_seconds, cell_updates_per_second, and more
  --frames DIR        write PNG frames DIR/<field>_<step>.png (no X server
                        needed; offscreen through OSMesa or EGL); in r-z the
                        field named in (r, z): u_r, u_z, sigma_rr, sigma_zz,
                        sigma_rz for u, v, sigma_xx, sigma_yy, sigma_xy
  --field NAME[,...]  fields to draw (default sigma_yy): u, v, displacement,
                        speed, div, curl, sigma_xx, sigma_yy, sigma_xy, max_shear, sigma_tt
  --every N           a frame every N steps, and at the last step (default 10)
  --size WxH          frame size in pixels (default 1280x720)
  --backend NAME      osmesa, egl, or auto (default: the first that works)
  --layout NAME       field (default), or plots: sigma_yy(x,0,t), v(x,0,t) with
                        the punch face, and X(t) beside the field (r-z:
                        sigma_zz, u_z and a(t), with Hertz or Sneddon dashed)
  --view NAME         section (default): the (x, y) or (r, z) plane, mirrored;
                        revolved (geometry = axisymmetric only): the solid
                        revolved about the axis, a quarter cut away
  --follow auto|off|W a sliding punch: the frames show a window centred on it
                        that moves with it (auto, the default: as wide as
                        grid.width; W: W wide, in d); off: the whole width
  --video FILE.mp4    assemble a film of the frames with ffmpeg (one per field
                        when there are several: FILE_<field>.mp4)
  --paper-figure DIR  the paper's figure of --preset fig2 ... fig7 (fig5: the
                        adhesive and smooth runs): runs at the figure's
                        accuracy-first grid, then DIR/figN.png, .svg (laid out
                        like the paper: sigma_yy and v against x/d at c1 t/d =
                        0.5 and 1, analytic curves dashed, contact speed and
                        reference in the caption), DIR/figN.csv (x, one column
                        per curve and time) and the run files DIR/<preset>.h5;
                        --set changes every run (e.g. --set grid.dx=0.005)
  --print-scene       print the resolved scene JSON and exit
  --quiet             no progress line and no warnings on stderr
  --help              this text

Exit codes: 0 success; 1 failure during the run or of the machine around it
(disk full, directory gone, out of memory: one line on stderr, the file
written so far is kept, marked incomplete); 2 bad input (message on stderr);
130, 143, 129 interrupted by SIGINT (Ctrl-C), SIGTERM, SIGHUP (the current
step is finished and what was computed is written; a second signal stops at
once; while --video's ffmpeg runs, it is stopped and no film is left). Outputs go to PATH.partial and are renamed over a regular file or
nothing: --output refuses a directory, a symbolic link, a device or a FIFO;
--summary writes a device or FIFO (e.g. /dev/stdout) directly.
)";

/// "X,Y" as two finite numbers; InputError naming the option otherwise.
std::pair<double, double> parse_point(const std::string& text, const std::string& opt) {
  const auto comma = text.find(',');
  auto number = [&](const std::string& part, double& out) {
    std::size_t used = 0;
    try {
      out = std::stod(part, &used);
    } catch (const std::exception&) {
      return false;
    }
    while (used < part.size() && part[used] == ' ')
      ++used;
    return used == part.size() && std::isfinite(out);
  };
  double x = 0, y = 0;
  if (comma == std::string::npos || !number(text.substr(0, comma), x) || !number(text.substr(comma + 1), y))
    throw InputError(opt, "'" + text + "': expected X,Y (two numbers in d, e.g. 0.5,0.2)");
  return {x, y};
}

} // namespace

Args parse(int argc, char** argv) {
  Args a;
  const ArgReader args(argc, argv);
  auto value = [&](int& k, const std::string& opt) { return args.value(k, opt); };
  for (int k = 1; k < args.size(); ++k) {
    const std::string arg = args[k];
    if (arg == "--help" || arg == "-h")
      a.help = true;
    else if (take_scene_arg(args, k, a.scene))
      continue;
    else if (arg == "--receiver")
      a.receivers.push_back(parse_point(value(k, arg), arg));
    else if (arg == "--output" || arg == "-o")
      a.output = value(k, arg);
    else if (arg == "--summary")
      a.summary = value(k, arg);
    else if (arg == "--accuracy")
      a.accuracy = value(k, arg);
    else if (arg == "--precision")
      a.precision = value(k, arg);
    else if (arg == "--quiet" || arg == "-q")
      a.quiet = true;
    else if (arg == "--print-scene")
      a.print_scene = true;
    else if (arg == "--paper-figure")
      a.paper_figure = value(k, arg);
    else if (arg == "--frames" || arg == "--field" || arg == "--every" || arg == "--size" ||
             arg == "--backend" || arg == "--layout" || arg == "--view" || arg == "--video" ||
             arg == "--follow") {
      const std::string v = value(k, arg);
      if (arg != "--frames" && a.first_frame_option.empty()) a.first_frame_option = arg;
      (arg == "--frames"    ? a.frames
       : arg == "--field"   ? a.field
       : arg == "--every"   ? a.every
       : arg == "--size"    ? a.size
       : arg == "--backend" ? a.backend
       : arg == "--layout"  ? a.layout
       : arg == "--view"    ? a.view
       : arg == "--follow"  ? a.follow
                            : a.video) = v;
    } else
      unknown_option(arg);
  }
  check_scene_args(a.scene);
  if (a.frames.empty() && !a.first_frame_option.empty())
    throw InputError(a.first_frame_option, "only with --frames DIR");
  if (!a.paper_figure.empty() && !a.scene.scene_file.empty())
    throw InputError("--paper-figure", "draws a paper figure given by --preset, not a scene file");
  if (!a.paper_figure.empty() && (!a.frames.empty() || !a.output.empty() || a.print_scene))
    throw InputError("--paper-figure", std::string("cannot be combined with ") +
                                           (!a.frames.empty()   ? "--frames"
                                            : !a.output.empty() ? "--output"
                                                                : "--print-scene") +
                                           " (the run files go to the figure's directory)");
  return a;
}

void print_usage() {
  std::printf(kUsage, scene_options_help().c_str());
}

} // namespace indentlab::app::batch
