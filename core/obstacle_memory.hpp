#pragma once
// A robot's memory of the obstacle surface points its rays have hit (controller.safety.memory,
// docs/safety.md §5), kept in the world frame for a bounded time and space.
//
// Why: the safety layer's guarantee (core/backup_invariant.hpp) covers the points a robot
// knows. Rays are K directions, so the end of a thin wall seen edge-on, or a corner, falls
// between two rays for most headings: hit at one step, missed at the next, touched at the
// third. The memory keeps every hit for `duration` seconds, so a point seen once is still kept
// clear of while the robot passes it.
//
// Bounded: a hit replaces an older one in the same kCell × kCell cell of the world (the newest
// point is kept, as measured); points older than `duration`, or farther than `radius` from
// the handle point (beyond any braking distance the layer allows), are forgotten; at most
// kMaxPoints per robot, the oldest forgotten first. Per robot, from its own hits only: no
// shared state, so the order of robots or threads changes nothing. Deterministic: the points
// are kept in cell order.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.hpp"

namespace formsim {

class ObstacleMemory {
 public:
  static constexpr double kCell = 0.02;               ///< [m] the resolution: one point per cell
  static constexpr std::size_t kMaxPoints = 2048;     ///< per robot

  /// At time t [s]: forgets points seen more than `duration` [s] ago (≥ 0) or farther than
  /// `radius` [m] (> 0) from p_WH, then remembers `hits` (seen at t; coordinates finite and
  /// within ±1e7 m, the cells' range).
  void update(double t, const Vec2& p_WH, std::span<const RayHitPoint> hits, double duration, double radius);

  /// The remembered points [m], in cell order.
  std::span<const Vec2> points() const { return points_; }

  void clear();

 private:
  struct Entry {
    std::int64_t key = 0;
    Vec2 p_W = Vec2::Zero();
    double t = 0.0;
  };
  std::vector<Entry> entries_;  ///< sorted by key
  std::vector<Vec2> points_;    ///< entries_' points, for points()
};

}  // namespace formsim
