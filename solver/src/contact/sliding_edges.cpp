// The sliding punch's contact (docs/sliding.md): the punch's place on the
// whole width, both edges of its contact, and its part of the energy budget.

#include <algorithm>
#include <cmath>

#include "contact/edge.hpp"
#include "step/engine_base.hpp"

namespace indentlab {

// x_p(t) = U t; the profile h(|x_i - x_p|) of every node.
void Simulation::Impl::place_punch(double t) {
  x_punch = punch.position(t);
  for (int i = 0; i < nx; ++i)
    profile[i] = punch.profile(x_of(i) - x_punch);
}

// The contact run that holds the node in contact nearest the punch's axis,
// and each end's sub-grid edge from the gaps beyond it (contact::fit_edge,
// the gap ~ (distance from the edge)^q of either side; leftwards with the
// step -h). Without contact both edges sit at the axis and edge = -1.
void Simulation::Impl::update_sliding_edges() {
  const int axis = std::clamp(static_cast<int>(std::lround(x_punch / h)) - i_origin, 0, nx - 1);
  int c = -1;
  for (int d = 0; d < nx && c < 0; ++d) {
    if (axis - d >= 0 && in_contact[axis - d])
      c = axis - d;
    else if (axis + d < nx && in_contact[axis + d])
      c = axis + d;
    else if (axis - d < 0 && axis + d >= nx)
      break;
  }
  if (c < 0) {
    edge = edge_left = -1;
    edge_sub = edge_left_sub = x_punch;
    return;
  }
  int r = c, l = c;
  while (r + 1 < nx && in_contact[r + 1])
    ++r;
  while (l > 0 && in_contact[l - 1])
    --l;
  edge = r;
  edge_left = l;
  auto gap = [&](int i) { return surface.v[i] - face(i); };
  edge_sub = x_of(r);
  if (r + 3 < nx) {
    const double X = contact::fit_edge(x_of(r + 1), h, gap(r + 1), gap(r + 2), gap(r + 3));
    if (std::isfinite(X)) edge_sub = std::clamp(X, x_of(r), x_of(r + 1));
  }
  edge_left_sub = x_of(l);
  if (l - 3 >= 0) {
    const double X = contact::fit_edge(x_of(l - 1), -h, gap(l - 1), gap(l - 2), gap(l - 3));
    if (std::isfinite(X)) edge_left_sub = std::clamp(X, x_of(l - 1), x_of(l));
  }
}

// f_i^{n+1} - f_i^{n-1} = dp - (h(x_i - x_p^{n+1}) - h(x_i - x_p^{n-1})), the
// profile array holding level n+1 (called within the step n -> n+1).
double Simulation::Impl::sliding_face_change(int i, double dp) const {
  const double t_before = std::max(0, step - 1) * dt;
  return dp - (profile[i] - punch.profile(x_of(i) - punch.position(t_before)));
}

double Simulation::Impl::sliding_shift() const {
  return x_punch - punch.position(std::max(0, step - 1) * dt);
}

} // namespace indentlab
