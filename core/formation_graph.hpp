#pragma once
// Formation graphs (V_e, C, D) of thesis ch. 4 (docs/model.md §3).

#include <vector>

#include <Eigen/Core>

#include "core/formation.hpp"

namespace formsim {

/// One-way constraint: robot i aligns to robot j at desired distance d_ij [m] > 0.
struct Edge {
  int i = 0, j = 0;
  double distance = 0.0;
};

/// One edge per entry of J_i, in order (i ascending, then J_i's order), d_ij = ‖o_i − o_j‖.
/// Throws std::invalid_argument if the formation is invalid (validateFormation) or two
/// neighbours have coincident offsets (d_ij would be 0).
std::vector<Edge> edgesFromFormation(const Formation& formation);

/// (V_e, C, D) of ch. 4, with the virtual vertex v_∞ as padding.
struct FormationGraph {
  int n = 0;       ///< robots
  int degree = 0;  ///< deg(G) = max_i |J_i| (out-degree)
  Eigen::MatrixXi C;  ///< degree × n: column i lists the j robot i aligns to (edge order), −1 for v_∞
  Eigen::MatrixXd D;  ///< degree × n: d_ij [m], or NaN (the placeholder b) where C is −1
};

/// Throws std::invalid_argument for n < 0, an index out of [0, n), a self-loop, a repeated
/// (i, j) or a distance that is not finite and > 0.
FormationGraph makeFormationGraph(int n, const std::vector<Edge>& edges);

/// The edges of robot i as (neighbour, distance) lists read back from the graph, in C's
/// order (skipping v_∞). Convenience for runners building GraphObservation.
std::vector<Edge> edgesOf(const FormationGraph& graph, int i);

}  // namespace formsim
