#include "core/graph_controller.hpp"

#include <cassert>
#include <cmath>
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

}  // namespace formsim
