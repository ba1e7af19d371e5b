#include "core/unicycle_integrator.hpp"

#include <cassert>
#include <cmath>

namespace formsim {

UnicycleDerivative unicycleDerivative(const UnicycleState& s, const RobotParams& p, const WheelInput& in) {
  assert(p.mass > 0.0 && p.inertia > 0.0);
  // docs/model.md §1: ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω, m v̇ = F, J ω̇ = T.
  UnicycleDerivative d;
  d.p_dot = s.v * Vec2(std::cos(s.theta), std::sin(s.theta));
  d.theta_dot = s.omega;
  d.v_dot = in.force / p.mass;
  d.omega_dot = in.torque / p.inertia;
  return d;
}

namespace {
UnicycleState advance(const UnicycleState& s, const UnicycleDerivative& d, double h) {
  UnicycleState r;
  r.p_WA = s.p_WA + h * d.p_dot;
  r.theta = s.theta + h * d.theta_dot;
  r.v = s.v + h * d.v_dot;
  r.omega = s.omega + h * d.omega_dot;
  return r;
}
}  // namespace

UnicycleState rk4Step(const UnicycleState& s, const RobotParams& p, const WheelInput& in, double dt) {
  assert(dt > 0.0);
  const UnicycleDerivative k1 = unicycleDerivative(s, p, in);
  const UnicycleDerivative k2 = unicycleDerivative(advance(s, k1, 0.5 * dt), p, in);
  const UnicycleDerivative k3 = unicycleDerivative(advance(s, k2, 0.5 * dt), p, in);
  const UnicycleDerivative k4 = unicycleDerivative(advance(s, k3, dt), p, in);
  UnicycleDerivative sum;
  sum.p_dot = (k1.p_dot + 2.0 * k2.p_dot + 2.0 * k3.p_dot + k4.p_dot) / 6.0;
  sum.theta_dot = (k1.theta_dot + 2.0 * k2.theta_dot + 2.0 * k3.theta_dot + k4.theta_dot) / 6.0;
  sum.v_dot = (k1.v_dot + 2.0 * k2.v_dot + 2.0 * k3.v_dot + k4.v_dot) / 6.0;
  sum.omega_dot = (k1.omega_dot + 2.0 * k2.omega_dot + 2.0 * k3.omega_dot + k4.omega_dot) / 6.0;
  return advance(s, sum, dt);
}

}  // namespace formsim
