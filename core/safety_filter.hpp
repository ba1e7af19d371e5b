#pragma once
// The safety layer: the least change to a robot's nominal handle acceleration that keeps its
// chassis clear of the other robots and of the obstacle surfaces it senses (beyond the thesis;
// docs/safety.md has the math, the assumptions and what is not guaranteed).
//
// Per robot and step, from the step's snapshot only (so it is decentralised and independent of
// robot order):
//
//   minimise ‖u − u_nom‖²  over the handle acceleration u = ḧ
//   subject to
//     motor box (hard):  |e·(u − c)| ≤ F_max/m,  |e⊥·(u − c)| ≤ L T_max/J
//                        (u − c = M(θ)[F/m, T/J]ᵀ = R(θ)[F/m, L T/J]ᵀ, c the drift; exact for
//                        the physics' clamping of F and T);
//     obstacles (soft):  nₚ·u ≥ a_min(gₚ, −wₚ, Aₚ)  for every sensed surface point p,
//     robots (soft):     n_ij·u ≥ a_min(ℓ_ij, −w_ij, A_ij)  for every robot j in range, with
//                        the share ℓ_ij = (g + s_i − s_j)/2 of the gap (reciprocal: j has the rest);
//     horizon (soft):    braking along the velocity before the edge of what is sensed;
//     stopping points (soft, approaching lines): the own stopping point h + ḣ‖ḣ‖/(2a) keeps
//                        out of its share of the stopping points' gap (core/stopping_point_barrier.hpp);
//     bound (hard, with the motor box): |e·u|, |e⊥·u| ≤ max(a, ‖u_nom‖) (core/safety_box.hpp);
//
// with a_min of core/braking_barrier.hpp, w = −n·ḣ the robot's own approach speed, and
// A = a·w/‖ḣ‖ the deceleration along n of its backup (braking along its own velocity at
// a = `decel`), s = w‖ḣ‖/(2a) the backup's stopping distance. The backup meets every
// constraint at once, so the QP is feasible wherever the motors can brake at a. Gaps are between protective disks:
// the chassis (radius r, centred at the axle q = h − L e) lies inside the disk of radius
// r + L centred at the handle point h whatever the heading (the heading can swing about h
// under feedback linearisation), so keeping that disk `margin` from a surface point, or
// r_i + L_i + r_j + L_j + margin between two handle points, keeps the chassis clear. n is the
// unit vector from the other point to h (fixed for the step). The QP is core/qp2d.hpp's.

#include <cstdint>
#include <span>
#include <vector>

#include "core/crossing_rule.hpp"
#include "core/qp2d.hpp"
#include "core/safety_neighbor.hpp"
#include "core/types.hpp"

namespace formsim {

/// `controller.safety:` of the scenario file (docs/scenario-format.md). Off by default.
struct SafetyConfig {
  bool enabled = false;
  double margin = 0.1;  ///< [m] >= 0: the gap kept between a chassis and another chassis or an obstacle surface
  double range = 4.0;   ///< [m] > 0: robots whose handle point is nearer than this are constrained
  double decel = 1.0;   ///< a [m/s²] > 0: the braking deceleration each robot plans with (its share)
  bool horizon = true;  ///< bound the speed so the robot can stop before what its sensing cannot see
  double memory = 3.0;  ///< [s] in [0, 3600]: how long a ray's hit is kept clear of (core/obstacle_memory.hpp); 0: this step's hits only
  CrossingConfig pass;  ///< the side robots turn to where paths cross (core/crossing_rule.hpp)
};

/// What robot i knows of itself.
struct SafetyRobot {
  UnicycleState state;
  HandleState handle;
  RobotParams params;            ///< m, J, L, r (effective)
  double max_force = 1e9;        ///< [N] > 0
  double max_torque = 1e9;       ///< [N·m] > 0
  double sensor_range = 3.0;     ///< R [m] > 0, from the axle
};

struct SafetyResult {
  Vec2 u = Vec2::Zero();    ///< the filtered handle acceleration [m/s²]
  bool active = false;      ///< the nominal command broke a barrier constraint and was changed
  bool infeasible = false;  ///< no u met every constraint: the least-violating one (docs/safety.md)
  double violation = 0.0;   ///< its violation [m/s²] (0 when feasible; the world's lines first)
  bool guarded = false;     ///< the exact check moved u toward the backup (docs/safety.md §4)
  double robots_blocked = 0.0;  ///< with `way`: the share of u_nom's progress along it that the robots' lines took away, in [0, 1]
};

/// The distance beyond which the horizon constraint assumes an unseen obstacle, as a gap
/// [m] from the robot's protective disk: min(R − L − (r + L + margin), (range − D_rr) / 2),
/// D_rr = 2 (r + L) + margin. ≤ 0 means the parameters leave no room (the loader rejects it).
double safetyHorizonGap(const SafetyConfig& config, const RobotParams& params, double sensor_range);

/// The obstacle surface points robot i's rays give, for its constraints: for two adjacent
/// rays (k, k+1 mod K) that hit the same obstacle, the point of the chord between their hits
/// nearest to h (flat walls are then seen between the rays); a hit with no such neighbour is
/// used as it is. `hits` in ascending ray order, rays = K. Clears and fills `out`.
void safetySurfacePoints(const Vec2& p_WH, std::span<const RayHitPoint> hits, int rays, std::vector<Vec2>& out);

/// Filters u_nom (the handle acceleration of the law's command, before motor limits).
/// `scratch` holds the constraints (no allocation once grown). dt [s] > 0. `way`: the unit
/// vector to the robot's place, for robots_blocked (the passing rule, core/crossing_rule.hpp).
SafetyResult filterHandleAcceleration(const SafetyConfig& config, const SafetyRobot& robot, const Vec2& u_nom,
                                      std::span<const Vec2> surface_points, std::span<const SafetyNeighbor> neighbors,
                                      double dt, std::vector<HalfPlane>& scratch, const Vec2* way = nullptr);

}  // namespace formsim
