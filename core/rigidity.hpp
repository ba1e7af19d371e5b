#pragma once
// Infinitesimal rigidity of a 2-D distance-constraint graph (THESIS-NOTES §3: a unique
// shape needs 2n − 3 independent distance constraints; the thesis names but does not check it).

#include <vector>

#include "core/formation_graph.hpp"
#include "core/types.hpp"

namespace formsim {

struct RigidityReport {
  bool rigid = false;
  int rank = 0;      ///< rank of the rigidity matrix at the given positions
  int required = 0;  ///< 2n − 3 for n >= 2, 0 for n <= 1
  int missing = 0;   ///< required − rank, >= 0
};

/// Rank of the rigidity matrix R (one row per edge: (p_i − p_j)ᵀ in i's columns, (p_j − p_i)ᵀ
/// in j's) by SVD, singular values below 1e-9 × the largest counted as zero. Edge direction
/// and duplicates are irrelevant (same row up to sign). The test is infinitesimal
/// rigidity at these positions: e.g. collinear positions are not rigid. n = 1 is rigid
/// trivially; n = 2 needs 1 edge. Throws std::invalid_argument for an index out of range.
RigidityReport checkRigidity(const std::vector<Vec2>& positions, const std::vector<Edge>& edges);

}  // namespace formsim
