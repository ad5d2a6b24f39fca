// The run events of a growing history (live_events.hpp): fed in packets of
// every size, the trackers give bit for bit what the whole-history
// computation gives for each prefix; the oracle here is that computation as
// it was written before the trackers existed (a window sum per sample, the
// first crossing per level), kept in this file. And against analytic edges:
// a wedge pressed at a constant, an increasing and a decreasing speed, whose
// contact edge X = p / tan(theta) has the known speed p' / tan(theta).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "indentlab/analytic.hpp"
#include "indentlab/events.hpp"
#include "indentlab/live_events.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"
#include "support/stepped_run.hpp"

using namespace indentlab;

namespace {

using indentlab::testing::step_through;
using indentlab::testing::SteppedRun;

using Series = std::vector<double>;

/// The whole-history smoothed speed, written out as a loop over samples.
SmoothedSpeed oracle_speed(const Series& t, const Series& X, double w = kEdgeSpeedWindow) {
  const std::size_t n = std::min(t.size(), X.size());
  SmoothedSpeed out;
  if (n < 2) return out;
  const double t_last = t[n - 1];
  std::size_t lo = 0, hi = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (t[k] + w > t_last * (1 + 1e-12)) break;
    while (lo < n && t[lo] < t[k] - w)
      ++lo;
    while (hi < n && t[hi] <= t[k] + w)
      ++hi;
    double m = 0, mt = 0, mx = 0;
    for (std::size_t j = lo; j < hi; ++j) {
      m += 1;
      mt += t[j];
      mx += X[j];
    }
    if (m < 2) continue;
    mt /= m;
    mx /= m;
    double stt = 0, stx = 0;
    for (std::size_t j = lo; j < hi; ++j) {
      stt += (t[j] - mt) * (t[j] - mt);
      stx += (t[j] - mt) * (X[j] - mx);
    }
    if (stt > 0) {
      out.t.push_back(mt);
      out.speed.push_back(stx / stt);
    }
  }
  return out;
}

/// The whole-history crossings: first up through cR, c2, c1, then first down.
std::vector<Event> oracle_events(const Series& t, const Series& X, double kappa) {
  const SmoothedSpeed sm = oracle_speed(t, X);
  const Series& s = sm.speed;
  struct Level {
    EventKind kind;
    double c;
    const char* label;
  };
  const Level up[] = {{EventKind::EdgeCrossesRayleigh, analytic::rayleigh_speed(kappa), "edge > cR"},
                      {EventKind::EdgeCrossesShear, std::sqrt(kappa), "edge > c2"},
                      {EventKind::EdgeCrossesDilatational, 1.0, "edge > c1"}};
  const Level down[] = {{EventKind::EdgeSlowsBelowRayleigh, analytic::rayleigh_speed(kappa), "edge < cR"},
                        {EventKind::EdgeSlowsBelowShear, std::sqrt(kappa), "edge < c2"},
                        {EventKind::EdgeSlowsBelowDilatational, 1.0, "edge < c1"}};
  std::vector<Event> events;
  auto at = [&](std::size_t k, double c) {
    const double f = (c - s[k - 1]) / (s[k] - s[k - 1]);
    return sm.t[k - 1] + f * (sm.t[k] - sm.t[k - 1]);
  };
  for (const Level& L : up)
    for (std::size_t k = 1; k < s.size(); ++k)
      if (s[k - 1] < L.c && s[k] >= L.c) {
        events.push_back({L.kind, at(k, L.c), L.label});
        break;
      }
  for (const Level& L : down)
    for (std::size_t k = 1; k < s.size(); ++k)
      if (s[k - 1] >= L.c && s[k] < L.c) {
        events.push_back({L.kind, at(k, L.c), L.label});
        break;
      }
  return events;
}

void expect_same_events(const std::vector<Event>& got, const std::vector<Event>& want, std::size_t n) {
  ASSERT_EQ(got.size(), want.size()) << "after " << n << " samples";
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].kind, want[i].kind) << "after " << n << " samples";
    EXPECT_EQ(got[i].t, want[i].t) << "after " << n << " samples"; // bit for bit
    EXPECT_EQ(got[i].label, want[i].label);
  }
}

/// Packet sizes: all 1, all `size`, or pseudo-random in [1, size] (a fixed LCG).
std::vector<std::size_t> packets(std::size_t n, std::size_t size, bool random) {
  std::vector<std::size_t> out;
  std::uint64_t state = 12345;
  for (std::size_t done = 0; done < n;) {
    std::size_t p = size;
    if (random) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      p = 1 + static_cast<std::size_t>((state >> 33) % size);
    }
    p = std::min(p, n - done);
    out.push_back(p);
    done += p;
  }
  return out;
}

/// Feeds (t, X) in the given packets to a tracker and to the oracle, and
/// compares after every packet.
void check_splitting(const Series& t, const Series& X, double kappa, const std::vector<std::size_t>& sizes) {
  SmoothedEdgeSpeed smoothed;
  EdgeSpeedEvents events(kappa);
  Series tp, Xp;
  tp.reserve(t.size());
  Xp.reserve(X.size());
  for (const std::size_t p : sizes) {
    const std::size_t n = tp.size();
    tp.insert(tp.end(), t.begin() + static_cast<long>(n), t.begin() + static_cast<long>(n + p));
    Xp.insert(Xp.end(), X.begin() + static_cast<long>(n), X.begin() + static_cast<long>(n + p));
    EXPECT_TRUE(smoothed.update(tp, Xp));
    events.update(tp, Xp);
    const SmoothedSpeed want = oracle_speed(tp, Xp);
    ASSERT_EQ(smoothed.speed().t, want.t) << "after " << tp.size() << " samples";
    ASSERT_EQ(smoothed.speed().speed, want.speed) << "after " << tp.size() << " samples";
    EXPECT_LE(smoothed.final_samples(), want.t.size());
    expect_same_events(events.events(), oracle_events(tp, Xp, kappa), tp.size());
  }
}

void check_all_splittings(const Series& t, const Series& X, double kappa) {
  const std::size_t n = t.size();
  check_splitting(t, X, kappa, packets(std::min<std::size_t>(n, 400), 1, false));
  check_splitting(t, X, kappa, packets(n, 7, false));
  check_splitting(t, X, kappa, packets(n, 60, true));
  check_splitting(t, X, kappa, packets(n, 3, true));
  check_splitting(t, X, kappa, {n});
}

/// A wedge's contact edge X = p(t) / tan(theta), t = k dt for k = 1..steps.
void wedge_edge(const std::function<double(double)>& p, double tan_theta, double dt, int steps, Series& t,
                Series& X) {
  for (int k = 1; k <= steps; ++k) {
    t.push_back(k * dt);
    X.push_back(p(t.back()) / tan_theta);
  }
}

/// The scene on one thread, without snapshots, stepped one step at a time.
SteppedRun step_through_alone(Scene s) {
  s.scheme.threads = 1;
  s.output.snapshot_interval = 0;
  return step_through(s);
}

} // namespace

TEST(LiveEvents, WedgeAtConstantSpeedHasItsSpeedEverywhereAndNoCrossing) {
  // X = V t / tan(theta): the least-squares slope of a line is its slope.
  const double kappa = 0.3, V = 0.2, tan_theta = 0.4; // alpha = 0.5 c1, between c2 and c1
  Series t, X;
  wedge_edge([&](double s) { return V * s; }, tan_theta, 0.001, 1000, t, X);
  SmoothedEdgeSpeed smoothed;
  EdgeSpeedEvents events(kappa);
  for (std::size_t n = 50; n <= t.size(); n += 50) {
    const Series tp(t.begin(), t.begin() + static_cast<long>(n)),
        Xp(X.begin(), X.begin() + static_cast<long>(n));
    smoothed.update(tp, Xp);
    events.update(tp, Xp);
  }
  ASSERT_FALSE(smoothed.speed().speed.empty());
  for (const double s : smoothed.speed().speed)
    EXPECT_NEAR(s, V / tan_theta, 1e-9);
  EXPECT_TRUE(events.events().empty());
}

TEST(LiveEvents, AcceleratedWedgeCrossesEachSpeedWhenItsEdgeDoes) {
  // p = a t^2 / 2: the edge's speed a t / tan(theta) reaches c at
  // t = c tan(theta) / a. On uniform samples a window is symmetric about its
  // mean time, where the slope of a quadratic is its derivative, and the
  // speed between samples is linear: the crossings are exact to rounding.
  const double kappa = 0.3, a = 1.0, tan_theta = 0.5;
  Series t, X;
  wedge_edge([&](double s) { return 0.5 * a * s * s; }, tan_theta, 0.001, 800, t, X);
  LiveRunEvents live;
  Scene scene = scene_from_preset("fig2");
  scene.material.kappa = kappa;
  live.reset(scene);
  std::vector<Event> ev;
  for (const std::size_t n : {100u, 250u, 251u, 600u, 800u}) {
    const Series tp(t.begin(), t.begin() + n), Xp(X.begin(), X.begin() + n);
    ev = live.update(tp, Xp);
  }
  ASSERT_EQ(ev.size(), 3u);
  const double want[] = {analytic::rayleigh_speed(kappa), std::sqrt(kappa), 1.0};
  const EventKind kinds[] = {EventKind::EdgeCrossesRayleigh, EventKind::EdgeCrossesShear,
                             EventKind::EdgeCrossesDilatational};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(ev[i].kind, kinds[i]);
    EXPECT_NEAR(ev[i].t, want[i] * tan_theta / a, 1e-9);
  }
}

TEST(LiveEvents, DeceleratedWedgeSlowsBelowEachSpeedWhenItsEdgeDoes) {
  // p = V0 t - g t^2 / 2: the edge slows as (V0 - g t) / tan(theta), below c
  // at t = (V0 - c tan(theta)) / g; it starts above c1, so no upward crossing.
  const double kappa = 0.25, V0 = 1.5, g = 1.5, tan_theta = 1.0;
  Series t, X;
  wedge_edge([&](double s) { return V0 * s - 0.5 * g * s * s; }, tan_theta, 0.0005, 1600, t, X);
  EdgeSpeedEvents events(kappa);
  std::size_t n = 0;
  for (const std::size_t size : packets(t.size(), 40, true)) {
    n += size;
    events.update(Series(t.begin(), t.begin() + static_cast<long>(n)),
                  Series(X.begin(), X.begin() + static_cast<long>(n)));
  }
  const auto ev = events.events();
  ASSERT_EQ(ev.size(), 3u);
  const double c[] = {analytic::rayleigh_speed(kappa), std::sqrt(kappa), 1.0};
  const EventKind kinds[] = {EventKind::EdgeSlowsBelowRayleigh, EventKind::EdgeSlowsBelowShear,
                             EventKind::EdgeSlowsBelowDilatational};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(ev[i].kind, kinds[i]);
    EXPECT_NEAR(ev[i].t, (V0 - c[i] * tan_theta) / g, 1e-9);
  }
}

TEST(LiveEvents, EveryPacketSplittingGivesTheWholeHistorysAnswer) {
  const double kappa = 0.3;
  {
    SCOPED_TRACE("accelerated wedge");
    Series t, X;
    wedge_edge([](double s) { return 0.5 * s * s; }, 0.5, 0.001, 1200, t, X);
    check_all_splittings(t, X, kappa);
  }
  {
    SCOPED_TRACE("noisy edge, crossing each level many times");
    Series t, X;
    std::uint64_t state = 99;
    double x = 0;
    for (int k = 1; k <= 1500; ++k) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      const double noise = static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5;
      const double ts = k * 0.001;
      x += 0.001 * (0.75 + 0.4 * std::sin(40 * ts)) + 0.002 * noise;
      t.push_back(ts);
      X.push_back(x);
    }
    check_all_splittings(t, X, kappa);
  }
  {
    // Times 1e-13 apart in pairs: a window that ends within 1e-12 of the
    // newest sample takes in the next one too (the only way a sample's
    // window can still grow once the sample is reported).
    SCOPED_TRACE("samples in pairs 1e-13 apart");
    Series t, X;
    for (int k = 1; k <= 600; ++k)
      for (const double offset : {0.0, 1e-13}) {
        t.push_back(k * 0.002 + offset);
        X.push_back(0.4 * t.back() * t.back() + (offset > 0 ? 1e-4 : 0.0));
      }
    check_all_splittings(t, X, kappa);
  }
  {
    SCOPED_TRACE("fig6 (d/50), the solver's sub-grid edge");
    Scene s = scene_from_preset("fig6");
    s.grid.dx = 0.02;
    const SteppedRun r = step_through_alone(s);
    check_all_splittings(r.t, r.X, s.material.kappa);
  }
}

TEST(LiveEvents, LiveRunEventsEqualRunEventsForAnImpact) {
  // The cylinder impact (d/50): edge crossings downward, and the contact's
  // course from the punch's history, after every packet.
  Scene s = scene_from_preset("impact_cylinder");
  s.grid.dx = 0.02;
  const SteppedRun r = step_through_alone(s);
  LiveRunEvents live;
  live.reset(s);
  SteppedRun part;
  std::size_t n = 0;
  std::size_t reported = 0;
  for (const std::size_t size : packets(r.t.size(), 25, true)) {
    auto grow = [&](Series& to, const Series& from) {
      to.insert(to.end(), from.begin() + static_cast<long>(n), from.begin() + static_cast<long>(n + size));
    };
    grow(part.t, r.t);
    grow(part.X, r.X);
    grow(part.punch.t, r.punch.t);
    grow(part.punch.p, r.punch.p);
    grow(part.punch.t_P, r.punch.t_P);
    grow(part.punch.P, r.punch.P);
    n += size;
    const auto got = live.update(part.t, part.X, &part.punch);
    expect_same_events(got, run_events(s, part.t, part.X, &part.punch), n);
    reported = got.size();
  }
  EXPECT_GE(reported, 4u); // contact, crossings down, max approach, max force, separation
}

TEST(LiveEvents, AHistoryThatDoesNotExtendTheLastStartsOver) {
  const double kappa = 0.3;
  Series t, X, X2;
  wedge_edge([](double s) { return 0.5 * s * s; }, 0.5, 0.001, 900, t, X);
  for (const double s : t)
    X2.push_back(0.3 * s);
  EdgeSpeedEvents events(kappa);
  SmoothedEdgeSpeed smoothed;
  events.update(t, X);
  EXPECT_TRUE(smoothed.update(t, X));
  // A new run: shorter; then the first run again, which agrees with the
  // second at its last sample (X = t^2 and 0.3 t meet at t = 0.3) but not before.
  const Series t_short(t.begin(), t.begin() + 300), X_short(X2.begin(), X2.begin() + 300);
  EXPECT_FALSE(smoothed.update(t_short, X_short));
  events.update(t_short, X_short);
  EXPECT_EQ(smoothed.speed().speed, oracle_speed(t_short, X_short).speed);
  expect_same_events(events.events(), oracle_events(t_short, X_short, kappa), 300);
  EXPECT_FALSE(smoothed.update(t, X));
  events.update(t, X);
  EXPECT_EQ(smoothed.speed().speed, oracle_speed(t, X).speed);
  expect_same_events(events.events(), oracle_events(t, X, kappa), t.size());
}

TEST(LiveEvents, TheWholeHistoryFunctionsAreTheOracle) {
  // smoothed_edge_speed and edge_speed_events (the batch's summary) give
  // the oracle's values for a whole run.
  Scene s = scene_from_preset("fig6");
  s.grid.dx = 0.02;
  const SteppedRun r = step_through_alone(s);
  const SmoothedSpeed got = smoothed_edge_speed(r.t, r.X), want = oracle_speed(r.t, r.X);
  EXPECT_EQ(got.t, want.t);
  EXPECT_EQ(got.speed, want.speed);
  expect_same_events(edge_speed_events(r.t, r.X, s.material.kappa), oracle_events(r.t, r.X, s.material.kappa),
                     r.t.size());
}

// A new run at another time step whose edge has not moved yet: its first
// samples have the same X as the last run's (all 0, bit for bit) at other
// times, so only its t tells it from an extension of that run. Its speed
// and events are the oracle's of its own history.
TEST(LiveEvents, ANewRunWithTheSameEdgeAtOtherTimesStartsOver) {
  const double kappa = 0.3;
  Series t_first, X_first, t_next, X_next;
  for (int k = 0; k < 300; ++k) {
    t_first.push_back(0.001 * k);
    X_first.push_back(0.0);
  }
  for (int k = 0; k < 900; ++k) {
    const double t = 0.002 * k;
    t_next.push_back(t);
    X_next.push_back(k < 300 ? 0.0 : 0.9 * (t - 0.6) * (t - 0.6) / 0.6);
  }
  SmoothedEdgeSpeed smoothed;
  EdgeSpeedEvents events(kappa);
  EXPECT_TRUE(smoothed.update(t_first, X_first));
  events.update(t_first, X_first);
  ASSERT_GT(smoothed.final_samples(), 0u);
  EXPECT_FALSE(smoothed.update(t_next, X_next));
  events.update(t_next, X_next);
  const SmoothedSpeed want = oracle_speed(t_next, X_next);
  EXPECT_EQ(smoothed.speed().t, want.t);
  EXPECT_EQ(smoothed.speed().speed, want.speed);
  const std::vector<Event> want_events = oracle_events(t_next, X_next, kappa);
  EXPECT_FALSE(want_events.empty()) << "the speed 3 (t - 0.6) passes cR, c2 and c1 = 1 before t = 1";
  expect_same_events(events.events(), want_events, t_next.size());
}
