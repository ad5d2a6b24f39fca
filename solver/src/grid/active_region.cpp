// The active region (work only where waves can have
// reached): the columns and rows a step updates.

#include "grid/active_region.hpp"

#include <algorithm>
#include <cmath>

#include "step/engine_base.hpp"

namespace indentlab {

void Simulation::Impl::grow_active_region(double t, double p_next) {
  if (!scene.scheme.active_region) {
    ia = nx;
    ja = ny;
    return;
  }
  // Sliding (docs/sliding.md): every column, the rows the waves have reached.
  if (sliding) {
    ia = nx;
    ja = std::min(ny, static_cast<int>(std::ceil((t + dt) / h)) + grid::kActiveMargin);
    return;
  }
  // Disturbances start where the punch touches (x <= X0(t)) and travel at c1 = 1.
  front = std::max(front + dt, punch.edge_at(p_next));
  ia = std::min(nx, static_cast<int>(std::ceil(front / h)) + grid::kActiveMargin);
  ja = std::min(ny, static_cast<int>(std::ceil((t + dt) / h)) + grid::kActiveMargin);
}

} // namespace indentlab
