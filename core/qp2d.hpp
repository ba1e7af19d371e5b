#pragma once
// The least-squares change of a 2-D vector under linear inequality constraints:
//
//   minimise ‖u − u₀‖²  subject to  nₖ · u ≥ bₖ  (k = 1..m)
//
// i.e. the Euclidean projection of u₀ onto a convex polygon (possibly unbounded). This is
// the per-robot QP of the safety layer (core/safety_filter.hpp, docs/safety.md); u₀ is the
// law's handle acceleration.
//
// Solved exactly (up to rounding) by Seidel's incremental method as RVO2 uses it for ORCA
// (van den Berg et al. 2011, linearProgram1/2): constraints are added one at a time; while
// the current optimum satisfies the new constraint it stays optimal, otherwise the new
// optimum lies on the new constraint's line (the objective is strictly convex), where it is
// a 1-D projection onto an interval cut by the earlier constraints. O(m²) in the worst case,
// O(m) when few constraints are violated; no allocation; pure arithmetic, so deterministic.
//
// When the constraints have no common point, the least-violating solution is returned: the
// smallest t ≥ 0 with nₖ · u ≥ bₖ − t for every *soft* constraint while every *hard* one holds
// (found by bisection on t, 1e-12 relative), and the projection of u₀ onto that relaxed set.

#include <span>

#include "core/types.hpp"

namespace formsim {

/// The half-plane n · u ≥ b. n must be a unit vector (b then is in the units of u).
struct HalfPlane {
  Vec2 n = Vec2::UnitX();
  double b = 0.0;
};

struct Qp2dResult {
  Vec2 u = Vec2::Zero();
  bool feasible = true;    ///< every constraint holds (within the tolerance)
  double violation = 0.0;  ///< the t of the least-violating solution; 0 when feasible
};

/// Projection of u0 onto the polygon {u : n·u ≥ b for every constraint}, or nullopt-like
/// `feasible == false` when it is empty. `tolerance` [units of u] is how far a point may
/// miss a constraint and still satisfy it (rounding), >= 0.
Qp2dResult projectOntoHalfPlanes(const Vec2& u0, std::span<const HalfPlane> constraints, double tolerance = 1e-12);

/// The same problem with two kinds of constraint: `hard` ones (a non-empty intersection is
/// required, asserted) always hold; when hard ∪ soft is infeasible, the soft ones are relaxed
/// uniformly by the least t that makes them feasible (violation = t, feasible = false).
Qp2dResult projectLeastViolating(const Vec2& u0, std::span<const HalfPlane> hard, std::span<const HalfPlane> soft,
                                 double tolerance = 1e-12);

}  // namespace formsim
