#include "core/robot_model.hpp"

#include <cassert>
#include <cmath>

namespace formsim {

namespace {

// cos θ and sin θ of the heading. Each formula below takes them instead of θ, so that a
// function needing several (handleState, feedbackLinearize: every robot, every step) computes
// the trigonometry once.
struct Heading {
  double c, s;
  explicit Heading(double theta) : c(std::cos(theta)), s(std::sin(theta)) {}
};

// eq. 2.1: h = p_A + L [cos θ, sin θ]ᵀ
Vec2 position(const UnicycleState& st, double L, const Heading& h) { return st.p_WA + L * Vec2(h.c, h.s); }

// eq. 2.3 with the sign typo fixed (docs/model.md §1): ḣ = M(θ) [v, ω]ᵀ,
// M(θ) = [[cos θ, −L sin θ], [sin θ, L cos θ]].
Vec2 velocity(const UnicycleState& st, double L, const Heading& h) {
  return Vec2(h.c * st.v - L * h.s * st.omega, h.s * st.v + L * h.c * st.omega);
}

// Differentiating ḣ = M(θ)[v, ω]ᵀ with θ̇ = ω gives Ṁ[v, ω]ᵀ = c (docs/model.md §1).
Vec2 drift(const UnicycleState& st, double L, const Heading& h) {
  const double vw = st.v * st.omega, Lw2 = L * st.omega * st.omega;
  return Vec2(-vw * h.s - Lw2 * h.c, vw * h.c - Lw2 * h.s);
}

// M(θ)⁻¹ w with M(θ)⁻¹ = [[cos θ, sin θ], [−sin θ / L, cos θ / L]] (det M = L), written out
// rather than inverted numerically.
Vec2 applyInverse(const Heading& h, double L, const Vec2& w) {
  return Vec2(h.c * w.x() + h.s * w.y(), (-h.s * w.x() + h.c * w.y()) / L);
}

}  // namespace

Vec2 handlePosition(const UnicycleState& s, double L) {
  assert(L > 0.0);
  return position(s, L, Heading(s.theta));
}

Mat2 decouplingMatrix(double theta, double L) {
  assert(L > 0.0);
  const Heading h(theta);
  Mat2 M;
  M << h.c, -L * h.s,  //
      h.s, L * h.c;    // eq. 2.3 with the sign typo fixed (docs/model.md §1)
  return M;
}

Vec2 handleVelocity(const UnicycleState& s, double L) {
  assert(L > 0.0);
  return velocity(s, L, Heading(s.theta));
}

Vec2 handleDrift(const UnicycleState& s, double L) {
  assert(L > 0.0);
  return drift(s, L, Heading(s.theta));
}

HandleState handleState(const UnicycleState& s, double L) {
  assert(L > 0.0);
  const Heading h(s.theta);
  return HandleState{position(s, L, h), velocity(s, L, h)};
}

WheelInput feedbackLinearize(const UnicycleState& s, const RobotParams& params, const Vec2& u) {
  const double L = params.handle_length;
  assert(L > 0.0 && params.mass > 0.0 && params.inertia > 0.0);
  // eq. 2.5: (F, T) = diag(m, J) M⁻¹ (u − c)
  const Heading h(s.theta);
  const Vec2 acc = applyInverse(h, L, u - drift(s, L, h));
  return WheelInput{params.mass * acc.x(), params.inertia * acc.y()};
}

UnicycleState unicycleFromHandle(const Vec2& p_WH, const Vec2& v_WH, double theta, double L) {
  assert(L > 0.0);
  const Heading h(theta);
  UnicycleState s;
  s.theta = theta;
  s.p_WA = p_WH - L * Vec2(h.c, h.s);
  const Vec2 vw = applyInverse(h, L, v_WH);
  s.v = vw.x();
  s.omega = vw.y();
  return s;
}

}  // namespace formsim
