#include "core/consensus_controller.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/saturation.hpp"

namespace formsim {

ConsensusController::ConsensusController(const ConsensusGains& g) : gains_(g) {
  for (double x : {g.k_p, g.k_v, g.k_l, g.k_d, g.k_rr, g.robot_avoid_radius})
    if (!(x >= 0.0) || std::isinf(x)) throw std::invalid_argument("consensus gains must be finite and >= 0");
  if (!(g.saturation > 0.0)) throw std::invalid_argument("consensus saturation must be > 0 (inf = none)");
}

Command ConsensusController::control(const Observation& o) const {
  const ConsensusGains& g = gains_;
  const Vec2& h = o.handle.p_WH;
  const Vec2& p = o.handle.v_WH;
  Vec2 disp = Vec2::Zero(), vel = Vec2::Zero();
  for (std::size_t j = 0; j < o.neighbor_p_WH.size(); ++j) {
    disp += (h - o.neighbor_p_WH[j]) - (o.offset_W - o.neighbor_offset_W[j]);
    vel += p - o.neighbor_v_WH[j];
  }
  Vec2 u = -g.k_p * disp - g.k_v * vel - g.k_l * (h - (o.leader.p_WVL + o.offset_W)) - g.k_d * (p - o.leader.v_WVL);
  if (g.feedforward) u += o.leader.a_WVL;
  if (g.k_rr > 0.0 && g.robot_avoid_radius > 0.0) {
    const double R = g.robot_avoid_radius;
    for (const Vec2& hk : o.nearby_p_WH) {
      const Vec2 r = h - hk;
      const double d = r.norm();
      if (d > 0.0 && d < R) u += g.k_rr * (1.0 / d - 1.0 / R) * (r / d);
    }
  }
  return {CommandKind::HandleAcceleration, saturate(u, g.saturation, SaturationMode::Norm)};
}

ControllerInfo consensusControllerInfo() {
  const ConsensusGains d;
  ControllerInfo info;
  info.name = "consensus";
  info.summary = "displacement-based consensus h_i - h_j -> o_i - o_j over J_i, plus leader tracking (Ren & Beard 2008)";
  info.param_noun = "a consensus gain";
  info.formation = FormationKind::Places;
  ParamDecl saturation = ParamDecl::number("saturation", "m/s^2", std::numeric_limits<double>::infinity(),
                                           ParamRange::positive().withInf(), "bound on |u|; none = no bound");
  saturation.inf_word = "none";
  info.params = {
      ParamDecl::number("k_p", "1/s^2", d.k_p, ParamRange::nonNegative(), "displacement gain over the neighbours J_i"),
      ParamDecl::number("k_v", "1/s", d.k_v, ParamRange::nonNegative(), "relative-velocity gain over J_i"),
      ParamDecl::number("k_l", "1/s^2", d.k_l, ParamRange::nonNegative(), "tracking of the place q_VL + o_i"),
      ParamDecl::number("k_d", "1/s", d.k_d, ParamRange::nonNegative(), "tracking of the leader's velocity"),
      ParamDecl::boolean("feedforward", d.feedforward, "add the leader's acceleration a_VL"),
      saturation,
  };
  for (ParamDecl& p : avoidRobotsParams("m^2/s^2", 0.5, "k_rr: repulsion k_rr (1/d - 1/R) along (h - h_k)/d"))
    info.params.push_back(std::move(p));
  info.make = [](const ParamValues& v) {
    ConsensusGains g;
    g.k_p = v.number("k_p");
    g.k_v = v.number("k_v");
    g.k_l = v.number("k_l");
    g.k_d = v.number("k_d");
    g.feedforward = v.boolean("feedforward");
    g.saturation = v.number("saturation");
    const AvoidRobots a = avoidRobots(v);
    g.k_rr = a.gain;
    g.robot_avoid_radius = a.radius;
    return std::make_shared<const ConsensusController>(g);
  };
  return info;
}

}  // namespace formsim
