#pragma once
// The stopping-point barrier of the safety layer (docs/safety.md §2, "Stopping points").
//
// core/braking_barrier.hpp plans each line with the backup's deceleration along it,
// A = a w/‖v‖ (the backup brakes along the robot's own velocity v at a; w = −n·v is the
// approach speed along the line's unit vector n). A command that decelerates the approach at
// A along n but keeps the speed across n does not follow the backup: the backup's stopping
// distance s = w‖v‖/(2a) then falls more slowly than the gap, and a pair whose stopping
// points touch (G = g − s_i − s_j = 0) overlaps a little more every step while each step's
// brakingBound is met — two robots converging at full speed at a shallow angle dig into each
// other's disks (measured: uturn_world seed 6, 0.4 m of the gap lost in 1 s).
//
// This constraint keeps the robot's own stopping point h + v‖v‖/(2a) from advancing toward
// the other point, along n, by more than `slack` in one step (slack = its share of the
// stopping points' gap: G/2 for a robot pair, G for a sensed surface point). With u held for
// dt, h' = h + v dt + u dt²/2, v' = v + u dt, and s' linearised in u at v:
//
//     n·(h' − h) − (s' − s) ≥ −slack  ⇔  m·u ≥ w − slack/dt,
//     m = n (dt/2 + ‖v‖/(2a)) − w v̂/(2a),
//
// a half-plane in u (a discrete-time barrier ΔG ≥ −G, i.e. the predicted G' ≥ 0). Like
// brakingBound it is capped at what the backup u_b gives (m·u_b ≥ w ≥ the bound whenever
// slack ≥ 0), so u_b still meets every constraint of the robot at once and the QP stays
// feasible wherever the motors can brake at a (docs/safety.md §3).

#include "core/qp2d.hpp"
#include "core/types.hpp"

namespace formsim {

/// The half-plane (unit normal) for line n (unit, from the other point to h), the robot's
/// handle velocity v [m/s] (approaching: −n·v > 0), slack [m] (any sign), the planned
/// deceleration a [m/s²] > 0 and the step dt [s] > 0.
HalfPlane stoppingPointBound(const Vec2& n, const Vec2& v, double slack, double a, double dt);

/// True when no u with ‖u‖ ≤ U [m/s²] can break stoppingPointBound(n, v, slack, a, dt) for an
/// approach speed w = −n·v > 0 and speed = ‖v‖: its bound b/‖m‖ ≤ (w − slack/dt)/‖m‖, and
/// ‖m‖ ≤ dt/2 + (‖v‖ + w)/(2a), so slack > dt (w + U (dt/2 + (‖v‖ + w)/(2a))) puts it below −U.
bool stoppingPointIdle(double w, double speed, double slack, double a, double dt, double U);

}  // namespace formsim
