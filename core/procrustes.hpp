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
// and a scale s) has s = √(C² + S²) / Σ‖o'‖², the scale that makes s R o'_i closest to h'_i;
// its residual Σ‖h'‖² − (C² + S²) / Σ‖o'‖² is the smaller the larger √(C² + S²), so the
// similarity fit allowing a reflection takes the larger of the proper and the mirrored one.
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
  /// Size ratio of the best similarity fit allowing a reflection (rotation, translation, scale
  /// and possibly a mirror) [-]: s = max(√(C² + S²), √(C_m² + S_m²)) / Σ‖o'‖², C_m and S_m
  /// those of the mirrored offsets. Exactly k for points that are the offsets scaled by k > 0,
  /// rotated and translated, mirrored or not (a mirror image of the right size gives 1: the
  /// proper fit alone gave about 0.2 for one, as it shrinks a copy it cannot turn over). Below
  /// 1 when the robots are bunched (0 when they all coincide), and also when they stand in
  /// another shape: the best copy of a shape that matches the points badly is a small one.
  /// 1 when the offsets have no extent (one robot, or all offsets equal): nothing to scale.
  double scale = 1.0;
  /// The centroids h̄ of the points and ō of the offsets [m]: with `rotation`, the proper rigid
  /// fit maps offset o_i onto fittedPlace(fit, o_i) = h̄ + R(φ)(o_i − ō).
  Vec2 points_centroid = Vec2::Zero();
  Vec2 offsets_centroid = Vec2::Zero();
};

/// Fits `offsets` onto `points` (same size; throws std::invalid_argument otherwise).
/// Empty inputs give the default fit (errors 0, scale 1).
ProcrustesFit procrustesFit(std::span<const Vec2> points, std::span<const Vec2> offsets);

/// Where the proper rigid fit (no reflection, no scaling) puts the place of `offset` [m]:
/// h̄ + R(φ)(offset − ō). For a law of distances (no leader) this is a robot's own place: the
/// offsets stood where they best cover the robots, the right way round (RunMetrics, `arrived`).
Vec2 fittedPlace(const ProcrustesFit& fit, const Vec2& offset);

}  // namespace formsim
