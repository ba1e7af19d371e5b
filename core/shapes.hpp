#pragma once
// Parametric formation shapes. All offsets are in the leader frame (+x = travel direction)
// and are centred: their centroid is at the leader, so the leader sits in the middle of
// the formation (a formation error of 0 means the robots' centroid is on the leader).
//
// Layouts (s = spacing, the distance between neighbouring robots):
//  Diamond  rows across the travel direction of 1, 2, …, k, …, 2, 1 robots (n = k², a
//           rhombus) or 1, 2, …, k, k, …, 2, 1 (n = k(k+1), an elongated diamond). Rows of
//           different size sit on a triangular lattice (row step s√3/2, so diagonal
//           neighbours are s apart); the two equal middle rows of the elongated form are
//           s apart. Allowed n: 4, 6, 9, 12, 16, 20, 25, 30, … (k >= 2). The thesis's
//           6-robot diamond (Fig. 5.1) is the elongated k = 2: apex, pair, pair, apex.
//  Line     n >= 2 robots s apart, across the travel direction (abreast, along y) by
//           default, or along it (a column, along x) with ShapeParams::column = true.
//  Triangle apex at the front, rows of 1, 2, 3, … on a triangular lattice (row step
//           s√3/2). Any n >= 3: when n is not triangular the last (rear) row is partly
//           filled, its robots on lattice sites centred in the row.
//  Circle   n >= 3 on a ring, robot 0 at the front (+x), counter-clockwise. Radius
//           ShapeParams::radius, or when 0 the radius giving neighbour chord s:
//           R = s / (2 sin(π/n)).
//  V        apex at the front (leader side), two arms trailing backward at half-angle
//           v_angle from −x, robots s apart along each arm. n >= 3; robot 0 is the apex,
//           then alternating left (+y) and right arms; for even n the left arm has one
//           robot more.
//  Square   perimeter of a square: n a multiple of 4, n >= 4, n/4 robots per side, s apart
//           along the perimeter (side length s n/4), counter-clockwise. (A filled square
//           is Grid with columns = √n.)
//  Grid     filled rectangular grid, `columns` across the travel direction (0 → ⌈√n⌉),
//           rows s apart backward; n >= 1; the last (rear) row may be partly filled, on
//           lattice sites centred in the row.

#include <vector>

#include "core/formation.hpp"
#include "core/types.hpp"

namespace formsim {

enum class ShapeKind { Diamond, Line, Triangle, Circle, V, Square, Grid };

struct ShapeParams {
  ShapeKind kind = ShapeKind::Circle;
  int count = 0;          ///< number of robots; allowed values depend on the kind (above)
  double spacing = 2.0;   ///< [m] neighbour distance, > 0
  double radius = 0.0;    ///< circle radius [m], >= 0; 0 → derived from spacing
  double v_angle = 0.7853981633974483;  ///< V half-angle [rad] in (0, π/2)
  int columns = 0;        ///< grid: >= 0; 0 → ⌈√count⌉
  bool column = false;    ///< line: false → abreast (across travel), true → column (along travel)
};

/// The offsets of the shape and its defaultNeighbors. Throws std::invalid_argument when a
/// parameter is out of range or the count does not fit the shape (the message says why
/// and which counts are allowed).
Formation makeShape(const ShapeParams& params);

/// Default neighbour sets J_i, always both directions (j ∈ J_i ⇔ i ∈ J_j) and connected for
/// offsets produced by makeShape:
///  Line     chain, in order along the line's principal axis.
///  Circle, Square  ring, in order of the angle about the centroid.
///  V        each arm a chain from the apex (the point furthest forward, +x): arms split by
///           the side (±y) of the apex, ordered by distance from it.
///  Diamond, Triangle, Grid  lattice neighbours: every pair whose distance is within
///           1e-6 relative of the smallest pairwise distance. Triangle and the rhombic
///           Diamond (n = k²) are then triangulated, hence rigid; the elongated Diamond's
///           middle band of squares and the Grid (4-neighbours) are not: use
///           rigidNeighbors for the graph controller.
/// Empty or single offsets → empty lists / one empty list.
std::vector<std::vector<int>> defaultNeighbors(const std::vector<Vec2>& offsets, ShapeKind kind);

/// A minimally rigid neighbour graph for the graph controller (2n − 3 undirected edges for
/// n >= 2 in generic position, both directions): pairs taken shortest first (ties by
/// index), each kept when it raises the rank of the rigidity matrix. Deterministic.
/// Collinear offsets (a Line) cannot be infinitesimally rigid in the plane; the result is
/// then the chain of n − 1 edges (as rigid as the positions allow).
/// At most kMaxRigidNeighborsRobots offsets (its greedy rank test is O(n^3) in time and O(n^2)
/// in memory: 250 robots took 1 s, 500 took 8 s, and 10 times that under the sanitizers, which
/// the fuzzer counts as a hang); throws std::invalid_argument above it.
inline constexpr int kMaxRigidNeighborsRobots = 150;
std::vector<std::vector<int>> rigidNeighbors(const std::vector<Vec2>& offsets);

}  // namespace formsim
