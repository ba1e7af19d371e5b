// Formation-graph controller (eq. 4.9–4.11).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/graph_controller.hpp"
#include "core/rng.hpp"

namespace formsim {
namespace {

TEST(GraphController, SigmaIsBoundedAndLinearNearZero) {
  EXPECT_EQ(sigma(0.0), 0.0);
  EXPECT_NEAR(sigma(1e-4), 1e-4, 1e-12);
  EXPECT_NEAR(sigma(3.0), 3.0 / std::sqrt(10.0), 1e-15);
  EXPECT_LT(std::abs(sigma(1e3)), 1.0);
  EXPECT_LE(std::abs(sigma(1e8)), 1.0);  // rounds to 1 in double precision
  EXPECT_NEAR(sigma(-1e8), -1.0, 1e-12);
  const Vec2 y(3, 4);
  EXPECT_LT((sigma(y) - y / std::sqrt(26.0)).norm(), 1e-15);
}

TEST(GraphController, MatchesEquation49) {
  GraphGains g;
  g.u_max = 2.0;
  g.lambda1 = 0.7;
  const std::vector<Vec2> hj{Vec2(3, 0), Vec2(0, -1)};
  const std::vector<double> d{2.0, 2.0};
  GraphObservation obs;
  obs.p_WH = Vec2::Zero();
  obs.v_WH = Vec2(0.5, 0.5);
  obs.neighbor_p_WH = hj;
  obs.desired_distance = d;
  const GraphTerms t = graphControl(obs, g);
  // Neighbour 0: too far by 1 → pulled toward +x; neighbour 1: too near by 1 → pushed to +y.
  const Vec2 s = (sigma(1.0) * Vec2(1, 0) + sigma(-1.0) * Vec2(0, -1)) / 2.0;
  EXPECT_LT((t.structural - 2.0 * 0.7 * s).norm(), 1e-15);
  EXPECT_LT((t.damping + 2.0 * 0.3 * sigma(obs.v_WH)).norm(), 1e-15);
  EXPECT_EQ(t.f_rr, Vec2::Zero());
  EXPECT_LT((t.u - (t.structural + t.damping)).norm(), 1e-15);
}

TEST(GraphController, ZeroAtDesiredDistancesAtRest) {
  GraphGains g;
  const std::vector<Vec2> hj{Vec2(2, 0), Vec2(-1, std::sqrt(3.0)), Vec2(0, -5)};
  const std::vector<double> d{2.0, 2.0, 5.0};
  GraphObservation obs;
  obs.neighbor_p_WH = hj;
  obs.desired_distance = d;
  EXPECT_LT(graphControl(obs, g).u.norm(), 1e-15);
}

TEST(GraphController, BoundedByUMaxForRandomInputs) {
  Rng rng(99);
  for (int k = 0; k < 3000; ++k) {
    GraphGains g;
    g.u_max = rng.uniform(0.1, 3.0);
    g.lambda1 = rng.uniform(0.01, 0.99);
    if (k % 2 == 1) {  // avoidance on, with weights large enough to matter
      g.k_rr = rng.uniform(0.0, 20.0);
      g.robot_avoid_radius = rng.uniform(0.5, 5.0);
    }
    std::vector<Vec2> hj, near;
    std::vector<double> d;
    const int nj = static_cast<int>(rng.uniform(0, 6));
    for (int j = 0; j < nj; ++j) {
      hj.emplace_back(rng.uniform(-50, 50), rng.uniform(-50, 50));
      d.push_back(rng.uniform(0.5, 30.0));
    }
    for (int j = 0; j < 4; ++j) near.emplace_back(rng.uniform(-3, 3), rng.uniform(-3, 3));
    GraphObservation obs;
    obs.p_WH = Vec2(rng.uniform(-2, 2), rng.uniform(-2, 2));
    obs.v_WH = Vec2(rng.uniform(-100, 100), rng.uniform(-100, 100));
    obs.neighbor_p_WH = hj;
    obs.desired_distance = d;
    obs.nearby_robot_p_WH = near;
    const GraphTerms t = graphControl(obs, g);
    ASSERT_TRUE(t.u.allFinite());
    EXPECT_LE(t.u.norm(), g.u_max * (1 + 1e-12)) << k;
    EXPECT_LT((t.u - (t.structural + t.damping + t.f_rr)).norm(), 1e-12);
  }
}

TEST(GraphController, AvoidancePushesAwayAndStaysBounded) {
  GraphGains g;
  g.k_rr = 100.0;
  g.robot_avoid_radius = 2.0;
  GraphObservation obs;
  const std::vector<Vec2> near{Vec2(0.1, 0.0)};
  obs.nearby_robot_p_WH = near;
  const GraphTerms t = graphControl(obs, g);
  EXPECT_LT(t.f_rr.x(), 0.0);
  EXPECT_NEAR(t.u.norm(), g.u_max * g.lambda1, 1e-12);  // clipped to the structural share
  // Outside the radius: nothing.
  const std::vector<Vec2> far{Vec2(2.5, 0.0)};
  obs.nearby_robot_p_WH = far;
  EXPECT_EQ(graphControl(obs, g).u, Vec2::Zero());
}

TEST(GraphController, CoincidentNeighbourContributesZero) {
  GraphGains g;
  const std::vector<Vec2> hj{Vec2(0, 0), Vec2(3, 0)};
  const std::vector<double> d{1.0, 2.0};
  GraphObservation obs;
  obs.neighbor_p_WH = hj;
  obs.desired_distance = d;
  const GraphTerms t = graphControl(obs, g);
  ASSERT_TRUE(t.u.allFinite());
  EXPECT_LT((t.structural - g.u_max * g.lambda1 * sigma(1.0) / 2.0 * Vec2(1, 0)).norm(), 1e-15);
}

TEST(GraphController, GainValidation) {
  GraphGains g;
  EXPECT_NO_THROW(validateGraphGains(g));
  g.lambda1 = 1.0;
  EXPECT_THROW(validateGraphGains(g), std::invalid_argument);
  g = GraphGains{};
  g.u_max = 0.0;
  EXPECT_THROW(validateGraphGains(g), std::invalid_argument);
  g = GraphGains{};
  g.k_rr = -1.0;
  EXPECT_THROW(validateGraphGains(g), std::invalid_argument);
}

}  // namespace
}  // namespace formsim
