#pragma once
// Private to physics/: how formsim objects are tagged inside Box2D, and float/double
// conversions at the Box2D boundary. Not installed.

#include <box2d/box2d.h>

#include <cstdint>

#include "core/types.hpp"

namespace formsim::detail {

// Collision filter categories: robots collide with robots and obstacles; obstacles (static)
// only with robots. Ray casts use the obstacle bit to ignore robots.
inline constexpr std::uint16_t kRobotCategory = 0x0001;
inline constexpr std::uint16_t kObstacleCategory = 0x0002;

inline b2Filter robotFilter() {
  b2Filter f;
  f.categoryBits = kRobotCategory;
  f.maskBits = kRobotCategory | kObstacleCategory;
  return f;
}

inline b2Filter obstacleFilter() {
  b2Filter f;
  f.categoryBits = kObstacleCategory;
  f.maskBits = kRobotCategory;
  return f;
}

// A fixture's user data holds the index of its robot or obstacle; the kind is told by the
// fixture's category bits. Index + 1 is stored so that 0 (Box2D's default) means "untagged".
inline std::uintptr_t encodeIndex(int index) { return static_cast<std::uintptr_t>(index) + 1; }
inline int decodeIndex(std::uintptr_t pointer) { return static_cast<int>(pointer) - 1; }

inline bool isObstacle(const b2Fixture& f) { return (f.GetFilterData().categoryBits & kObstacleCategory) != 0; }
inline bool isRobot(const b2Fixture& f) { return (f.GetFilterData().categoryBits & kRobotCategory) != 0; }
// b2Fixture::GetUserData has no const overload in 2.4.1; reading it does not modify anything.
inline int tagIndex(const b2Fixture& f) { return decodeIndex(const_cast<b2Fixture&>(f).GetUserData().pointer); }

inline b2Vec2 toB2(const Vec2& v) { return b2Vec2(static_cast<float>(v.x()), static_cast<float>(v.y())); }
inline Vec2 toVec2(const b2Vec2& v) { return Vec2(static_cast<double>(v.x), static_cast<double>(v.y)); }

}  // namespace formsim::detail
