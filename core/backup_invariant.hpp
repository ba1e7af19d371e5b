#pragma once
// The safety layer's guarantee, checked exactly (docs/safety.md §4, "The guarantee").
//
// The step is the one the physics takes: Box2D integrates semi-implicitly, v' = v + u dt and
// then h' = h + v' dt, the body moving along the straight segment [h, h'] (not the parabola of
// a zero-order hold, which runs u dt²/2 less per step: at dt = 0.05 s and 20 m/s² that is
// 2.5 cm a step, a quarter of the default margin in four steps).
//
// The backup of a robot is to brake along its own handle velocity v at a until it stops:
// u_b = −a v/‖v‖ (−v/dt when it stops within the step). Its handle point then runs along the
// straight *backup segment* [h, h + σ(v)]: n steps at −a v̂ leave the speeds s − k a dt > 0
// (k = 1..n, n = ⌈s/(a dt)⌉ − 1, s = ‖v‖), each run for dt, and the step at −v/dt that
// follows leaves 0: ‖σ(v)‖ = dt (n s − a dt n(n + 1)/2) (σ(0) = 0). A step of the backup
// leaves the segment's end where it is: h' + σ(v') = h + σ(v). A state (h, v) is *safe* for a
// fixed surface point p when that segment keeps at least D from p:
//
//     clearance(h, v, p) = dist(p, [h, h + σ(v)]) ≥ D,
//
// D = r + L + margin (the protective disk, docs/safety.md §1). The invariant: a command u
// held for one step is *safe for p* when, from a safe state,
//   (i)  the handle's path during the step, [h, h'], keeps D from p, and
//   (ii) the next state (h', v') is safe for p again.
// The backup itself is always safe for p: its step [h, h'] lies on the backup segment, and its
// next segment is the rest of the same segment. So a robot that only ever sends commands safe
// for every point it knows, from a safe state, never brings its protective disk within D of
// any of them, by induction over the steps, whatever its neighbours do.

#include <span>

#include "core/types.hpp"

namespace formsim {

/// The backup's acceleration u_b [m/s²] for handle velocity v [m/s], deceleration a [m/s²] > 0
/// and step dt [s] > 0: −a v̂, or −v/dt when the robot stops within the step (0 at rest).
Vec2 backupAcceleration(const Vec2& v, double a, double dt);

/// σ(v) [m]: where the backup from velocity v stops, relative to where it starts.
Vec2 backupStop(const Vec2& v_WH, double a, double dt);

/// dist(p, [h, h + σ(v)]) [m]: how near the backup from (h, v) comes to p.
double backupClearance(const Vec2& p_WH, const Vec2& v_WH, double a, double dt, const Vec2& p_W);

/// The least distance [m] from p of the handle's path during one step with u held: the segment
/// [h, h + (v + u dt) dt] (see above).
double stepClearance(const Vec2& p_WH, const Vec2& v_WH, const Vec2& u, double dt, const Vec2& p_W);

/// True when u is safe for every point of `points` whose current state is safe
/// (backupClearance ≥ keep − tolerance): (i) stepClearance ≥ keep − tolerance and (ii) the
/// next state's backupClearance ≥ keep − tolerance. keep = D [m], tolerance [m] ≥ 0. Points
/// farther than keep + reach from h are skipped: `reach` [m] ≥ 0 must bound how far from h the
/// step's path and the next backup segment can get (the caller's motor bound).
bool keepsBackupClear(const Vec2& p_WH, const Vec2& v_WH, const Vec2& u, double a, double dt,
                      std::span<const Vec2> points, double keep, double reach, double tolerance);

}  // namespace formsim
