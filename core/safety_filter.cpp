#include "core/safety_filter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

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
                                      double dt, std::vector<HalfPlane>& scratch) {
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
  const auto addLine = [&](const Vec2& n, double gap, double w, double A) {
    if (!bindsNoAcceleration(gap, -w, A, dt, U)) scratch.push_back({n, brakingBound(gap, -w, A, dt)});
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
  if (config.horizon && speed > 0.0) {
    // A virtual obstacle at the edge of what is sensed, straight ahead along ḣ.
    addLine(-v / speed, safetyHorizonGap(config, p, robot.sensor_range), speed, a);
  }

  SafetyResult r;
  r.u = u_nom;
  if (scratch.empty()) return r;  // nothing can bind: the command goes out unchanged

  const Vec2 e(std::cos(s.theta), std::sin(s.theta));
  const Vec2 e_perp(-e.y(), e.x());
  const Vec2 c = s.v * s.omega * e_perp - L * s.omega * s.omega * e;
  HalfPlane box[4];
  safetyBox(e, c, a_f, a_t, bound, box);
  // What the motors make of the nominal command (the physics clamps F and T).
  const Vec2 u_box = c + std::clamp(e.dot(u_nom - c), -a_f, a_f) * e + std::clamp(e_perp.dot(u_nom - c), -a_t, a_t) * e_perp;
  if (satisfiesAll(u_box, scratch)) return r;
  const Qp2dResult qp = projectLeastViolating(u_nom, box, scratch, kTolerance);
  r.u = qp.u;
  r.active = true;
  r.infeasible = !qp.feasible;
  r.violation = qp.violation;
  return r;
}

}  // namespace formsim
