#pragma once
// The unicycle robot seen through its handle point (docs/model.md §1, thesis ch. 2).
//
// The handle point h = q + L(cos θ, sin θ) (eq. 2.1) obeys ḣ = M(θ)[v, ω]ᵀ and
// ḧ = M(θ)[F/m, T/J]ᵀ + c. Since det M = L > 0, the input of eq. 2.5 turns the handle
// into an exact double integrator ḧ = u, which is what every controller works on.
// All functions take L [m] > 0 (asserted; RobotParams validation is the loader's job).

#include "core/types.hpp"

namespace formsim {

/// h = q + L (cos θ, sin θ)  (eq. 2.1) [m].
Vec2 handlePosition(const UnicycleState& s, double L);

/// M(θ) = [[cos θ, −L sin θ], [sin θ, L cos θ]] (eq. 2.3, sign typo fixed per docs/model.md §1).
Mat2 decouplingMatrix(double theta, double L);

/// ḣ = M(θ) [v, ω]ᵀ [m/s].
Vec2 handleVelocity(const UnicycleState& s, double L);

/// Drift c of ḧ = M(θ)[v̇, ω̇]ᵀ + c:
/// c = (−v ω sin θ − L ω² cos θ, v ω cos θ − L ω² sin θ) [m/s²].
Vec2 handleDrift(const UnicycleState& s, double L);

/// Handle position and velocity together.
HandleState handleState(const UnicycleState& s, double L);

/// (F, T) = diag(m, J) M(θ)⁻¹ (u − c)  (eq. 2.5): the wheel input that makes ḧ = u exactly.
/// u is the desired handle acceleration [m/s²]; uses params.mass, params.inertia,
/// params.handle_length.
WheelInput feedbackLinearize(const UnicycleState& s, const RobotParams& params, const Vec2& u);

/// Inverse of handleState at a given heading: the unicycle state whose handle is at p_WH
/// moving with v_WH, i.e. q = h − L(cos θ, sin θ), [v, ω]ᵀ = M(θ)⁻¹ v_WH.
UnicycleState unicycleFromHandle(const Vec2& p_WH, const Vec2& v_WH, double theta, double L);

}  // namespace formsim
