// Formation quality measures on known inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/metrics.hpp"

namespace formsim {
namespace {

TEST(Metrics, FormationErrorIsRmsDistanceToPlaces) {
  const std::vector<Vec2> o{Vec2(1, 0), Vec2(-1, 0)};
  const Vec2 leader(5, 5);
  std::vector<Vec2> h{Vec2(6, 5) + Vec2(3, 4), Vec2(4, 5)};  // errors 5 and 0
  EXPECT_NEAR(formationError(h, leader, o), std::sqrt(25.0 / 2.0), 1e-12);
  h = {Vec2(6, 5), Vec2(4, 5)};
  EXPECT_NEAR(formationError(h, leader, o), 0.0, 1e-15);
  EXPECT_EQ(formationError({}, leader, {}), 0.0);
  EXPECT_THROW(formationError(h, leader, std::vector<Vec2>{Vec2(0, 0)}), std::invalid_argument);
}

TEST(Metrics, ShapeErrorIgnoresTranslation) {
  const std::vector<Vec2> o{Vec2(1, 0), Vec2(-1, 0), Vec2(0, 2)};
  std::vector<Vec2> h;
  for (const auto& q : o) h.push_back(q + Vec2(-3.65, 0.5));  // lagging, perfect shape
  EXPECT_GT(formationError(h, Vec2::Zero(), o), 3.0);
  EXPECT_NEAR(shapeError(h, o), 0.0, 1e-14);
  h[2] += Vec2(0, 3);  // one robot 3 m off: centroid moves by 1
  // residuals: (0,−1), (0,−1), (0, 2) → RMS √(6/3)
  EXPECT_NEAR(shapeError(h, o), std::sqrt(2.0), 1e-12);
}

TEST(Metrics, EdgeErrors) {
  const std::vector<Vec2> h{Vec2(0, 0), Vec2(3, 0), Vec2(0, 4)};
  const std::vector<Edge> e{{0, 1, 2.0}, {0, 2, 4.0}, {1, 2, 5.0}};  // errors 1, 0, 0
  EXPECT_NEAR(edgeDistanceError(h, e), std::sqrt(1.0 / 3.0), 1e-12);
  EXPECT_NEAR(maxRelativeEdgeError(h, e), 0.5, 1e-12);
  EXPECT_THROW(edgeDistanceError(h, {{0, 3, 1.0}}), std::invalid_argument);
  EXPECT_EQ(edgeDistanceError(h, {}), 0.0);
}

TEST(Metrics, FitPlacementRecoversRotationAndCentroid) {
  const std::vector<Vec2> o{Vec2(2, 0), Vec2(-1, 1), Vec2(-1, -1), Vec2(0, 3)};
  for (double angle : {0.0, 0.7, -2.5, 3.0}) {
    std::vector<Vec2> h;
    for (const auto& q : o) h.push_back(rotate(q, angle) + Vec2(10, -4));
    const PlacementFit fit = fitPlacement(h, o);
    EXPECT_NEAR(wrapAngle(fit.orientation - angle), 0.0, 1e-12);
    // centroid of o is (0, 0.75), rotated and translated
    EXPECT_LT((fit.centroid - (rotate(Vec2(0, 0.75), angle) + Vec2(10, -4))).norm(), 1e-12);
  }
}

TEST(Metrics, RotateAndWrap) {
  EXPECT_LT((rotate(Vec2(1, 0), std::numbers::pi / 2) - Vec2(0, 1)).norm(), 1e-15);
  EXPECT_NEAR(wrapAngle(3 * std::numbers::pi), std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrapAngle(-std::numbers::pi), std::numbers::pi, 1e-12);  // (−π, π]
  EXPECT_NEAR(wrapAngle(7.0), 7.0 - 2 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.1), -0.1, 1e-15);
}

}  // namespace
}  // namespace formsim
