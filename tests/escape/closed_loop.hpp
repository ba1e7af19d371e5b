#pragma once
// The escape tests' closed loop: a scenario text, loaded with --set overrides, run to its end
// by the Simulation's own step order; every step's new contacts go to a callback, and the end
// state is read from the Simulation that is passed back.

#include <cmath>
#include <algorithm>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "scenario/loader.hpp"
#include "sim/simulation.hpp"

namespace formsim {

/// A run kept alive for reading its end state (the Simulation refers to the spec).
struct ClosedLoop {
  ScenarioSpec spec;
  std::unique_ptr<Simulation> sim;
};

/// Runs `yaml` to its end; on_contacts(new contacts) after every step.
template <class OnContacts>
ClosedLoop runToEnd(const std::string& yaml, const std::vector<std::string>& overrides, OnContacts&& on_contacts) {
  LoadOptions lo;
  lo.overrides = overrides;
  ClosedLoop run{loadScenarioString(yaml, "test.yaml", lo), nullptr};
  run.sim = std::make_unique<Simulation>(run.spec);
  Simulation& sim = *run.sim;
  for (;;) {
    sim.senseAndControl();
    if (sim.finished()) break;
    sim.advance();
    on_contacts(sim.newContacts());
  }
  return run;
}

/// The RMS over the robots of ‖h_i − place_i‖ at the end [m]; `worst` gets the largest.
inline double finalPlaceError(const Simulation& sim, double* worst = nullptr) {
  double sq = 0;
  for (const RobotSnapshot& s : sim.snapshot()) {
    const double e = (s.handle.p_WH - s.place_W).norm();
    sq += e * e;
    if (worst) *worst = std::max(*worst, e);
  }
  return std::sqrt(sq / static_cast<double>(sim.snapshot().size()));
}

}  // namespace formsim
