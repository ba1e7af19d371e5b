#pragma once
// The virtual leader: a point moving along a polyline at constant speed.

#include <vector>

#include "core/types.hpp"

namespace formsim {

struct LeaderPath {
  std::vector<Vec2> waypoints;  ///< [m], >= 1; one point = stationary leader
  double speed = 0.0;           ///< [m/s] >= 0
  double start_time = 0.0;      ///< [s] the leader waits at the first waypoint until then
};

struct LeaderSample {
  Vec2 p_WVL = Vec2::Zero();  ///< position [m]
  Vec2 v_WVL = Vec2::Zero();  ///< velocity [m/s]
  Vec2 a_WVL = Vec2::Zero();  ///< acceleration [m/s²]: always zero, see sampleLeader
  double heading = 0.0;       ///< current segment's direction [rad]
  double s = 0.0;             ///< arc length travelled [m]
};

/// Total polyline length [m] (0 for one waypoint).
double pathLength(const LeaderPath& path);

/// The leader at time t [s]: waits at waypoint 0 until start_time (velocity 0), then moves
/// at `speed` along the segments, and stops at the last waypoint (velocity 0 from the
/// moment it arrives). Velocity is piecewise constant, so the acceleration is zero on
/// every segment; the velocity jumps at corners, start and stop are not represented (they
/// are impulses), so a_WVL is always zero. Heading: the current segment's direction (the
/// first segment's while waiting, the last segment's when stopped; +x for a single point).
/// Zero-length segments (repeated waypoints) are skipped. Throws std::invalid_argument for
/// no waypoints or a negative or non-finite speed.
LeaderSample sampleLeader(const LeaderPath& path, double t);

/// The leader at arc length s [m] (clamped to [0, pathLength]) moving at `speed` [m/s] >= 0
/// (velocity = speed × segment direction, zero at the end of the path). For a paced leader
/// that advances s itself. Same conventions as sampleLeader.
LeaderSample sampleAtArcLength(const LeaderPath& path, double s, double speed);

}  // namespace formsim
