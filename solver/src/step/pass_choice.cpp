/// @file pass_choice.cpp
/// The stepping path's choice (indentlab/pass_choice.hpp).

#include "indentlab/pass_choice.hpp"

#include <algorithm>

#include <unistd.h>

#include "grid/active_region.hpp"

namespace indentlab {

namespace {

long machine_l2_bytes() {
  static const long bytes = [] {
    long b = 0;
#ifdef _SC_LEVEL2_CACHE_SIZE
    b = sysconf(_SC_LEVEL2_CACHE_SIZE);
#endif
    return b > 0 ? b : 256L * 1024;
  }();
  return bytes;
}

} // namespace

int cache_steps_per_pass(const PassInputs& in) {
  const long l2 = in.l2_bytes > 0 ? in.l2_bytes : machine_l2_bytes();
  const double share = static_cast<double>(in.columns) / std::max(1, in.threads);
  const double widest_tile = kTileRowBytes / (4.0 * static_cast<double>(in.real_bytes));
  const double cols = std::clamp(share, 1.0, widest_tile);
  const double row_bytes = 4.0 * static_cast<double>(in.real_bytes) * cols;
  const int T = static_cast<int>((0.5 * static_cast<double>(l2) / row_bytes - 1.0) / 2.0);
  return std::clamp(T, 1, 16);
}

int choose_steps_per_pass(const PassInputs& in) {
  if (!in.blockable || in.requested == 1) return 1;
  if (in.requested > 1) return in.requested;
  return cache_steps_per_pass(in);
}

bool path_measured(const PassInputs& in, int T) {
  return in.blockable && in.requested == 0 && T > 1 && !in.cores_shared;
}

int min_tile_columns(int T) {
  return std::max(32, 2 * T);
}

TileCuts cut_tiles(int active_columns, int tiles, int T, std::size_t real_bytes) {
  const int line = static_cast<int>(64 / std::max<std::size_t>(1, real_bytes));
  TileCuts cuts;
  cuts.edge.resize(static_cast<size_t>(tiles) + 1);
  const int shift = line * ((T - 1) / 2);
  cuts.lean = line;
  for (int m = 0; m <= tiles; ++m) {
    const long even = static_cast<long>(active_columns) * m / tiles;
    const long e = m == 0 ? 0 : m == tiles ? active_columns : std::max(0L, even - shift) / line * line;
    cuts.edge[static_cast<size_t>(m)] = static_cast<int>(e);
  }
  bool wide = true;
  for (int m = 0; m + 1 < tiles; ++m)
    wide = wide && cuts.edge[static_cast<size_t>(m) + 1] - cuts.edge[static_cast<size_t>(m)] >= line + 1;
  wide = wide &&
         cuts.edge[static_cast<size_t>(tiles)] - cuts.edge[static_cast<size_t>(tiles) - 1] >= line * (T - 1);
  if (wide || line == 1) return cuts;
  cuts.lean = 1;
  for (int m = 0; m <= tiles; ++m)
    cuts.edge[static_cast<size_t>(m)] = static_cast<int>(static_cast<long>(active_columns) * m / tiles);
  return cuts;
}

int pass_threads(const PassInputs& in, int T) {
  const double cells = static_cast<double>(in.active_columns) * in.active_rows;
  const bool threaded = in.threads > 1 && cells >= grid::kParallelCells &&
                        in.active_columns >= in.threads * min_tile_columns(T);
  return threaded ? in.threads : 1;
}

int pass_tiles(const PassInputs& in, int T, int nt) {
  nt = std::max(1, nt);
  const int widest = std::max(1, in.active_columns / min_tile_columns(T)); // tiles at the narrowest
  if (widest < nt) return nt;
  long columns = in.requested_tile_columns;
  if (columns <= 0) {
    const long l2 = in.l2_bytes > 0 ? in.l2_bytes : machine_l2_bytes();
    const double row_bytes = 4.0 * static_cast<double>(in.real_bytes);
    columns = static_cast<long>(0.5 * static_cast<double>(l2) / (row_bytes * (2.0 * T + 1.0)));
  }
  const long wanted = (in.active_columns + std::max(1L, columns) - 1) / std::max(1L, columns);
  const long tiles = std::min<long>(std::max<long>(wanted, nt), widest);
  return static_cast<int>(std::max<long>(nt, tiles / nt * nt));
}

} // namespace indentlab
