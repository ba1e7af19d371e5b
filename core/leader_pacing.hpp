#pragma once
// Leader pacing (beyond the thesis): the virtual leader slows down when the formation falls
// behind and waits when it is far off, so that no robot is left behind at an obstacle.
//
// Law: the leader advances along its path at  ṡ = v · f(e),  with v the path speed and e the
// group's lag: the distance between the robots' centroid and their places' centroid,
// e = ‖mean_i h_i − mean_i (q_VL + o_i)‖ [m], and
//   f(e) = 1                                   for e ≤ e_slow,
//   f(e) = (e_stop − e) / (e_stop − e_slow)    for e_slow < e < e_stop,
//   f(e) = 0                                   for e ≥ e_stop (the leader waits).
// f is continuous and monotone, so the leader never jumps; once the robots catch up (e falls)
// it resumes. Why the lag and not the whole formation error: in a passage narrower than the
// formation the shape must deform (the shape error, docs/model.md §2), and no amount of waiting
// undoes that; a leader that waited on it would wait in the passage forever. The lag is the
// part that waiting fixes: the group falling behind, e.g. robots held up at an entrance. Note the thesis's absolute damping leaves a steady lag e = k_f v / (k_VL √(1+v))
// behind a moving leader: e_slow must lie above it, or the leader never reaches full speed.

#include <span>

#include "core/types.hpp"

namespace formsim {

struct LeaderPacing {
  bool enabled = false;
  double slow_error = 2.5;  ///< e_slow [m] > 0: below it the leader moves at full speed
  double stop_error = 5.0;  ///< e_stop [m] > e_slow: at or above it the leader waits
};

/// f(e) of the law above, in [0, 1]; 1 when pacing is off.
double pacingFactor(const LeaderPacing& pacing, double lag);

/// The lag e of the law above [m]: ‖mean h_i − mean place_i‖ (0 for no robots).
double groupLag(std::span<const Vec2> p_WH, std::span<const Vec2> place_W);

}  // namespace formsim
