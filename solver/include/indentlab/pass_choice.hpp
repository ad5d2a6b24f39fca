#pragma once
/// @file pass_choice.hpp
/// The one choice of stepping path: one step per sweep over the grid, or
/// temporal blocking (several steps per pass, step/blocked.hpp), and the
/// steps per pass. Every caller of Simulation::advance (run_scene, hence
/// indentlab-batch and sweep cases, and the Python module) takes it through
/// Simulation::time_block(). The model and the measurements behind it:
/// docs/engineering/performance.md, "Which path".

#include <cstddef>
#include <vector>

namespace indentlab {

/// What the choice depends on.
struct PassInputs {
  /// The run can be blocked at all (SBP closure, no impact).
  bool blockable = true;
  /// Steps per pass asked for (Simulation::set_time_block): 0 chooses, 1 is
  /// step by step, T > 1 forces T.
  int requested = 0;
  /// Columns per tile asked for (tests, benchmarks): 0 chooses; the pass
  /// keeps each tile at least min_tile_columns wide.
  int requested_tile_columns = 0;
  int columns = 0;        ///< grid columns (nodes along x)
  int active_columns = 0; ///< columns of the active region now
  int active_rows = 0;    ///< rows of the active region now
  int threads = 1;
  std::size_t real_bytes = 8; ///< bytes of one field value (4 float, 8 double)
  long l2_bytes = 0;          ///< L2 cache of one core, bytes; 0: this machine's (256 KiB if unknown)
  /// Nodes are sampled inside the pass (Simulation::set_probes): one tile a
  /// thread, the team meeting at a barrier where they are sampled.
  bool probes = false;
  /// Other work shares the cores while the solver runs (the GUI's thread and
  /// a software renderer's threads): step by step's team barrier once a step
  /// then waits on them, while the tiled pass has none. The path is not
  /// measured (path_measured) but blocked: in bench_gui at d/400 (801 x 801, 2 threads, quiet
  /// machine) the GUI's solver ran at 80 % of indentlab-batch blocked against
  /// 69 % step by step (medians of 3).
  bool cores_shared = false;
};

/// One row of a tile's four arrays (u, v at two levels) holds at most this
/// many bytes: 512 columns in double, 1024 in float. Wider grids are cut
/// into more tiles than threads, so that T does not shrink with the width
/// (4000 x 2000, two threads, 1 MiB L2: T = 15 over tiles of 500 columns ran
/// 1.3 times the rate of T = 7 over tiles of 1000; docs/engineering/performance.md).
constexpr double kTileRowBytes = 16.0 * 1024;

/// Steps per pass from the L2 model: 2T + 1 rows of the four arrays over one
/// tile (one thread's share of the columns, at most kTileRowBytes a row)
/// fill half of the L2 cache, T in [1, 16].
int cache_steps_per_pass(const PassInputs& in);

/// Steps per pass of Simulation::advance: 1 (step by step) when the run
/// cannot be blocked or 1 is asked for; T when T > 1 is asked for; else
/// cache_steps_per_pass. Where path_measured, the run then measures this
/// pass against step by step and takes the faster (indentlab/path_selector.hpp).
int choose_steps_per_pass(const PassInputs& in);

/// Whether a run measures its blocked pass of T steps against step by step
/// while it goes (indentlab/path_selector.hpp) rather than taking the pass:
/// whenever it could take either, unless T was asked for or the cores are
/// shared (the GUI's worker: blocked, its figures at cores_shared). On two
/// threads the cost of the tiles' edges between the cores decides, and it
/// moves with the machine; on one thread the pass wins by 1.4-2 times on
/// large grids in double but gains nothing on small ones (300 x 300 and
/// 500 x 250, float: 0.93 and 0.955 of step by step's rate; double: 1.0;
/// docs/engineering/performance.md, "Which path").
bool path_measured(const PassInputs& in, int T);

/// The narrowest tile of a pass of T steps, in columns: max(32, 2T). A tile's
/// edges lean at least one column a level (step/blocked.hpp), so the last one
/// loses T - 1 columns or more over the pass and must stay at least 2 wide.
int min_tile_columns(int T);

/// The column tiles of one pass (step/blocked.hpp): tile m holds columns
/// [edge[m] + lean (k - 1), edge[m + 1] + lean (k - 1)) of level k = 1..T,
/// the first from column 0 and the last to the level's active width.
struct TileCuts {
  std::vector<int> edge; ///< tiles + 1 left edges at level 1: edge[0] = 0, edge[tiles] = active width
  int lean = 1;          ///< columns the edges move right per level
};

/// The tiles of a pass of T levels over the active_columns of level 1.
/// Where they are wide enough, the edges lean a cache line a level
/// (line = 64 / real_bytes columns) and lie on cache lines: two threads then
/// never write into one line, and each line of a tile's edge passes from one
/// core to the other once a pass (tiles meeting mid-line made the two cores
/// trade it every level: 1000 x 500 on two threads, quiet machine, 1.53-1.58e9
/// cell updates/s against 1.71-1.79e9 in double, 2.37-2.62e9 against
/// 2.67-3.02e9 in float; docs/engineering/performance.md). The inner edges
/// sit line * ((T - 1) / 2) columns left of an even cut, so that the first tile,
/// which gains lean columns a level, and the last, which loses them, are as wide
/// as the others on average. Every tile but the last is then at least line + 1
/// columns wide at every level (a level reads that far into its right
/// neighbour) and the last at least line (T - 1) at level 1; where that cannot
/// be had, the edges are cut evenly and lean one column a level.
TileCuts cut_tiles(int active_columns, int tiles, int T, std::size_t real_bytes);

/// Threads of a blocked pass of T steps: in.threads when the pass is large
/// enough to pay (at least 1e5 active cells) and each thread gets at least
/// min_tile_columns(T) columns of in.active_columns; else 1.
int pass_threads(const PassInputs& in, int T);

/// Column tiles of a blocked pass of T steps on nt threads, a multiple of nt:
/// as many as the requested tile width gives, or where none is asked for,
/// enough that the 2T + 1 rows of a tile's four arrays fit in half of the L2
/// cache; never narrower than min_tile_columns(T), at least nt.
int pass_tiles(const PassInputs& in, int T, int nt);

} // namespace indentlab
