#pragma once
// Infinitesimal rigidity of a 2-D distance-constraint graph (docs/model.md §3: a unique
// shape needs 2n − 3 independent distance constraints; the thesis names but does not check it).

#include <vector>

#include "core/formation_graph.hpp"
#include "core/types.hpp"

namespace formsim {

/// The most robots whose rigidity checkRigidity decides: its dense rank is O(n^3) in time and
/// O(n^2) in memory (1,000 robots: about 5 s and 0.2 GB; 10,000 would take 18 GB), so validation
/// stays well under a second, also under the sanitizers.
inline constexpr int kMaxRigidityCheckRobots = 300;

struct RigidityReport {
  bool checked = true;  ///< false above kMaxRigidityCheckRobots: nothing was decided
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
/// Above kMaxRigidityCheckRobots robots it returns checked = false (rigid = false, rank 0).
RigidityReport checkRigidity(const std::vector<Vec2>& positions, const std::vector<Edge>& edges);

}  // namespace formsim
