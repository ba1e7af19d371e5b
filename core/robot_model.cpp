#include "core/robot_model.hpp"

#include <cassert>
#include <cmath>

namespace formsim {

Vec2 handlePosition(const UnicycleState& s, double L) {
  assert(L > 0.0);
  // eq. 2.1
  return s.p_WA + L * Vec2(std::cos(s.theta), std::sin(s.theta));
}

Mat2 decouplingMatrix(double theta, double L) {
  assert(L > 0.0);
  const double c = std::cos(theta), sn = std::sin(theta);
  Mat2 M;
  M << c, -L * sn,  //
      sn, L * c;    // eq. 2.3 with the sign typo fixed (THESIS-NOTES §1)
  return M;
}

Vec2 handleVelocity(const UnicycleState& s, double L) {
  return decouplingMatrix(s.theta, L) * Vec2(s.v, s.omega);
}

Vec2 handleDrift(const UnicycleState& s, double L) {
  assert(L > 0.0);
  // Differentiating ḣ = M(θ)[v, ω]ᵀ with θ̇ = ω gives Ṁ[v, ω]ᵀ = c (THESIS-NOTES §1).
  const double c = std::cos(s.theta), sn = std::sin(s.theta);
  const double vw = s.v * s.omega, Lw2 = L * s.omega * s.omega;
  return Vec2(-vw * sn - Lw2 * c, vw * c - Lw2 * sn);
}

HandleState handleState(const UnicycleState& s, double L) {
  assert(L > 0.0);
  // handlePosition and handleVelocity with cos θ and sin θ computed once (the same values:
  // this runs for every robot every step, where the trigonometry was a visible cost).
  const double c = std::cos(s.theta), sn = std::sin(s.theta);
  const Vec2 p_WH = s.p_WA + L * Vec2(c, sn);                                // eq. 2.1
  const Vec2 v_WH(c * s.v - L * sn * s.omega, sn * s.v + L * c * s.omega);  // eq. 2.3: M(θ)[v, ω]ᵀ
  return HandleState{p_WH, v_WH};
}

WheelInput feedbackLinearize(const UnicycleState& s, const RobotParams& params, const Vec2& u) {
  const double L = params.handle_length;
  assert(L > 0.0 && params.mass > 0.0 && params.inertia > 0.0);
  // eq. 2.5: (F, T) = diag(m, J) M⁻¹ (u − c), with the drift c of handleDrift and
  // M(θ)⁻¹ = [[cos θ, sin θ], [−sin θ / L, cos θ / L]] (det M = L) written out rather than
  // inverted numerically; cos θ and sin θ computed once for both.
  const double c = std::cos(s.theta), sn = std::sin(s.theta);
  const double vw = s.v * s.omega, Lw2 = L * s.omega * s.omega;
  const Vec2 w = u - Vec2(-vw * sn - Lw2 * c, vw * c - Lw2 * sn);
  const Vec2 acc(c * w.x() + sn * w.y(), (-sn * w.x() + c * w.y()) / L);
  return WheelInput{params.mass * acc.x(), params.inertia * acc.y()};
}

UnicycleState unicycleFromHandle(const Vec2& p_WH, const Vec2& v_WH, double theta, double L) {
  assert(L > 0.0);
  UnicycleState s;
  s.theta = theta;
  const double c = std::cos(theta), sn = std::sin(theta);
  s.p_WA = p_WH - L * Vec2(c, sn);
  // M(θ)⁻¹ v_WH, as in feedbackLinearize.
  s.v = c * v_WH.x() + sn * v_WH.y();
  s.omega = (-sn * v_WH.x() + c * v_WH.y()) / L;
  return s;
}

}  // namespace formsim
