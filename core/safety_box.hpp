#pragma once
// The hard box of the safety layer's QP (docs/safety.md §3, "The box").
//
// The motors give the handle accelerations |e·(u − c)| ≤ F_max/m, |e⊥·(u − c)| ≤ L T_max/J
// around the drift c (e the heading, e⊥ its left normal). With strong motors that box is huge,
// and a robot squeezed between two nearly opposite barrier lines (a robot on one side, a wall
// on the other) gets the QP's exact answer: the far tip of the thin wedge between them,
// hundreds of m/s² sideways (measured: dead_end_cup seed 7, u = −650 m/s², the robot spun at
// 31 rad/s into its neighbours). The filter never needs more than the backup's deceleration
// a = `decel` (every barrier bound is capped at what the backup u_b, ‖u_b‖ ≤ a, gives), nor
// more than the law asked for, so each axis is also bounded by B = max(a, ‖u_nom‖):
// |e·u| ≤ B, |e⊥·u| ≤ B. That box contains u_b and u_nom, so a feasible QP stays feasible and
// an unchanged command stays unchanged; a wedge whose common points all lie beyond it goes to
// the least-violating solution (both lines missed by the same least amount) instead.
// An axis on which the two intervals do not meet (the motors cannot reach [−B, B]) keeps the
// motors' interval: the hard constraints must have a common point.

#include "core/qp2d.hpp"
#include "core/types.hpp"

namespace formsim {

/// The four hard half-planes: per axis (e, e⊥) the motors' interval c_k ± limit_k
/// (motor_e = F_max/m, motor_perp = L T_max/J [m/s²]) cut to [−bound, bound] where they meet.
void safetyBox(const Vec2& e, const Vec2& c, double motor_e, double motor_perp, double bound, HalfPlane out[4]);

/// An upper bound of ‖u‖ over that box, from the drift's components in the robot's frame
/// (c_e = e·c, c_perp = e⊥·c: no heading needed), raised by a relative and an absolute 1e-9
/// so that rounding (of those components, and of the box's own) cannot put a point of the
/// box beyond it. [m/s²]
double safetyBoxReach(double c_e, double c_perp, double motor_e, double motor_perp, double bound);

}  // namespace formsim
