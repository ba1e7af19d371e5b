#include "sim/live_frames.hpp"

namespace formsim {

void fillFrameState(const Simulation& sim, bool sensing, bool rays, FrameState& state) {
  const auto snap = sim.snapshot();
  state.t = sim.time();
  state.leader = sim.leader().p_WVL;
  state.robots.resize(snap.size());
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const RobotSnapshot& r = snap[i];
    state.robots[i] = {r.state.p_WA, r.state.theta, r.handle.p_WH, r.place_W};
  }
  state.contacts.assign(sim.newContacts().begin(), sim.newContacts().end());
  if (sim.reassignments() > 0)
    state.place_of.assign(sim.placeOf().begin(), sim.placeOf().end());
  else
    state.place_of.clear();
  state.sensed.clear();
  state.rays.clear();
  if (sensing) {
    for (std::size_t i = 0; i < snap.size(); ++i) {
      for (const SensedObstacle& s : sim.sensedBy(static_cast<int>(i))) state.sensed.push_back(s.p_W);
    }
  }
  if (rays) {
    std::vector<Vec2> ends;
    for (std::size_t i = 0; i < snap.size(); ++i) {
      sim.world().senseRays(static_cast<int>(i), ends);
      for (const Vec2& e : ends) state.rays.push_back({snap[i].state.p_WA, e});
    }
  }
}

LiveFrameRecorder::LiveFrameRecorder(const ScenarioSpec& spec, const os::Dir& out)
    : recorder_(frameSetup(spec), out) {}

void LiveFrameRecorder::onStep(const Simulation& sim) {
  const bool due = recorder_.frameDue(sim.time());
  if (!due && sim.newContacts().empty()) return;
  fillFrameState(sim, due, due && recorder_.setup().output.rays, state_);
  recorder_.onStep(state_);
}

}  // namespace formsim
