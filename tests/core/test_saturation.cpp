// Saturation (eq. 3.21).
#include <gtest/gtest.h>

#include <limits>

#include "core/rng.hpp"
#include "core/saturation.hpp"

namespace formsim {
namespace {

TEST(Saturation, ComponentWiseClampsEachComponent) {
  Rng rng(10);
  for (int k = 0; k < 200; ++k) {
    const Vec2 u(rng.uniform(-5, 5), rng.uniform(-5, 5));
    const Vec2 s = saturate(u, 1.5, SaturationMode::ComponentWise);
    EXPECT_LE(std::abs(s.x()), 1.5);
    EXPECT_LE(std::abs(s.y()), 1.5);
    if (std::abs(u.x()) <= 1.5) {
      EXPECT_EQ(s.x(), u.x());
    }
    if (std::abs(u.y()) <= 1.5) {
      EXPECT_EQ(s.y(), u.y());
    }
  }
  EXPECT_EQ(saturate(Vec2(3, -0.5), 1.0, SaturationMode::ComponentWise), Vec2(1.0, -0.5));
  // Component-wise changes the direction and can exceed λ in norm.
  EXPECT_NEAR(saturate(Vec2(9, 9), 1.0, SaturationMode::ComponentWise).norm(), std::sqrt(2.0), 1e-15);
}

TEST(Saturation, NormBoundsAndKeepsDirection) {
  Rng rng(11);
  for (int k = 0; k < 200; ++k) {
    const Vec2 u(rng.uniform(-5, 5), rng.uniform(-5, 5));
    const Vec2 s = saturate(u, 1.5, SaturationMode::Norm);
    EXPECT_LE(s.norm(), 1.5 * (1 + 1e-15));
    if (u.norm() <= 1.5) {
      EXPECT_EQ(s, u);
    } else {
      EXPECT_NEAR(s.norm(), 1.5, 1e-14);
      EXPECT_NEAR(s.normalized().dot(u.normalized()), 1.0, 1e-14);
    }
  }
}

TEST(Saturation, NoneAndInfiniteLimitPassThrough) {
  const Vec2 u(100, -200);
  EXPECT_EQ(saturate(u, 1.0, SaturationMode::None), u);
  EXPECT_EQ(saturate(u, std::numeric_limits<double>::infinity(), SaturationMode::Norm), u);
  EXPECT_EQ(saturate(u, std::numeric_limits<double>::infinity(), SaturationMode::ComponentWise), u);
  EXPECT_EQ(saturate(Vec2::Zero(), 1.0, SaturationMode::Norm), Vec2::Zero());
}

}  // namespace
}  // namespace formsim
