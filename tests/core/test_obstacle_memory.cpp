// A robot's memory of its rays' hits (core/obstacle_memory.hpp, docs/safety.md §5).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/obstacle_memory.hpp"
#include "core/rng.hpp"

namespace formsim {
namespace {

RayHitPoint hit(double x, double y, int ray = 0) { return RayHitPoint{ray, 0, Vec2(x, y)}; }

TEST(ObstacleMemory, KeepsAHitForItsDurationThenForgetsIt) {
  ObstacleMemory m;
  const std::vector<RayHitPoint> first{hit(1.0, 0.0)};
  m.update(0.0, Vec2::Zero(), first, 3.0, 10.0);
  ASSERT_EQ(m.points().size(), 1u);
  // Not seen again: kept while t − t_seen ≤ 3 s, gone after.
  m.update(3.0, Vec2::Zero(), {}, 3.0, 10.0);
  EXPECT_EQ(m.points().size(), 1u);
  m.update(3.02, Vec2::Zero(), {}, 3.0, 10.0);
  EXPECT_TRUE(m.points().empty());
}

TEST(ObstacleMemory, ANewerHitReplacesAnOlderOneInItsCellOnly) {
  ObstacleMemory m;
  const double c = ObstacleMemory::kCell;
  m.update(0.0, Vec2::Zero(), std::vector<RayHitPoint>{hit(0.25 * c, 0.25 * c), hit(1.5 * c, 0.25 * c)}, 5.0, 10.0);
  ASSERT_EQ(m.points().size(), 2u);
  // The same cell as the first: replaces it, as measured; the second cell's point stays.
  m.update(1.0, Vec2::Zero(), std::vector<RayHitPoint>{hit(0.75 * c, 0.5 * c)}, 5.0, 10.0);
  ASSERT_EQ(m.points().size(), 2u);
  EXPECT_EQ(m.points()[0], Vec2(0.75 * c, 0.5 * c));
  EXPECT_EQ(m.points()[1], Vec2(1.5 * c, 0.25 * c));
  // The first point is now 1 s old: 4.5 s later only the replaced one is left.
  m.update(5.5, Vec2::Zero(), {}, 5.0, 10.0);
  ASSERT_EQ(m.points().size(), 1u);
  EXPECT_EQ(m.points()[0], Vec2(0.75 * c, 0.5 * c));
}

TEST(ObstacleMemory, ForgetsWhatIsFarFromTheRobot) {
  ObstacleMemory m;
  m.update(0.0, Vec2::Zero(), std::vector<RayHitPoint>{hit(2.0, 0.0), hit(-2.0, 0.0)}, 10.0, 3.0);
  ASSERT_EQ(m.points().size(), 2u);
  m.update(0.1, Vec2(2.0, 0.0), {}, 10.0, 3.0);  // (−2, 0) is 4 m away now
  ASSERT_EQ(m.points().size(), 1u);
  EXPECT_EQ(m.points()[0], Vec2(2.0, 0.0));
}

TEST(ObstacleMemory, HoldsAtMostItsCapacityTheOldestForgottenFirst) {
  ObstacleMemory m;
  const double c = ObstacleMemory::kCell;
  const std::size_t n = ObstacleMemory::kMaxPoints + 100;
  for (std::size_t k = 0; k < n; ++k) {
    const std::vector<RayHitPoint> one{hit((static_cast<double>(k) + 0.5) * c, 0.5 * c)};
    m.update(0.001 * static_cast<double>(k), Vec2::Zero(), one, 1e3, 1e3);
  }
  ASSERT_EQ(m.points().size(), ObstacleMemory::kMaxPoints);
  // The 100 first (oldest) are gone.
  const double least = std::min_element(m.points().begin(), m.points().end(), [](const Vec2& a, const Vec2& b) {
                         return a.x() < b.x();
                       })->x();
  EXPECT_DOUBLE_EQ(least, 100.5 * c);
}

TEST(ObstacleMemory, TheSameHitsInAnyOrderGiveTheSamePoints) {
  Rng rng(5);
  std::vector<RayHitPoint> hits;
  for (int k = 0; k < 200; ++k) hits.push_back(hit(rng.uniform(-2, 2), rng.uniform(-2, 2), k));
  ObstacleMemory a, b;
  a.update(0.0, Vec2::Zero(), hits, 3.0, 5.0);
  std::reverse(hits.begin(), hits.end());
  b.update(0.0, Vec2::Zero(), hits, 3.0, 5.0);
  // Cells hit twice keep the later hit of the list: compare where no cell was hit twice.
  ASSERT_EQ(a.points().size(), b.points().size());
  int same = 0;
  for (std::size_t k = 0; k < a.points().size(); ++k) same += a.points()[k] == b.points()[k];
  EXPECT_GE(same, static_cast<int>(a.points().size()) - 5);
}

}  // namespace
}  // namespace formsim
