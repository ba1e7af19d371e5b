#pragma once
// A formation: desired offsets from the virtual leader and the fixed neighbour sets J_i.

#include <cstddef>
#include <vector>

#include "core/types.hpp"

namespace formsim {

struct Formation {
  /// o_i [m] from the virtual leader, in the leader frame (+x = direction of travel, +y to
  /// its left). For world-fixed formations the runner uses the same numbers as world
  /// offsets. Shapes from makeShape have their centroid at the leader (Σ o_i = 0).
  std::vector<Vec2> offsets;
  /// J_i: robot i aligns to each j in neighbors[i] (one-way, fixed for the run).
  /// Either empty (no neighbours at all) or of size offsets.size().
  std::vector<std::vector<int>> neighbors;
  std::size_t size() const;
};

/// Throws std::invalid_argument (with the robot and entry named) when: neighbors is neither
/// empty nor of the offsets' size, an index is out of range, i lists itself, or i lists
/// the same j twice.
void validateFormation(const Formation& formation);

/// True when the undirected graph of the neighbour sets (edge i–j if j ∈ J_i or i ∈ J_j)
/// is connected. n <= 1 counts as connected.
bool isConnected(const std::vector<std::vector<int>>& neighbors);

/// The formation's offsets rotated by `angle` [rad] (e.g. leader frame → world frame with
/// the leader's heading).
std::vector<Vec2> rotatedOffsets(const Formation& formation, double angle);

}  // namespace formsim
