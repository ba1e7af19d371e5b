#include "core/behavior_controller.hpp"

#include <cmath>
#include <stdexcept>

namespace formsim {

double avoidMagnitude(double d, double sphere, double margin) {
  if (d > sphere) return 0.0;
  if (d <= margin) return 1.0;
  return (sphere - d) / (sphere - margin);
}

double formationMagnitude(double distance, double dead_zone, double control_zone) {
  if (distance < dead_zone) return 0.0;
  if (distance >= control_zone) return 1.0;
  return (distance - dead_zone) / (control_zone - dead_zone);
}

BehaviorController::BehaviorController(const BehaviorGains& g) : gains_(g) {
  if (!(g.control_zone > g.dead_zone)) throw ParamError("control_zone", "expected control_zone > dead_zone");
  if (!(g.obstacle_sphere > g.obstacle_margin))
    throw ParamError("obstacle_sphere", "expected obstacle_sphere > obstacle_margin");
  if (!(g.robot_sphere > g.robot_margin)) throw ParamError("robot_sphere", "expected robot_sphere > robot_margin");
}

Command BehaviorController::control(const Observation& o) const {
  const BehaviorGains& g = gains_;
  const Vec2& h = o.handle.p_WH;
  Vec2 V = g.w_goal * o.leader.v_WVL;  // move-to-goal

  const Vec2 e = o.leader.p_WVL + o.offset_W - h;  // maintain-formation
  const double en = e.norm();
  if (en > 0.0) V += g.w_form * formationMagnitude(en, g.dead_zone, g.control_zone) * (e / en);

  for (const Vec2& q : o.obstacle_points_W) {  // avoid-obstacle
    const Vec2 r = h - q;
    const double d = r.norm();
    if (d > 0.0) V += g.w_obstacle * avoidMagnitude(d, g.obstacle_sphere, g.obstacle_margin) * (r / d);
  }
  for (const Vec2& hk : o.nearby_p_WH) {  // avoid-robot
    const Vec2 r = h - hk;
    const double d = r.norm();
    if (d > 0.0) V += g.w_robot * avoidMagnitude(d, g.robot_sphere, g.robot_margin) * (r / d);
  }
  const double vn = V.norm();
  if (vn > g.v_max) V *= g.v_max / vn;
  return {CommandKind::HandleAcceleration, g.k_track * (V - o.handle.v_WH) + g.w_goal * o.leader.a_WVL};
}

ControllerInfo behaviorControllerInfo() {
  const BehaviorGains d;
  ControllerInfo info;
  info.name = "behavior";
  info.summary = "motor schemas move-to-goal, maintain-formation, avoid-obstacle, avoid-robot, weighted (Balch & Arkin 1998)";
  info.param_noun = "a behaviour-schema parameter";
  info.formation = FormationKind::Places;
  const ParamRange nn = ParamRange::nonNegative();
  info.params = {
      ParamDecl::number("w_goal", "-", d.w_goal, nn, "move-to-goal: weight of the leader's velocity"),
      ParamDecl::number("w_form", "m/s", d.w_form, nn, "maintain-formation: speed toward the place"),
      ParamDecl::number("dead_zone", "m", d.dead_zone, nn, "maintain-formation: no pull nearer than this"),
      ParamDecl::number("control_zone", "m", d.control_zone, ParamRange::positive(), "maintain-formation: full pull beyond this"),
      ParamDecl::number("w_obstacle", "m/s", d.w_obstacle, nn, "avoid-obstacle: speed away from a sensed point"),
      ParamDecl::number("obstacle_sphere", "m", d.obstacle_sphere, ParamRange::positive(), "avoid-obstacle: sphere of influence"),
      ParamDecl::number("obstacle_margin", "m", d.obstacle_margin, nn, "avoid-obstacle: full weight nearer than this"),
      ParamDecl::number("w_robot", "m/s", d.w_robot, nn, "avoid-robot: speed away from a nearby robot"),
      ParamDecl::number("robot_sphere", "m", d.robot_sphere, ParamRange::positive(), "avoid-robot: sphere of influence"),
      ParamDecl::number("robot_margin", "m", d.robot_margin, nn, "avoid-robot: full weight nearer than this"),
      ParamDecl::number("v_max", "m/s", d.v_max, ParamRange::positive(), "bound on the summed desired velocity"),
      ParamDecl::number("k_track", "1/s", d.k_track, ParamRange::positive(), "gain of the handle's velocity loop"),
  };
  info.make = [](const ParamValues& v) {
    BehaviorGains g;
    g.w_goal = v.number("w_goal");
    g.w_form = v.number("w_form");
    g.dead_zone = v.number("dead_zone");
    g.control_zone = v.number("control_zone");
    g.w_obstacle = v.number("w_obstacle");
    g.obstacle_sphere = v.number("obstacle_sphere");
    g.obstacle_margin = v.number("obstacle_margin");
    g.w_robot = v.number("w_robot");
    g.robot_sphere = v.number("robot_sphere");
    g.robot_margin = v.number("robot_margin");
    g.v_max = v.number("v_max");
    g.k_track = v.number("k_track");
    return std::make_shared<const BehaviorController>(g);
  };
  return info;
}

}  // namespace formsim
