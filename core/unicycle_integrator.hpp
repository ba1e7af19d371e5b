#pragma once
// The ideal reference robot: the unicycle of docs/model.md §1 integrated with classic RK4.
// No slip, no friction, no collisions: used by tests and as the "ideal" backend to compare
// the Box2D physics against.

#include "core/types.hpp"

namespace formsim {

/// Time derivative of the unicycle state: ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω, v̇ = F/m, ω̇ = T/J.
struct UnicycleDerivative {
  Vec2 p_dot = Vec2::Zero();  ///< axle-centre velocity [m/s]
  double theta_dot = 0.0;     ///< [rad/s]
  double v_dot = 0.0;         ///< [m/s²]
  double omega_dot = 0.0;     ///< [rad/s²]
};

UnicycleDerivative unicycleDerivative(const UnicycleState& s, const RobotParams& p, const WheelInput& in);

/// One classic 4th-order Runge–Kutta step of length dt [s] (> 0) with the input held
/// constant over the step (zero-order hold, as a digital controller does). θ is not wrapped.
UnicycleState rk4Step(const UnicycleState& s, const RobotParams& p, const WheelInput& in, double dt);

}  // namespace formsim
