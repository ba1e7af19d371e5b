#pragma once
// Saturation of a commanded handle acceleration (eq. 3.21).

#include "core/types.hpp"

namespace formsim {

/// None: pass through. ComponentWise: clamp x and y each to [−λ, λ] (the thesis's 3.21;
/// changes the direction of u and lets ‖u‖ reach √2 λ). Norm: scale u down so ‖u‖ ≤ λ,
/// keeping its direction. The controllers default to Norm: a robot's actuator limit is
/// isotropic (it does not care about the world axes), and keeping the direction keeps the
/// commanded acceleration pointing where the potential field says, so saturation only
/// slows convergence instead of bending trajectories in a frame-dependent way.
enum class SaturationMode { None, ComponentWise, Norm };

/// Saturate u [m/s²] with limit λ [m/s²] (> 0; +inf means no saturation) in the given mode.
/// A limit <= 0 or NaN is a programming error (asserted).
Vec2 saturate(const Vec2& u, double limit, SaturationMode mode);

}  // namespace formsim
