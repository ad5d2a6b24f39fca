// The contact bar of a friction run, coloured by node state (contact_bar.hpp).

#include "indentlab/ui/contact_bar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "indentlab/geometry_words.hpp"
#include "indentlab/ui/field_style.hpp"

namespace indentlab::ui {

namespace {

/// The face's Y = -f at x, linear between nodes (|x| on the half domain).
double face_y(const Frame& f, double x) {
  const int nx = f.nx;
  const double q =
      f.whole_width() ? std::clamp((x - f.x0) / f.h, 0.0, nx - 1.0) : std::min(std::fabs(x) / f.h, nx - 1.0);
  const int a = std::min(nx - 1, static_cast<int>(q));
  const int b = std::min(nx - 1, a + 1);
  const double w = q - a;
  return -((1 - w) * f.face[static_cast<size_t>(a)] + w * f.face[static_cast<size_t>(b)]);
}

struct Run {
  NodeContact state;
  double a, b; // its x extent
};

/// The runs of neighbouring contact nodes in one state, left to right, each
/// over its nodes' cells; node k of the row drawn is at x0 + k h with state
/// state_at(k).
template <typename StateAt> std::vector<Run> runs(int k0, int k1, double x0, double h, StateAt state_at) {
  std::vector<Run> out;
  for (int k = k0; k <= k1; ++k) {
    const NodeContact s = state_at(k);
    if (s == NodeContact::Free) continue;
    const double a = x0 + (k - 0.5) * h, b = x0 + (k + 0.5) * h;
    if (!out.empty() && out.back().state == s && out.back().b >= a - 1e-9 * h)
      out.back().b = b;
    else
      out.push_back({s, a, b});
  }
  return out;
}

/// The face under [a, b]: its ends and the nodes x0 + k h strictly between.
std::vector<std::array<double, 2>> face_line(const Frame& f, double a, double b, double x0) {
  std::vector<std::array<double, 2>> line{{a, face_y(f, a)}};
  for (int k = static_cast<int>(std::floor((a - x0) / f.h)) + 1; x0 + k * f.h < b; ++k)
    if (const double x = x0 + k * f.h; x > a) line.push_back({x, face_y(f, x)});
  line.push_back({b, face_y(f, b)});
  return line;
}

} // namespace

bool has_contact_states(const Frame& f) {
  return f.nx > 0 && f.contact_state.size() == static_cast<size_t>(f.nx) &&
         f.face.size() == static_cast<size_t>(f.nx) && f.h > 0;
}

std::vector<ContactBarPiece> contact_bar_pieces(const Frame& f, bool mirror) {
  std::vector<ContactBarPiece> out;
  if (!has_contact_states(f)) return out;
  const double X = shown_edge(f);
  if (X < 0) return out;
  const bool whole = f.whole_width();
  mirror = mirror && !whole;
  const double h = f.h, x0 = whole ? f.x0 : 0.0;
  const double lo = whole ? f.contact_left : mirror ? -X : 0.0, hi = whole ? f.contact_right : X;
  const int k0 = mirror ? -(f.nx - 1) : 0;
  std::vector<Run> r =
      runs(k0, f.nx - 1, x0, h, [&](int k) { return f.contact_state[static_cast<size_t>(std::abs(k))]; });
  if (r.empty()) return out;
  if (hi - lo < h) { // a point contact: one cell about its centre
    const double c = mirror ? 0.0 : 0.5 * (lo + hi);
    r = {{r[r.size() / 2].state, c - 0.5 * h, c + 0.5 * h}};
  } else {
    r.front().a = std::min(r.front().a, lo);
    r.back().b = std::max(r.back().b, hi);
  }
  if (!mirror && !whole) r.front().a = std::max(r.front().a, 0.0); // the half x >= 0 alone
  for (const Run& q : r)
    out.push_back({q.state, face_line(f, q.a, q.b, x0)});
  return out;
}

std::array<double, 3> contact_state_colour(NodeContact state) {
  if (state == NodeContact::Stick) return {0x56 / 255.0, 0xB4 / 255.0, 0xE9 / 255.0};
  if (state == NodeContact::Slip) return {0xF0 / 255.0, 0xE4 / 255.0, 0x42 / 255.0};
  return {0.72, 0.74, 0.78}; // out of contact: the surface line's grey
}

const char* contact_state_name(NodeContact state) {
  switch (state) {
  case NodeContact::Stick: return "stick";
  case NodeContact::Slip: return "slip";
  case NodeContact::Free: break;
  }
  return "out of contact";
}

std::array<double, 2> stick_run(const Frame& f) {
  const double nan = std::nan("");
  if (!has_contact_states(f)) return {nan, nan};
  int best = -1, best_len = 0;
  for (int i = 0; i < f.nx;) {
    int j = i;
    while (j < f.nx && f.contact_state[static_cast<size_t>(j)] == NodeContact::Stick)
      ++j;
    if (j - i > best_len) {
      best = i;
      best_len = j - i;
    }
    i = j > i ? j : i + 1;
  }
  if (best < 0) return {nan, nan};
  return {f.x0 + best * f.h, f.x0 + (best + best_len - 1) * f.h};
}

std::string stick_zone_text(const Frame& f) {
  if (!has_contact_states(f)) return {};
  const bool slipping =
      std::find(f.contact_state.begin(), f.contact_state.end(), NodeContact::Slip) != f.contact_state.end();
  const GeometryWords& w = geometry_words(f.geometry);
  char text[160];
  const double X = shown_edge(f);
  if (f.stick_edge >= 0 && !f.whole_width() && X > 0)
    std::snprintf(text, sizeof text, "stick zone |%s| <= %.3f d (%.2f of %s)", w.lateral, f.stick_edge,
                  f.stick_edge / X, w.edge);
  else if (const auto run = stick_run(f); f.whole_width() && std::isfinite(run[0]))
    std::snprintf(text, sizeof text, "stick zone %s = %.3f to %.3f d", w.lateral, run[0], run[1]);
  else if (slipping)
    std::snprintf(text, sizeof text, "full slip");
  else
    return {};
  return text;
}

} // namespace indentlab::ui
