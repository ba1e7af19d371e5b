#include "core/safety_filter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/backup_invariant.hpp"
#include "core/braking_barrier.hpp"
#include "core/geometry.hpp"
#include "core/safety_box.hpp"
#include "core/stopping_point_barrier.hpp"

namespace formsim {
namespace {

// Tolerance of the constraints [m/s²], relative to their size (see core/qp2d.hpp).
constexpr double kTolerance = 1e-12;

bool satisfiesAll(const Vec2& u, std::span<const HalfPlane> constraints) {
  for (const HalfPlane& c : constraints)
    if (c.n.dot(u) < c.b - kTolerance * (1.0 + std::abs(c.b))) return false;
  return true;
}

// The deceleration along n that robot's backup gives: braking along its own velocity at a
// (u_b = −a v̂) decelerates the approach speed w = −n·v at a·w/‖v‖. Planning each line with
// it makes u_b meet every constraint at once (brakingBound is capped at A): the QP stays
// feasible wherever the motors can give u_b (docs/safety.md §3). Receding (w ≤ 0): a.
double backupDecel(double a, double w, double speed) { return w > 0.0 && speed > 0.0 ? a * (w / speed) : a; }

// The backup's stopping distance toward the other point along n: w‖v‖/(2a) when approaching.
double stopDistance(double a, double w, double speed) { return w > 0.0 ? w * speed / (2.0 * a) : 0.0; }

// How far the guarantee's check bisects toward the backup (docs/safety.md §4): λ to 2⁻²⁰.
constexpr int kGuardHalvings = 20;
// The distance [m] the guarantee's check lets rounding take off a clearance.
constexpr double kGuardTolerance = 1e-9;


}  // namespace

double safetyHorizonGap(const SafetyConfig& config, const RobotParams& params, double sensor_range) {
  const double reach = params.radius + params.handle_length;
  // Every point within R − L of h is within R of the axle, so it would have been sensed.
  const double sensed = sensor_range - params.handle_length - (reach + config.margin);
  // A robot entering the range at closing speed ≤ 2 v_h (v_h² = 2 a gap) can still be
  // stopped by the pair's 2a: (2 v_h)² ≤ 2 (2a) (range − D_rr) ⇔ gap ≤ (range − D_rr) / 2.
  const double robots = 0.5 * (config.range - (2.0 * reach + config.margin));
  return std::min(sensed, robots);
}

void safetySurfacePoints(const Vec2& p_WH, std::span<const RayHitPoint> hits, int rays, std::vector<Vec2>& out) {
  out.clear();
  const std::size_t n = hits.size();
  for (std::size_t a = 0; a < n; ++a) {
    const RayHitPoint& h = hits[a];
    const RayHitPoint* next = n > 1 ? &hits[(a + 1) % n] : nullptr;
    const RayHitPoint* prev = n > 1 ? &hits[(a + n - 1) % n] : nullptr;
    const bool to_next = next && next->ray == (h.ray + 1) % rays && next->obstacle == h.obstacle;
    const bool from_prev = prev && h.ray == (prev->ray + 1) % rays && prev->obstacle == h.obstacle;
    if (to_next)
      out.push_back(closestPointOnSegment(h.p_W, next->p_W, p_WH));
    else if (!from_prev)
      out.push_back(h.p_W);  // isolated: the chords of its neighbours do not hold it
  }
}

SafetyResult filterHandleAcceleration(const SafetyConfig& config, const SafetyRobot& robot, const Vec2& u_nom,
                                      std::span<const Vec2> surface_points, std::span<const SafetyNeighbor> neighbors,
                                      double dt, std::vector<HalfPlane>& scratch, const Vec2* way) {
  assert(dt > 0.0 && config.decel > 0.0);
  const RobotParams& p = robot.params;
  const double L = p.handle_length;
  const UnicycleState& s = robot.state;
  // ḧ = c + R(θ)[F/m, L T/J]ᵀ with the drift c = v ω e⊥ − L ω² e (core/robot_model.hpp), so the
  // motors' clamps |F| ≤ F_max, |T| ≤ T_max bound u − c to a box in the robot's frame, which
  // is also cut to what the filter may ask for (core/safety_box.hpp).
  const double a_f = robot.max_force / p.mass;
  const double a_t = L * robot.max_torque / p.inertia;
  const double bound = std::max(config.decel, u_nom.norm());

  const Vec2& h = robot.handle.p_WH;
  const Vec2& v = robot.handle.v_WH;
  const double a = config.decel;
  const double reach = p.radius + L;
  scratch.clear();
  const double speed = v.norm();
  // Lines that no u of the box can break are left out: every u the QP can reach, and the
  // motors' u_box, meet them (core/braking_barrier.hpp, bindsNoAcceleration;
  // core/stopping_point_barrier.hpp, stoppingPointIdle), and the QP never selects a line its
  // current point meets, with the hard box first: the result is the same without them. Most
  // lines are idle: the robots behind and beside a moving robot, every line of a robot at
  // rest, the horizon of a robot well below its stopping speed. The box's reach U needs only
  // the drift in the robot's frame, (−L ω², v ω): no heading.
  const double U = safetyBoxReach(-L * s.omega * s.omega, s.v * s.omega, a_f, a_t, bound);
  // The backup u_b (core/backup_invariant.hpp). Every bound below is capped at what u_b gives
  // along its line, n·u_b (m·u_b for a stopping point), so u_b meets every constraint of the
  // robot at once, receding lines and lines already inside the margin included (docs/safety.md
  // §3): the braking bound's own cap A is n·u_b only for an approaching line of a robot faster
  // than a·dt; for a receding one n·u_b < 0 < A, and capping at A asked two neighbours on
  // either side for opposite pushes that, with a wall ahead, left no common point.
  const Vec2 u_b = backupAcceleration(v, config.decel, dt);
  const auto addLine = [&](const Vec2& n, double gap, double w, double A) {
    if (!bindsNoAcceleration(gap, -w, A, dt, U))
      scratch.push_back({n, std::min(brakingBound(gap, -w, A, dt), n.dot(u_b))});
  };
  const auto addStoppingPoint = [&](const Vec2& n, double w, double slack) {
    if (!stoppingPointIdle(w, speed, slack, a, dt, U)) scratch.push_back(stoppingPointBound(n, v, slack, a, dt));
  };
  for (const Vec2& q : surface_points) {
    const Vec2 dp = h - q;
    const double d = dp.norm();
    if (!(d > 0.0)) continue;  // on the point itself: no direction to keep
    const Vec2 n = dp / d;
    const double w = -n.dot(v);  // approach speed
    const double g = d - reach - config.margin;
    addLine(n, g, w, backupDecel(a, w, speed));
    // The stopping point stays out of the gap (core/stopping_point_barrier.hpp).
    if (w > 0.0) addStoppingPoint(n, w, g - stopDistance(a, w, speed));
  }
  if (config.horizon && speed > 0.0) {
    // A virtual obstacle at the edge of what is sensed, straight ahead along ḣ.
    addLine(-v / speed, safetyHorizonGap(config, p, robot.sensor_range), speed, a);
  }
  // The lines so far are the world's (sensed points, the horizon), the rest the robots': the
  // fallback keeps the world's before the robots' (below).
  const std::size_t world_lines = scratch.size();
  for (const SafetyNeighbor& j : neighbors) {
    const Vec2 dp = h - j.p_WH;
    const double d = dp.norm();
    if (!(d > 0.0)) continue;
    const Vec2 n = dp / d;
    // Reciprocal: the gap left when both robots brake along their own velocities,
    // G = g − s_i − s_j, is shared equally. Robot i may use its own stopping distance plus
    // half of G, ℓ_i = (g + s_i − s_j)/2; robot j computes ℓ_j = (g + s_j − s_i)/2 from the
    // same snapshot, and ℓ_i + ℓ_j = g. Each robot brakes its own motion within its share.
    const double w = -n.dot(v), w_j = n.dot(j.v_WH);
    const double g = d - reach - j.reach - config.margin;
    // Receding, and idle even if j's stopping distance were its largest, ‖v_j‖²/(2a) ≥ s_j:
    // the line below would be left out anyway (no square root for ‖v_j‖).
    if (w <= 0.0 && bindsNoAcceleration(0.5 * (g - j.v_WH.squaredNorm() / (2.0 * a)), 0.0, a, dt, U)) continue;
    const double s_i = stopDistance(a, w, speed), s_j = stopDistance(a, w_j, j.v_WH.norm());
    addLine(n, 0.5 * (g + s_i - s_j), w, backupDecel(a, w, speed));
    // Each keeps its stopping point within half of the stopping points' gap G = g − s_i − s_j.
    if (w > 0.0) addStoppingPoint(n, w, 0.5 * (g - s_i - s_j));
  }

  SafetyResult r;
  r.u = u_nom;
  if (scratch.empty() && surface_points.empty()) return r;  // nothing can bind: unchanged
  const Vec2 e(std::cos(s.theta), std::sin(s.theta));
  const Vec2 e_perp(-e.y(), e.x());
  const Vec2 c = s.v * s.omega * e_perp - L * s.omega * s.omega * e;
  // What the motors make of the nominal command (the physics clamps F and T).
  const Vec2 u_box = c + std::clamp(e.dot(u_nom - c), -a_f, a_f) * e + std::clamp(e_perp.dot(u_nom - c), -a_t, a_t) * e_perp;
  // The farthest the handle's path of this step and the next state's backup reach from h, for
  // any u the filter can send (the box's, or the motors' own u_box): points beyond keep + that
  // cannot fail the guarantee's check.
  const double keep = reach + config.margin;
  const double u_max = std::max(U, u_box.norm());
  const double v_next = speed + u_max * dt;
  const double guard_reach =
      speed * dt + 0.5 * u_max * dt * dt + v_next * v_next / (2.0 * a) + a * dt * dt / 8.0 + kGuardTolerance;
  if (scratch.empty()) {
    const double far_sq = (keep + guard_reach) * (keep + guard_reach);
    if (std::all_of(surface_points.begin(), surface_points.end(),
                    [&](const Vec2& q) { return (q - h).squaredNorm() > far_sq; }))
      return r;  // nothing can bind: the command goes out unchanged
  }
  HalfPlane box[4];
  safetyBox(e, c, a_f, a_t, bound, box);
  Vec2 u = u_box;
  if (!satisfiesAll(u_box, scratch)) {
    const std::span<const HalfPlane> lines(scratch);
    Qp2dResult qp = projectLeastViolating(u_nom, box, lines, kTolerance);
    if (!qp.feasible && world_lines < scratch.size()) {
      // No u meets every line: the motors cannot brake at a around the drift c (u_b lies
      // outside the box). Relaxing every line by the same t would trade the world's lines for
      // the robots' (docs/safety.md §3): first the least t_w that the world's lines alone need,
      // then, with those held at b − t_w as hard lines, the least t_r for the robots'.
      const Qp2dResult world = projectLeastViolating(u_nom, box, lines.first(world_lines), kTolerance);
      const std::size_t at = scratch.size();
      scratch.reserve(at + 4 + world_lines);
      for (const HalfPlane& h4 : box) scratch.push_back(h4);
      for (std::size_t k = 0; k < world_lines; ++k) {
        const HalfPlane& l = scratch[k];
        scratch.push_back({l.n, l.b - world.violation - kTolerance * (1.0 + std::abs(l.b))});
      }
      const std::span<const HalfPlane> all(scratch);
      qp = projectLeastViolating(u_nom, all.subspan(at), all.subspan(world_lines, at - world_lines), kTolerance);
      qp.violation = std::max(world.violation, qp.violation);
      qp.feasible = false;  // no u met every line, whichever group gave way
      scratch.resize(at);
    }
    u = qp.u;
    r.active = true;
    r.infeasible = !qp.feasible;
    r.violation = qp.violation;
  }
  // The guarantee (core/backup_invariant.hpp): where the motors can give the backup, the
  // acceleration that goes out keeps the backup clear of every sensed point it was clear of.
  // The lines above plan along the line to h and linearise the stopping point; what they let
  // through is checked exactly here, and moved toward u_b, on the segment between them (inside
  // the box and every line, both convex), as far as the check allows.
  if (!surface_points.empty() && satisfiesAll(u_b, box)) {
    if (!keepsBackupClear(h, v, u, a, dt, surface_points, keep, guard_reach, kGuardTolerance)) {
      double lo = 0.0, hi = 1.0;
      for (int k = 0; k < kGuardHalvings; ++k) {
        const double mid = 0.5 * (lo + hi);
        if (keepsBackupClear(h, v, u_b + mid * (u - u_b), a, dt, surface_points, keep, guard_reach, kGuardTolerance))
          lo = mid;
        else
          hi = mid;
      }
      u = u_b + lo * (u - u_b);
      r.active = true;
      r.guarded = true;
    }
  }
  if (r.active) r.u = u;
  // For the passing rule (core/crossing_rule.hpp): the share of the progress along the way that
  // the robots' lines took away, against the world's lines alone (a wall ahead is no reason to
  // turn; the horizon's speed bound least of all).
  if (way && r.active && world_lines < scratch.size()) {
    const std::span<const HalfPlane> lines(scratch);
    const Qp2dResult world = projectLeastViolating(u_nom, box, lines.first(world_lines), kTolerance);
    r.robots_blocked = blockedByFilter(*way, world.u, r.u);
  }
  return r;
}

}  // namespace formsim
