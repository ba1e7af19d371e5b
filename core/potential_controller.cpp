#include "core/potential_controller.hpp"

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace formsim {

namespace {
void requireNonNegative(double value, const char* name) {
  if (!(value >= 0.0) || std::isinf(value))
    throw std::invalid_argument(std::string("PotentialGains.") + name + " must be finite and >= 0, got " +
                                std::to_string(value));
}

// −k_f w / √(1 + ‖w‖)  (eq. 3.18, with the sign of docs/model.md §2: it opposes w).
Vec2 dampingTerm(const Vec2& w, double k_f) { return -k_f * w / std::sqrt(1.0 + w.norm()); }
}  // namespace

void validatePotentialGains(const PotentialGains& g) {
  requireNonNegative(g.k_vl, "k_vl");
  requireNonNegative(g.k_iv, "k_iv");
  requireNonNegative(g.k_ob, "k_ob");
  requireNonNegative(g.k_f, "k_f");
  requireNonNegative(g.k_rr, "k_rr");
  requireNonNegative(g.robot_avoid_radius, "robot_avoid_radius");
  if (!(g.saturation > 0.0))
    throw std::invalid_argument("PotentialGains.saturation must be > 0 (inf = none), got " +
                                std::to_string(g.saturation));
}

Vec2 rotateTowardLeader(const Vec2& f_ob, const Vec2& direction_to_leader) {
  const double len = f_ob.norm();
  const double dl = direction_to_leader.norm();
  if (len == 0.0 || dl == 0.0) return f_ob;  // no force or no leader direction: nothing to rotate
  // Bisector on the circle (3.10–3.14, docs/model.md §2): the sum of the two unit vectors,
  // i.e. atan2(sin θ_OB + sin θ_VL, cos θ_OB + cos θ_VL).
  const Vec2 bis = f_ob / len + direction_to_leader / dl;
  const double bn = bis.norm();
  if (bn < 1e-12) {
    // Exactly opposite: undefined bisector. Documented choice: +90° (counter-clockwise)
    // from F_OB.
    return Vec2(-f_ob.y(), f_ob.x());
  }
  return bis * (len / bn);
}

double leaderPotential(const Vec2& p_WH, const Vec2& place_W, double k_vl) {
  return 0.5 * k_vl * (p_WH - place_W).squaredNorm();  // (3.1)
}

double neighborPotential(const Vec2& p_WH, std::span<const Vec2> neighbor_p_WH,
                         std::span<const Vec2> neighbor_offset_W, const Vec2& offset_W, double k_iv) {
  assert(neighbor_p_WH.size() == neighbor_offset_W.size());
  double U = 0.0;
  for (std::size_t j = 0; j < neighbor_p_WH.size(); ++j)
    U += (neighbor_p_WH[j] - p_WH - (neighbor_offset_W[j] - offset_W)).squaredNorm();  // (3.4)
  return 0.5 * k_iv * U;
}

double obstaclePotential(const Vec2& p_WH, std::span<const Vec2> obstacle_points_W, double k_ob) {
  double U = 0.0;
  for (const Vec2& q : obstacle_points_W) {
    const double d = (p_WH - q).norm();
    if (d > 0.0) U -= k_ob * std::log(d);
  }
  return U;
}

PotentialTerms potentialControl(const PotentialObservation& obs, const PotentialGains& g) {
  assert(obs.neighbor_p_WH.size() == obs.neighbor_offset_W.size());
  PotentialTerms t;
  const Vec2& h = obs.p_WH;

  // Leader attraction to the place q_VL + o_i (3.1–3.3).
  t.f_vl = g.k_vl * (obs.p_WVL + obs.offset_W - h);

  // Neighbour springs, one gain (3.4–3.7, docs/model.md §2).
  for (std::size_t j = 0; j < obs.neighbor_p_WH.size(); ++j)
    t.f_iv += obs.neighbor_p_WH[j] - h - (obs.neighbor_offset_W[j] - obs.offset_W);
  t.f_iv *= g.k_iv;

  // Obstacles (3.8–3.9): k_ob (h − q)/‖h − q‖², magnitude k_ob/d, away from q.
  for (const Vec2& q : obs.obstacle_points_W) {
    const Vec2 r = h - q;
    const double d2 = r.squaredNorm();
    if (d2 > 0.0) t.f_ob_raw += g.k_ob * r / d2;  // a point exactly at h has no direction
  }
  t.f_ob = g.rotate_obstacle_force ? rotateTowardLeader(t.f_ob_raw, obs.p_WVL - h) : t.f_ob_raw;

  // Robot–robot repulsion (beyond the thesis): k_rr (1/d − 1/R) along (h − h_k)/d, d < R.
  if (g.k_rr > 0.0 && g.robot_avoid_radius > 0.0) {
    const double R = g.robot_avoid_radius;
    for (const Vec2& hk : obs.nearby_robot_p_WH) {
      const Vec2 r = h - hk;
      const double d = r.norm();
      if (d > 0.0 && d < R) t.f_rr += g.k_rr * (1.0 / d - 1.0 / R) * (r / d);
    }
  }

  // Damping (3.18) on the absolute or the leader-relative velocity.
  const Vec2 w = g.damping == DampingMode::Absolute ? obs.v_WH : Vec2(obs.v_WH - obs.v_WVL);
  t.f_d = dampingTerm(w, g.k_f);

  if (g.leader_feedforward) t.f_ff = obs.a_WVL;

  t.net = t.f_vl + t.f_iv + t.f_ob + t.f_rr + t.f_d + t.f_ff;  // (3.19–3.20), u = F_NET + F_D
  t.u = saturate(t.net, g.saturation, g.saturation_mode);     // (3.21)
  return t;
}

PotentialFieldController::PotentialFieldController(const PotentialGains& gains) : gains_(gains) {
  validatePotentialGains(gains_);
}

PotentialTerms PotentialFieldController::terms(const Observation& o) const {
  PotentialObservation obs;
  obs.p_WH = o.handle.p_WH;
  obs.v_WH = o.handle.v_WH;
  obs.p_WVL = o.leader.p_WVL;
  obs.v_WVL = o.leader.v_WVL;
  obs.a_WVL = o.leader.a_WVL;
  obs.offset_W = o.offset_W;
  obs.neighbor_p_WH = o.neighbor_p_WH;
  obs.neighbor_offset_W = o.neighbor_offset_W;
  obs.obstacle_points_W = o.obstacle_points_W;
  obs.nearby_robot_p_WH = o.nearby_p_WH;
  return potentialControl(obs, gains_);
}

Command PotentialFieldController::control(const Observation& o) const {
  return {CommandKind::HandleAcceleration, terms(o).u};
}

ControllerInfo potentialControllerInfo() {
  const PotentialGains d;  // the thesis's flocking gains (docs/model.md §2)
  ControllerInfo info;
  info.name = "potential";
  info.summary = "potential field around a virtual leader (thesis ch. 3, eq. 3.1-3.21)";
  info.param_noun = "a potential-field gain";
  info.formation = FormationKind::Places;
  ParamDecl saturation = ParamDecl::number("saturation", "m/s^2", d.saturation, ParamRange::positive().withInf(),
                                           "lambda: bound on u (3.21); none = no bound");
  saturation.inf_word = "none";
  info.params = {
      ParamDecl::number("k_vl", "1/s^2", d.k_vl, ParamRange::nonNegative(), "leader attraction toward the place q_VL + o_i (3.1-3.3)"),
      ParamDecl::number("k_iv", "1/s^2", d.k_iv, ParamRange::nonNegative(), "neighbour spring over J_i (3.4-3.7)"),
      ParamDecl::number("k_ob", "m^2/s^2", d.k_ob, ParamRange::nonNegative(), "obstacle repulsion, magnitude k_ob/d (3.8-3.9)"),
      ParamDecl::number("k_f", "1/s", d.k_f, ParamRange::nonNegative(), "damping -k_f p/sqrt(1+|p|) (3.18)"),
      ParamDecl::boolean("rotate_obstacle_force", d.rotate_obstacle_force, "rotate F_OB toward the leader (3.10-3.14)"),
      saturation,
      ParamDecl::keyword("saturation_mode", {"norm", "componentwise", "none"}, "norm",
                         "norm keeps the direction; componentwise clamps each component (3.21)"),
      ParamDecl::keyword("damping", {"absolute", "relative"}, "absolute",
                         "damp the absolute velocity (3.18) or the velocity relative to the leader"),
      ParamDecl::boolean("leader_feedforward", d.leader_feedforward, "add the leader's acceleration a_VL to u"),
  };
  for (ParamDecl& p : avoidRobotsParams("m^2/s^2", 0.5, "k_rr: repulsion k_rr (1/d - 1/R) along (h - h_k)/d"))
    info.params.push_back(std::move(p));
  info.make = [](const ParamValues& v) {
    PotentialGains g;
    g.k_vl = v.number("k_vl");
    g.k_iv = v.number("k_iv");
    g.k_ob = v.number("k_ob");
    g.k_f = v.number("k_f");
    g.rotate_obstacle_force = v.boolean("rotate_obstacle_force");
    g.saturation = v.number("saturation");
    const std::string& mode = v.word("saturation_mode");
    g.saturation_mode = mode == "norm" ? SaturationMode::Norm
                        : mode == "componentwise" ? SaturationMode::ComponentWise
                                                  : SaturationMode::None;
    g.damping = v.word("damping") == "relative" ? DampingMode::RelativeToLeader : DampingMode::Absolute;
    g.leader_feedforward = v.boolean("leader_feedforward");
    const AvoidRobots a = avoidRobots(v);
    g.k_rr = a.gain;
    g.robot_avoid_radius = a.radius;
    return std::make_shared<const PotentialFieldController>(g);
  };
  return info;
}

}  // namespace formsim
