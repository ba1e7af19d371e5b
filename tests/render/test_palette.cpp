#include <gtest/gtest.h>

#include <set>

#include "render/palette.hpp"

namespace formsim::render {
namespace {

TEST(Palette, ToRgba8RoundsAndClamps) {
  EXPECT_EQ(palette::toRgba8({0.0f, 1.0f, 0.5f, 1.0f}), (palette::Rgba8{0, 255, 128, 255}));
  EXPECT_EQ(palette::toRgba8({-1.0f, 2.0f, 0.2f, 0.0f}), (palette::Rgba8{0, 255, 51, 0}));
}

TEST(Palette, GroupsWrapIncludingNegative) {
  EXPECT_EQ(palette::toRgba8(palette::robot(palette::kGroupCount)), palette::toRgba8(palette::robot(0)));
  EXPECT_EQ(palette::toRgba8(palette::robot(-1)),
            palette::toRgba8(palette::robot(palette::kGroupCount - 1)));
}

TEST(Palette, GroupColoursAreDistinctFromEachOtherAndFromLeaderAndCollision) {
  std::set<palette::Rgba8> seen;
  for (int g = 0; g < palette::kGroupCount; ++g) seen.insert(palette::toRgba8(palette::robot(g)));
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(palette::kGroupCount));
  EXPECT_FALSE(seen.count(palette::toRgba8(palette::kLeaderFill)));
  EXPECT_FALSE(seen.count(palette::toRgba8(palette::kCollision)));
  EXPECT_FALSE(seen.count(palette::toRgba8(palette::kBackground)));
  EXPECT_FALSE(seen.count(palette::toRgba8(palette::kObstacleFill)));
}

TEST(Palette, OutlineIsDarkerThanFill) {
  for (int g = 0; g < palette::kGroupCount; ++g) {
    const auto f = palette::toRgba8(palette::robot(g));
    const auto o = palette::toRgba8(palette::robotOutline(g));
    EXPECT_LT(int(o[0]) + o[1] + o[2], int(f[0]) + f[1] + f[2]) << "group " << g;
  }
}

}  // namespace
}  // namespace formsim::render
