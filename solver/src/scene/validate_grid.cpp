/// @file validate_grid.cpp
/// Validation of the grid: spacing, size, Courant number, memory, step
/// count and the room the contact region needs (validation.hpp).

#include <unistd.h>

#include <iomanip>
#include <sstream>

#include "indentlab/error.hpp"
#include "indentlab/punch.hpp"
#include "sizes.hpp"
#include "text.hpp"
#include "validation.hpp"

namespace indentlab::scene_detail {

namespace {

constexpr double kMaxGridPoints = 2147483648.0 / 8.0; // 2^31 / 8
constexpr double kMaxSteps = 1e8;

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 0.0;
  return static_cast<double>(pages) * static_cast<double>(page);
}

} // namespace

void check_grid(const Scene& s) {
  check_range("grid.dx", s.grid.dx);
  for (const auto& [key, v] : {std::pair<const char*, double>{"grid.width", s.grid.width},
                               std::pair<const char*, double>{"grid.depth", s.grid.depth}}) {
    const double lo = 4.0 * s.grid.dx;
    if (!(v >= lo && v <= 1e4))
      throw InputError(key, std::string(key) + " = " + fmt(v) + ": allowed range [4 grid.dx = " + fmt(lo) +
                                ", 10000]");
  }
  const double limit = s.courant_limit();
  const double c = s.grid.courant;
  if (!(c > 0.0 && c <= limit * (1.0 + 1e-12))) {
    std::ostringstream os;
    os << "grid.courant = " << fmt(c) << ": allowed range (0, " << std::setprecision(6) << limit
       << "]: the stability bound "
       << (s.scheme.surface == SurfaceScheme::Sbp
               ? "of the sbp surface closure (at most (7), 1/sqrt(1 + kappa))"
               : "(7), 1/sqrt(1 + kappa),")
       << " for material.kappa = " << fmt(s.material.kappa);
    throw InputError("grid.courant", os.str());
  }
}

void check_memory(const Scene& s) {
  // Memory, before anything is allocated.
  const double nxd = points_along(s.grid.width, s.grid.dx);
  const double nyd = points_along(s.grid.depth, s.grid.dx);
  const double need = s.memory_bytes();
  const std::string grid =
      "grid of " + fmt_count(nxd) + " x " + fmt_count(nyd) + " points needs " + fmt_gib(need) + " GiB";
  if (nxd * nyd > kMaxGridPoints)
    throw InputError("grid.dx", grid + ", more than the " + fmt_count(kMaxGridPoints) +
                                    " grid points the solver supports; use a larger grid.dx "
                                    "or a smaller domain");
  const double phys = physical_memory_bytes();
  if (phys > 0.0 && need > 0.5 * phys)
    throw InputError("grid.dx", grid + ", more than half of this machine's " + fmt_gib(phys) +
                                    " GiB; use a larger grid.dx or a smaller domain");
}

void check_step_count(const Scene& s) {
  const double n = steps_double(s);
  if (n > kMaxSteps)
    throw InputError("time.t_end",
                     "time.t_end = " + fmt(s.time.t_end) + " needs " + fmt_count(n) +
                         " time steps of grid.courant * grid.dx = " + fmt(s.grid.courant * s.grid.dx) +
                         "; at most 100000000 are allowed; use a shorter "
                         "time.t_end or a larger grid.dx");
}

// The contact region must stay inside the computed domain (clear of the
// damping layer): the edge can grow up to the geometric X0(t_end). An
// impact's p(t) is not known in advance: the solver checks it as it goes
// (a RunError naming grid.width).
void check_contact_region(const Scene& s) {
  // Sliding: the contact region is carried to x_p(t_end) (U t_end, or the
  // integral of U(t) >= 0, the farthest it gets); the domain [-width, width]
  // must hold it there.
  const Punch punch(s);
  const double x0 = punch.max_geometric_edge(s.time.t_end) + punch.position(s.time.t_end);
  const double layer = s.boundary.far == FarBoundary::Absorbing ? s.boundary.layer_cells * s.grid.dx : 0.0;
  const double room = s.grid.width - layer - 4.0 * s.grid.dx;
  if (!(x0 <= room))
    throw InputError(
        "grid.width",
        "grid.width = " + fmt(s.grid.width) + ": the punch's contact region reaches x = " + fmt(x0) +
            " (where h(x - x_p(t)) = max p(t), t <= time.t_end); the domain must extend beyond it " +
            "by the damping layer and 4 cells, i.e. grid.width > " + fmt(x0 + layer + 4.0 * s.grid.dx));
}

} // namespace indentlab::scene_detail
