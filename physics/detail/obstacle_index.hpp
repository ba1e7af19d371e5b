#pragma once
// Private to physics/: a bounding-volume tree of the static obstacle fixtures only, for the
// range sensors' broadphase query. Not installed.
//
// Why not b2World::QueryAABB: the world's broadphase also holds every robot, and in a dense
// swarm a sensor's query box contains dozens of robot proxies that would be visited and
// rejected on every query (measured: 1,000 robots in a 1.2 m grid, 16 rays, 3 m range, the
// world query took most of the sensing time). Obstacles are static, so their tree is built
// once and never changes; querying it is const and thread-safe (b2DynamicTree::Query keeps
// its traversal stack on the caller's stack).

#include <box2d/box2d.h>

#include <vector>

namespace formsim::detail {

/// One child shape of an obstacle fixture (an edge, polygon or circle has exactly one).
struct ObstacleChild {
  const b2Fixture* fixture = nullptr;
  int child = 0;
  int obstacle = -1;  ///< obstacle index
};

class ObstacleIndex {
 public:
  /// Indexes every obstacle fixture (by its filter category) of the world's static bodies,
  /// with the AABB of each child. The world's obstacles must not change afterwards.
  explicit ObstacleIndex(const b2World& world);
  ObstacleIndex(const ObstacleIndex&) = delete;
  ObstacleIndex& operator=(const ObstacleIndex&) = delete;

  /// Appends to `out` (cleared first) the children whose (slightly fattened) box overlaps
  /// `box`, in the tree's deterministic traversal order.
  void query(const b2AABB& box, std::vector<const ObstacleChild*>& out) const;

  bool empty() const { return children_.empty(); }

 private:
  std::vector<ObstacleChild> children_;  // fixed after construction: the tree points into it
  b2DynamicTree tree_;
};

}  // namespace formsim::detail
