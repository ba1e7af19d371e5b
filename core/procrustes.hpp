#pragma once
// Rotation- and translation-invariant shape measures (issue 14, "metrics that see the shape"):
// 2-D orthogonal Procrustes fits of the desired offsets o_i onto the robots' points h_i.
//
// With primes for centred points (h'_i = h_i − h̄, o'_i = o_i − ō) and
//   C = Σ o'_i · h'_i,   S = Σ o'_i × h'_i   (2-D cross product, a scalar),
// Σ ‖R(φ) o'_i − h'_i‖² = Σ‖o'‖² + Σ‖h'‖² − 2 (C cos φ + S sin φ), smallest at φ = atan2(S, C)
// where C cos φ + S sin φ = √(C² + S²); the best translation maps ō onto h̄. The fit allowing a reflection also tries the
// offsets mirrored across their x axis (o ↦ (o_x, −o_y)) and keeps the better one: any
// reflection is that mirror followed by a rotation. The similarity fit (rotation, translation
// and a scale s) has s = √(C² + S²) / Σ‖o'‖², the scale that makes s R o'_i closest to h'_i.
//
// The residuals are summed from the fitted points themselves, not from the closed form above,
// so a perfect shape far from the origin gives 0 to rounding of its coordinates instead of the
// cancellation error of the closed form.

#include <span>

#include "core/types.hpp"

namespace formsim {

/// One least-squares fit of the offsets onto the points.
struct ProcrustesFit {
  /// RMS over points of ‖h'_i − R o'_i‖ [m] after the best proper rotation and translation
  /// (no scaling). 0 for any rotated and translated copy of the offsets; >= 0.
  double error = 0.0;
  /// The same allowing a reflection as well [m]: min(error, the mirrored offsets' error), so
  /// a mirror image of the offsets has 0 here and (generally) not in `error`.
  double error_mirrored = 0.0;
  /// Whether `error_mirrored` came from the mirrored offsets (strictly better than `error`).
  bool mirrored = false;
  /// The best rotation φ [rad] in (−π, π] of the proper fit: R(φ) o'_i ≈ h'_i.
  double rotation = 0.0;
  /// Size ratio of the best similarity fit (proper rotation, translation and scale) [-]:
  /// s = √(C² + S²) / Σ‖o'‖². Exactly k for points that are the offsets scaled by k > 0,
  /// rotated and translated; below 1 when the robots are bunched, 0 when they all coincide.
  /// 1 when the offsets have no extent (one robot, or all offsets equal): nothing to scale.
  double scale = 1.0;
};

/// Fits `offsets` onto `points` (same size; throws std::invalid_argument otherwise).
/// Empty inputs give the default fit (errors 0, scale 1).
ProcrustesFit procrustesFit(std::span<const Vec2> points, std::span<const Vec2> offsets);

}  // namespace formsim
