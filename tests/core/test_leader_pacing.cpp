#include <gtest/gtest.h>

#include <vector>

#include "core/leader_pacing.hpp"

using namespace formsim;

TEST(LeaderPacing, FactorFollowsTheDocumentedLaw) {
  LeaderPacing p;
  p.enabled = true;
  p.slow_error = 1.0;
  p.stop_error = 3.0;
  EXPECT_DOUBLE_EQ(pacingFactor(p, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(pacingFactor(p, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(pacingFactor(p, 2.0), 0.5);   // halfway between slow and stop
  EXPECT_DOUBLE_EQ(pacingFactor(p, 2.5), 0.25);
  EXPECT_DOUBLE_EQ(pacingFactor(p, 3.0), 0.0);   // waits
  EXPECT_DOUBLE_EQ(pacingFactor(p, 10.0), 0.0);
  // Monotone non-increasing and continuous on a fine grid.
  double last = 1.0;
  for (double e = 0; e < 4; e += 1e-3) {
    const double f = pacingFactor(p, e);
    EXPECT_LE(f, last + 1e-15);
    EXPECT_LT(last - f, 1e-3);  // slope 0.5 per metre: steps of 0.5e-3
    last = f;
  }
  p.enabled = false;
  EXPECT_DOUBLE_EQ(pacingFactor(p, 10.0), 1.0);
}

TEST(LeaderPacing, LagIsTheCentroidOffsetNotTheShape) {
  const std::vector<Vec2> places{{0, 0}, {2, 0}, {0, 2}};
  // A pure translation by (−3, 4): lag 5.
  std::vector<Vec2> h;
  for (const Vec2& p : places) h.push_back(p + Vec2(-3, 4));
  EXPECT_NEAR(groupLag(h, places), 5.0, 1e-12);
  // A deformation that keeps the centroid (two robots squeezed together): no lag.
  std::vector<Vec2> squeezed{{1, 0}, {1, 0}, {0, 2}};
  EXPECT_NEAR(groupLag(squeezed, places), 0.0, 1e-12);
}
