#include "render/palette.hpp"

#include <algorithm>
#include <cmath>

namespace formsim::render::palette {

namespace {

std::uint8_t to8(float v) {
  const float c = std::clamp(v, 0.0f, 1.0f);
  return static_cast<std::uint8_t>(std::lround(c * 255.0f));
}

// A muted qualitative set (after Tableau 10), without yellow/orange (the leader) and
// red (collisions), so neither can be mistaken for a group.
constexpr Color kGroups[kGroupCount] = {
    {0.306f, 0.475f, 0.655f},  // blue
    {0.349f, 0.631f, 0.310f},  // green
    {0.690f, 0.478f, 0.631f},  // purple
    {0.463f, 0.718f, 0.698f},  // teal
    {0.612f, 0.459f, 0.373f},  // brown
    {1.000f, 0.616f, 0.655f},  // pink
    {0.561f, 0.604f, 0.235f},  // olive
    {0.424f, 0.482f, 0.816f},  // periwinkle
};

}  // namespace

Rgba8 toRgba8(Color c) { return {to8(c.r), to8(c.g), to8(c.b), to8(c.a)}; }

Color shade(Color c, float factor) {
  return {c.r * factor, c.g * factor, c.b * factor, c.a};
}

Color withAlpha(Color c, float alpha) { return {c.r, c.g, c.b, alpha}; }

Color robot(int group) {
  const int i = ((group % kGroupCount) + kGroupCount) % kGroupCount;
  return kGroups[i];
}

Color robotOutline(int group) { return shade(robot(group), 0.55f); }

Color trail(int group) { return withAlpha(shade(robot(group), 0.9f), 0.6f); }

}  // namespace formsim::render::palette
