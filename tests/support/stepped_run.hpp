#pragma once
// A scene stepped one step at a time to its end, with what the run's events
// and lessons read of every step: t, the sub-grid edge X, and the punch's
// penetration and load (tests/test_lessons.cpp, tests/test_live_events.cpp).

#include <vector>

#include "indentlab/events.hpp"
#include "indentlab/scene.hpp"
#include "indentlab/simulation.hpp"

namespace indentlab::testing {

struct SteppedRun {
  std::vector<double> t, X;
  ContactHistory punch;
};

inline SteppedRun step_through(const Scene& s) {
  Simulation sim(s);
  SteppedRun r;
  while (!sim.finished()) {
    sim.step();
    r.t.push_back(sim.time());
    r.X.push_back(sim.edge_subgrid());
    r.punch.t.push_back(sim.time());
    r.punch.p.push_back(sim.penetration());
    r.punch.t_P.push_back(sim.stress_time());
    r.punch.P.push_back(sim.load());
  }
  return r;
}

} // namespace indentlab::testing
