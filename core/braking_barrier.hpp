#pragma once
// The braking-distance barrier along one line, for a sampled double integrator
// (docs/safety.md §2 derives it).
//
// A gap g [m] (distance minus the distance to keep) changes at the rate ġ [m/s]; its
// acceleration g̈ = a is held for one step dt. The state is *safe* when a braking
// deceleration A can still stop the approach before the gap closes:
//
//     S = { g ≥ 0  and  ( ġ ≥ 0  or  ġ² ≤ 2 A g ) }.
//
// brakingBound returns the least a such that the state after the step is in S and the gap
// stays ≥ 0 throughout the step (the gap is a parabola in time: its dip inside the step is
// checked too). The set of such a is a half-line [a_min, ∞), because raising a raises the gap
// at every time of the step, and S is closed upwards in (g, ġ). From a safe state a = A
// always qualifies (braking at A follows the stopping parabola), so a_min ≤ A there; from an
// unsafe state (already too close, or too fast) a_min is capped at A: brake as hard as
// planned (the documented recovery), rather than demand an unbounded push.
//
// This is the discrete-time form of Wang, Ames & Egerstedt's braking-distance barrier
// h = √(2A g) + ġ ≥ 0 ("Safety barrier certificates for collisions-free multirobot
// systems", IEEE T-RO 2017), exact for a zero-order hold instead of a linearised ḣ ≥ −γ(h).

namespace formsim {

/// a_min [m/s²] for gap [m] (any sign), rate [m/s], braking A [m/s²] > 0, step dt [s] > 0.
double brakingBound(double gap, double rate, double A, double dt);

/// True when no acceleration of size ≤ U can break the bound: brakingBound(gap, rate, A, dt)
/// < −U, so n·u ≥ that bound holds for every ‖u‖ ≤ U (the safety filter leaves such lines
/// out; core/safety_filter.cpp). A sufficient test without the square root; U [m/s²] ≥ 0.
/// With Q = 2 gap + rate dt, a_min = (root − rate)/dt, root = (A dt − √(A²dt² + 4AQ))/2:
///   rate ≥ 0: root/dt < −U suffices (a_end ≤ root/dt; the dip needs rate < 0), which holds
///             iff 8A gap > 4U(A + U)dt², as Q ≥ 2 gap;
///   rate < 0 (w = −rate): a_end < −U ⇔ √(A²dt² + 4AQ) > A dt + 2(w + U dt)
///             ⇔ A(2 gap − 2w dt − U dt²) > (w + U dt)²; then rate + a_end dt < 0, no dip.
bool bindsNoAcceleration(double gap, double rate, double A, double dt, double U);

}  // namespace formsim
