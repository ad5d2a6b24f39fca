#pragma once
/// @file paper_figure.hpp
/// The paper's figures regenerated (indentlab-batch --preset figN
/// --paper-figure DIR, and File > Paper figure... in the GUI): the figure's
/// run(s) at an accuracy-first grid, then, laid out like the paper,
/// (a) sigma_yy(x, 0, t) and (b) v(x, 0, t) against x/d at c1 t/d = 0.5 and 1,
/// the analytic curves dashed where they exist ((18) with alpha from (19) for
/// Fig. 2 and the smooth run of Fig. 5, (P) for Fig. 7, the exact supersonic
/// surface for Fig. 4), the contact speed found and its reference in the
/// caption, and a footnote where the paper's printed value differs from the
/// checked one (docs/method.md section 4.6).
///
/// Files written in DIR (created):
///   - <name>.png, <name>.svg: the figure (chart.hpp);
///   - <name>.csv: x (d, the grid nodes x_i >= 0), then one column per curve
///     and time: "sigma_yy[_<run>]_t<time>", "v[_<run>]_t<time>" from the runs,
///     then the references "sigma_yy_ref18_t<time>", "sigma_yy_refP_t<time>",
///     "v_ref_t<time>" on the same nodes (empty where a reference is not
///     defined, e.g. (18) at x = 0); sigma_yy in lam + 2 mu, v in d;
///   - <preset>.h5: the run file of each run (surface histories every step,
///     no field snapshots unless asked for with a set).
///
/// Times: the runs end at t = 1 + dt so that both times are step times of the
/// surface displacement and of the default closure's contact stress (which
/// refers to t - dt, docs/method.md section 4.4). When a grid set by the user
/// makes 0.5 or 1 fall between steps, the curves are interpolated linearly in
/// time between the two steps around it, and the caption says so.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "indentlab/runner.hpp"
#include "indentlab/simulation.hpp"

namespace indentlab::ui {

/// The size of the figure's PNG in pixels.
constexpr int kPaperFigureWidth = 1200, kPaperFigureHeight = 620;

/// The figures that can be made: "fig2" ... "fig7".
const std::vector<std::string>& paper_figure_names();

/// Grid spacing h (in d) a figure runs at by default: the coarsest of d/50,
/// d/100, d/200, ... whose contact speed is within about 0.1 % of the
/// figure's reference (measured; see docs/paper_figures.md). Throws
/// InputError("preset", ...) for a name that is not a paper figure.
double paper_figure_grid(const std::string& name);

struct PaperFigureOptions {
  std::string dir;               ///< output directory (created if missing)
  std::vector<std::string> sets; ///< "key=value" scene changes applied to every run after the figure's grid
  bool png = true;               ///< draw the PNG (needs an offscreen renderer in the executable)
  std::string backend = "auto";  ///< offscreen backend for the PNG: osmesa, egl, auto
  const std::atomic<bool>* cancel = nullptr; ///< checked once per step; a cancelled figure throws RunError
  /// Called after every step of every run, with the run's preset name.
  std::function<void(const std::string& preset, const Simulation&)> progress;
};

/// One run of a figure.
struct PaperFigureRun {
  std::string preset;        ///< "fig5_smooth"
  std::string label;         ///< "smooth", "adhesive" (figures with more than one run), else ""
  RunSummary summary;        ///< as indentlab-batch --summary
  std::string run_file;      ///< DIR/<preset>.h5
  bool interpolated = false; ///< some curve was interpolated in time between two steps
  double window_error =
      -1; ///< max |sigma - ref| / max |ref| on [0.25 X, 0.75 X] at t = 1 (-1: no reference curve)
};

struct PaperFigureResult {
  std::string name;          ///< "fig2"
  std::string png, svg, csv; ///< paths written ("" for no PNG)
  std::vector<PaperFigureRun> runs;
  std::string caption; ///< the caption under the figure
  std::vector<std::string> footnotes;
  std::vector<std::string> warnings; ///< scene validation warnings of the runs
};

/// The scenes of a figure's runs as make_paper_figure runs them (the
/// figure's grid, then `sets`; not validated), one after the other: what
/// indentlab-batch estimates the address space of a figure from. Throws
/// InputError as make_paper_figure does for a name or a set.
std::vector<Scene> paper_figure_scenes(const std::string& name, const std::vector<std::string>& sets);

/// Make one figure. Throws InputError (unknown name, bad set, invalid scene),
/// IoError (DIR or a file cannot be written), RunError (divergence, cancel),
/// RenderError (PNG asked for, no offscreen backend).
PaperFigureResult make_paper_figure(const std::string& name, const PaperFigureOptions& options);

} // namespace indentlab::ui
