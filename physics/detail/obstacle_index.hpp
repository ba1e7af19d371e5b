#pragma once
// Private to physics/: a spatial index of the static obstacle fixtures only, for the range
// sensors' broadphase query. Not installed.
//
// Why not b2World::QueryAABB: the world's broadphase also holds every robot, and in a dense
// swarm a sensor's query box contains dozens of robot proxies that would be visited and
// rejected on every query (measured: 1,000 robots in a 1.2 m grid, 16 rays, 3 m range, the
// world query took most of the sensing time).
//
// Why a grid and not only a b2DynamicTree: obstacles are static and every sensor asks the
// same question, "which obstacles are within my range R of my position p". Each obstacle
// child is listed, once and for all, in every cell of a uniform grid that its (fat) box grown
// by the largest R touches, so that question is answered by the one cell that holds p: no
// tree descent, no duplicates, candidates in a fixed order. (Profile, 1,000 robots: the tree
// query was 13 % of a whole step, docs/performance.md.) Boxes larger than R, which no sensor
// asks for, go to a b2DynamicTree of the same children. Both are built once and queried
// const, so they are thread-safe.

#include <box2d/box2d.h>

#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace formsim::detail {

/// One child shape of an obstacle fixture (an edge, polygon or circle has exactly one).
/// The fixture's shape, its body's transform and the child's tight AABB are copied here so
/// that a sensor reaches them without following the fixture and body pointers (cache misses
/// that were most of the sensing time at 10,000 robots, docs/performance.md).
struct ObstacleChild {
  const b2Shape* shape = nullptr;  ///< the fixture's shape
  b2Transform xf;                  ///< the fixture's body transform (static: fixed)
  b2AABB aabb;                     ///< the child's tight AABB in the world
  /// A circle around the AABB, grown a little for float rounding: a ray that misses it
  /// misses the shape (the sensors' culling, physics_world.cpp). Fixed, so computed once.
  Vec2 bound_centre = Vec2::Zero();  ///< [m]
  double bound_radius = 0.0;         ///< [m]
  int child = 0;
  int obstacle = -1;  ///< obstacle index
};

class ObstacleIndex {
 public:
  /// Indexes every obstacle fixture (by its filter category) of the world's static bodies,
  /// with the AABB of each child, ordered by obstacle index and then creation order.
  /// `reach` [m] >= 0 is the largest half-size of a query box that the grid answers (the
  /// largest sensor range); larger boxes are answered by the tree. The world's obstacles
  /// must not change afterwards.
  ObstacleIndex(const b2World& world, double reach);
  ObstacleIndex(const ObstacleIndex&) = delete;
  ObstacleIndex& operator=(const ObstacleIndex&) = delete;

  /// Appends to `out` (cleared first) the children whose fat box (the child's AABB grown by
  /// b2_aabbExtension, as Box2D's broadphase has it) overlaps `box`. For a box of half-size
  /// <= reach the order is ascending child order; otherwise the tree's traversal order. A
  /// box with a non-finite coordinate finds nothing.
  /// Both are deterministic.
  void query(const b2AABB& box, std::vector<const ObstacleChild*>& out) const;

  bool empty() const { return children_.empty(); }
  std::size_t childCount() const { return children_.size(); }

 private:
  struct FatBox {
    float lx, ly, ux, uy;
  };
  bool buildGrid(double reach);
  void queryTree(const b2AABB& box, std::vector<const ObstacleChild*>& out) const;

  std::vector<ObstacleChild> children_;  // fixed after construction: the tree points into it
  std::vector<FatBox> fat_;              // fat_[c]: children_[c]'s fat box
  b2DynamicTree tree_;

  // The grid: cell (x, y) lists cell_items_[cell_begin_[y * w + x] .. cell_begin_[.. + 1]).
  double reach_ = 0.0;
  double lo_x_ = 0.0, lo_y_ = 0.0, cell_ = 1.0;
  int w_ = 0, h_ = 0;
  std::vector<std::uint32_t> cell_begin_;
  std::vector<std::uint32_t> cell_items_;
};

}  // namespace formsim::detail
