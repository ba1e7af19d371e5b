#include "core/leader_follower_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace formsim {
namespace {
double wrap(double a) {  // to (−π, π]
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}
}  // namespace

int leaderRobotOf(const Observation& obs) {
  for (int j : obs.neighbor_id)
    if (j < obs.id) return j;
  return -1;
}

Vec2 lpsiControl(const UnicycleState& F, double d, const UnicycleState& L, const Vec2& r_d,
                 const LeaderFollowerGains& g) {
  const Vec2 p_F = F.p_WA + d * Vec2(std::cos(F.theta), std::sin(F.theta));
  const Vec2 r = p_F - L.p_WA;
  const double l = r.norm();
  const double phi = l > 0.0 ? std::atan2(r.y(), r.x()) : L.theta;
  const double psi = wrap(phi - L.theta);
  const double gamma = phi - F.theta;
  const double l_d = r_d.norm();
  const double psi_d = wrap(std::atan2(r_d.y(), r_d.x()) - L.theta);
  const double A = g.alpha1 * (l_d - l) + L.v * std::cos(psi);
  const double B = l * (L.omega + g.alpha2 * wrap(psi_d - psi)) - L.v * std::sin(psi);
  const double v = A * std::cos(gamma) - B * std::sin(gamma);
  const double w = (A * std::sin(gamma) + B * std::cos(gamma)) / d;
  return {std::clamp(v, -g.v_max, g.v_max), std::clamp(w, -g.omega_max, g.omega_max)};
}

LeaderFollowerController::LeaderFollowerController(const LeaderFollowerGains& g) : gains_(g) {
  for (double x : {g.alpha1, g.alpha2, g.v_max, g.omega_max})
    if (!(x > 0.0) || std::isinf(x)) throw std::invalid_argument("leader_follower gains must be finite and > 0");
}

Command LeaderFollowerController::control(const Observation& o) const {
  const int j = leaderRobotOf(o);
  UnicycleState leader;
  Vec2 r_d;
  if (j >= 0) {
    leader = o.swarm->state[static_cast<std::size_t>(j)];
    // The leader's handle point is L ahead of its axle (its own L: the robots share one body).
    r_d = o.offset_W - o.swarm->offset_W[static_cast<std::size_t>(j)] +
          o.params.handle_length * Vec2(std::cos(leader.theta), std::sin(leader.theta));
  } else {
    // The virtual leader as a unicycle: heading of its velocity (the path's heading at rest).
    const Vec2& v = o.leader.v_WVL;
    const double s = v.norm();
    leader.p_WA = o.leader.p_WVL;
    leader.theta = s > 0.0 ? std::atan2(v.y(), v.x()) : o.leader.heading;
    leader.v = s;
    leader.omega = s > 0.0 ? (v.x() * o.leader.a_WVL.y() - v.y() * o.leader.a_WVL.x()) / (s * s) : 0.0;
    r_d = o.offset_W;
  }
  return {CommandKind::UnicycleVelocity, lpsiControl(o.state, o.params.handle_length, leader, r_d, gains_)};
}

ControllerInfo leaderFollowerControllerInfo() {
  const LeaderFollowerGains d;
  ControllerInfo info;
  info.name = "leader_follower";
  info.summary = "l-psi leader-follower: each robot keeps distance and bearing to its leader robot, commanding (v, omega) (Desai, Ostrowski & Kumar 2001)";
  info.param_noun = "a leader-follower gain";
  info.formation = FormationKind::Places;
  const ParamRange pos = ParamRange::positive();
  info.params = {
      ParamDecl::number("alpha1", "1/s", d.alpha1, pos, "distance gain: l' = alpha1 (l_d - l)"),
      ParamDecl::number("alpha2", "1/s", d.alpha2, pos, "bearing gain: psi' = alpha2 (psi_d - psi)"),
      ParamDecl::number("v_max", "m/s", d.v_max, pos, "bound on |v|"),
      ParamDecl::number("omega_max", "rad/s", d.omega_max, pos, "bound on |omega|"),
  };
  info.make = [](const ParamValues& v) {
    LeaderFollowerGains g;
    g.alpha1 = v.number("alpha1");
    g.alpha2 = v.number("alpha2");
    g.v_max = v.number("v_max");
    g.omega_max = v.number("omega_max");
    return std::make_shared<const LeaderFollowerController>(g);
  };
  return info;
}

}  // namespace formsim
