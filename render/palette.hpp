#pragma once
// The renderer's named colours, so tests (and anyone composing figures) can compare
// pixels against them instead of hard-coded numbers.

#include <array>
#include <cstdint>

#include "render/scene.hpp"

namespace formsim::render::palette {

/// 8-bit RGBA as stored in an Image.
using Rgba8 = std::array<std::uint8_t, 4>;

/// Colour to 8-bit, rounding to nearest; channels are clamped to [0, 1] first.
Rgba8 toRgba8(Color c);

/// The same colour with every RGB channel multiplied by factor (>= 0; < 1 darkens), alpha kept.
Color shade(Color c, float factor);

/// The same colour with alpha replaced (in [0, 1]).
Color withAlpha(Color c, float alpha);

// Opaque colours of the picture's layers, bottom to top.
inline constexpr Color kBackground{0.961f, 0.965f, 0.945f};    // warm off-white
inline constexpr Color kGridMinor{0.914f, 0.922f, 0.898f};     // every grid step
inline constexpr Color kGridMajor{0.855f, 0.867f, 0.839f};     // every 10th grid step
inline constexpr Color kObstacleFill{0.278f, 0.333f, 0.412f};  // calm dark slate
inline constexpr Color kObstacleOutline{0.118f, 0.161f, 0.231f};
inline constexpr Color kWall{0.200f, 0.255f, 0.333f};
inline constexpr Color kLeaderFill{0.949f, 0.663f, 0.000f};     // gold: no group uses it
inline constexpr Color kLeaderOutline{0.361f, 0.239f, 0.000f};
inline constexpr Color kLeaderPath{0.706f, 0.502f, 0.000f, 0.75f};
inline constexpr Color kLink{0.200f, 0.255f, 0.333f, 0.35f};
inline constexpr Color kRay{0.941f, 0.549f, 0.000f, 0.30f};
inline constexpr Color kSensedPoint{0.910f, 0.349f, 0.047f};
inline constexpr Color kCollision{0.878f, 0.192f, 0.192f};      // red: no group uses it
inline constexpr Color kCollisionHalo{0.878f, 0.192f, 0.192f, 0.35f};
inline constexpr Color kFormationPlace{0.200f, 0.255f, 0.333f, 0.85f};
inline constexpr Color kHandleDot{1.0f, 1.0f, 1.0f};
inline constexpr Color kText{0.102f, 0.125f, 0.173f};
inline constexpr Color kTextPanel{1.0f, 1.0f, 1.0f, 0.80f};
inline constexpr Color kScaleBar{0.118f, 0.161f, 0.231f};

/// Number of distinct group colours before they repeat.
inline constexpr int kGroupCount = 8;

/// Chassis fill of a robot in group g (any int; negative groups wrap too).
/// Hues avoid the leader's gold and the collision red.
Color robot(int group);

/// Chassis outline and heading mark of a robot in group g: robot(g) darkened.
Color robotOutline(int group);

/// Wheels: the same near-black for every group.
inline constexpr Color kWheel{0.094f, 0.106f, 0.125f};

/// Trail of a robot in group g at its newest point (fades to transparent at the oldest).
Color trail(int group);

}  // namespace formsim::render::palette
