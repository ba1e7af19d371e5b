#pragma once
// The live source of frames (`formsim run --frames/--video`, `formsim bench`): a
// FrameRecorder fed from a running Simulation, one FrameState per step.

#include <cstdint>
#include <vector>

#include "os/dir.hpp"
#include "scenario/spec.hpp"
#include "sim/frame_recorder.hpp"
#include "sim/simulation.hpp"

namespace formsim {

/// Fills `state` from the simulation's current step (after senseAndControl): time, leader,
/// robots and their places, the contacts of the last advance(); with `sensing` also every
/// robot's sensed points, and with `rays` its sensor rays (both cost a little per robot, so a
/// step that draws no frame leaves them out).
void fillFrameState(const Simulation& sim, bool sensing, bool rays, FrameState& state);

class LiveFrameRecorder {
 public:
  /// As FrameRecorder(frameSetup(spec), out); throws as it does.
  LiveFrameRecorder(const ScenarioSpec& spec, const os::Dir& out);

  /// Call once per step, after senseAndControl (and after the contacts of the previous
  /// advance were collected): renders every frame due at this step.
  void onStep(const Simulation& sim);
  /// Waits for the encoders; throws if one failed.
  void finish() { recorder_.finish(); }
  std::int64_t framesRendered() const { return recorder_.framesRendered(); }
  double renderSeconds() const { return recorder_.renderSeconds(); }

 private:
  FrameRecorder recorder_;
  FrameState state_;
  std::vector<Vec2> ray_ends_;
};

}  // namespace formsim
