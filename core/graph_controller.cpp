#include "core/graph_controller.hpp"

#include <cassert>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace formsim {

Vec2 sigma(const Vec2& y) { return y / std::sqrt(1.0 + y.squaredNorm()); }  // (4.11)
double sigma(double y) { return y / std::sqrt(1.0 + y * y); }

void validateGraphGains(const GraphGains& g) {
  if (!(g.u_max > 0.0) || std::isinf(g.u_max))
    throw std::invalid_argument("GraphGains.u_max must be finite and > 0, got " + std::to_string(g.u_max));
  if (!(g.lambda1 > 0.0 && g.lambda1 < 1.0))
    throw std::invalid_argument("GraphGains.lambda1 must be in (0, 1), got " + std::to_string(g.lambda1));
  if (!(g.k_rr >= 0.0) || std::isinf(g.k_rr))
    throw std::invalid_argument("GraphGains.k_rr must be finite and >= 0, got " + std::to_string(g.k_rr));
  if (!(g.robot_avoid_radius >= 0.0) || std::isinf(g.robot_avoid_radius))
    throw std::invalid_argument("GraphGains.robot_avoid_radius must be finite and >= 0, got " +
                                std::to_string(g.robot_avoid_radius));
}

GraphTerms graphControl(const GraphObservation& obs, const GraphGains& g) {
  assert(obs.neighbor_p_WH.size() == obs.desired_distance.size());
  const double lambda2 = 1.0 - g.lambda1;
  const Vec2& h = obs.p_WH;

  // Mean structural vector s = (1/|J_i|) Σ σ(‖h_i − h_j‖ − d_ij) u_ij, ‖s‖ < 1 (4.9–4.10).
  Vec2 s = Vec2::Zero();
  for (std::size_t j = 0; j < obs.neighbor_p_WH.size(); ++j) {
    const Vec2 r = obs.neighbor_p_WH[j] - h;
    const double dist = r.norm();
    if (dist > 0.0) s += sigma(dist - obs.desired_distance[j]) * (r / dist);  // coincident: u_ij undefined → 0
  }
  if (!obs.neighbor_p_WH.empty()) s /= static_cast<double>(obs.neighbor_p_WH.size());

  // Avoidance vector (beyond the thesis), dimensionless like s.
  Vec2 a = Vec2::Zero();
  if (g.k_rr > 0.0 && g.robot_avoid_radius > 0.0) {
    const double R = g.robot_avoid_radius;
    for (const Vec2& hk : obs.nearby_robot_p_WH) {
      const Vec2 r = h - hk;
      const double d = r.norm();
      if (d > 0.0 && d < R) a += g.k_rr * (1.0 / d - 1.0 / R) * (r / d);
    }
  }

  // Clip the combined vector to the unit ball so the bound ‖u‖ ≤ ū survives avoidance.
  const double wn = (s + a).norm();
  const double scale = wn > 1.0 ? 1.0 / wn : 1.0;

  GraphTerms t;
  t.structural = g.u_max * g.lambda1 * scale * s;
  t.f_rr = g.u_max * g.lambda1 * scale * a;
  t.damping = -g.u_max * lambda2 * sigma(obs.v_WH);
  t.u = t.structural + t.f_rr + t.damping;
  return t;
}

FormationGraphController::FormationGraphController(const GraphGains& gains) : gains_(gains) {
  validateGraphGains(gains_);
}

Command FormationGraphController::control(const Observation& o) const {
  GraphObservation obs;
  obs.p_WH = o.handle.p_WH;
  obs.v_WH = o.handle.v_WH;
  obs.neighbor_p_WH = o.neighbor_p_WH;
  obs.desired_distance = o.neighbor_distance;
  obs.nearby_robot_p_WH = o.nearby_p_WH;
  return {CommandKind::HandleAcceleration, graphControl(obs, gains_).u};
}

namespace {
// Tolerance of λ1 + λ2 = 1 (4.9): decimal inputs like 0.3 + 0.7 are not exact in binary.
constexpr double kLambdaSumTolerance = 1e-9;

std::string text(double x) {
  std::ostringstream out;
  out.precision(10);
  out << x;
  return out.str();
}
}  // namespace

ControllerInfo graphControllerInfo() {
  const GraphGains d;
  ControllerInfo info;
  info.name = "graph";
  info.summary = "formation graph of distances (thesis ch. 4, eq. 4.9-4.11; Olfati-Saber & Murray 2002)";
  info.param_noun = "a graph-controller gain";
  info.formation = FormationKind::Edges;
  info.params = {
      ParamDecl::number("u_max", "m/s^2", d.u_max, ParamRange::positive(), "u-bar: bound on |u| (4.9)"),
      ParamDecl::number("lambda1", "-", d.lambda1, ParamRange::open(0.0, 1.0), "weight of the structural term (4.9)"),
      ParamDecl::number("lambda2", "-", 1.0 - d.lambda1, ParamRange::open(0.0, 1.0),
                        "weight of the damping, 1 - lambda1 (give either)"),
  };
  for (ParamDecl& p : avoidRobotsParams("m", 0.5, "k_rr: avoidance weight, added to the structural vector"))
    info.params.push_back(std::move(p));
  info.make = [](const ParamValues& v) {
    GraphGains g;
    g.u_max = v.number("u_max");
    double l1 = v.number("lambda1");
    if (v.given("lambda2")) {
      const double l2 = v.number("lambda2");
      if (!v.given("lambda1")) {
        l1 = 1.0 - l2;  // giving one derives the other
      } else if (std::abs(l1 + l2 - 1.0) > kLambdaSumTolerance) {
        throw ParamError("lambda2", "expected lambda1 + lambda2 = 1 (eq. 4.9), found " + text(l1) + " + " + text(l2) +
                                        " = " + text(l1 + l2));
      }
    }
    g.lambda1 = l1;
    const AvoidRobots a = avoidRobots(v);
    g.k_rr = a.gain;
    g.robot_avoid_radius = a.radius;
    return std::make_shared<const FormationGraphController>(g);
  };
  return info;
}

}  // namespace formsim
