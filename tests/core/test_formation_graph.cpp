// Formation graphs (V_e, C, D) and rigidity.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/formation_graph.hpp"
#include "core/rigidity.hpp"
#include "core/shapes.hpp"

namespace formsim {
namespace {

TEST(FormationGraph, MatricesWithVirtualVertexPadding) {
  const std::vector<Edge> edges{{0, 1, 2.0}, {0, 2, 3.0}, {2, 1, 1.5}};
  const FormationGraph g = makeFormationGraph(3, edges);
  EXPECT_EQ(g.n, 3);
  EXPECT_EQ(g.degree, 2);
  ASSERT_EQ(g.C.rows(), 2);
  ASSERT_EQ(g.C.cols(), 3);
  EXPECT_EQ(g.C(0, 0), 1);
  EXPECT_EQ(g.C(1, 0), 2);
  EXPECT_EQ(g.C(0, 1), -1);
  EXPECT_EQ(g.C(1, 1), -1);
  EXPECT_EQ(g.C(0, 2), 1);
  EXPECT_EQ(g.C(1, 2), -1);
  EXPECT_EQ(g.D(0, 0), 2.0);
  EXPECT_EQ(g.D(1, 0), 3.0);
  EXPECT_EQ(g.D(0, 2), 1.5);
  EXPECT_TRUE(std::isnan(g.D(0, 1)));
  EXPECT_TRUE(std::isnan(g.D(1, 2)));
  const auto e2 = edgesOf(g, 2);
  ASSERT_EQ(e2.size(), 1u);
  EXPECT_EQ(e2[0].j, 1);
  EXPECT_EQ(e2[0].distance, 1.5);
}

TEST(FormationGraph, RejectsBadEdges) {
  EXPECT_THROW(makeFormationGraph(2, {{0, 2, 1.0}}), std::invalid_argument);
  EXPECT_THROW(makeFormationGraph(2, {{1, 1, 1.0}}), std::invalid_argument);
  EXPECT_THROW(makeFormationGraph(2, {{0, 1, 1.0}, {0, 1, 2.0}}), std::invalid_argument);
  EXPECT_THROW(makeFormationGraph(2, {{0, 1, 0.0}}), std::invalid_argument);
  EXPECT_NO_THROW(makeFormationGraph(2, {{0, 1, 1.0}, {1, 0, 1.0}}));  // one-way edges both ways
  const FormationGraph empty = makeFormationGraph(3, {});
  EXPECT_EQ(empty.degree, 0);
}

TEST(FormationGraph, EdgesFromFormation) {
  Formation f;
  f.offsets = {Vec2(0, 0), Vec2(3, 4), Vec2(0, 1)};
  f.neighbors = {{1, 2}, {}, {0}};
  const auto e = edgesFromFormation(f);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].i, 0);
  EXPECT_EQ(e[0].j, 1);
  EXPECT_DOUBLE_EQ(e[0].distance, 5.0);
  EXPECT_DOUBLE_EQ(e[2].distance, 1.0);
  f.offsets[2] = f.offsets[0];
  EXPECT_THROW(edgesFromFormation(f), std::invalid_argument);
}

TEST(Rigidity, TriangleIsRigid) {
  const std::vector<Vec2> p{Vec2(0, 0), Vec2(1, 0), Vec2(0.5, 0.8)};
  const RigidityReport r = checkRigidity(p, {{0, 1, 1}, {1, 2, 1}, {2, 0, 1}});
  EXPECT_TRUE(r.rigid);
  EXPECT_EQ(r.rank, 3);
  EXPECT_EQ(r.required, 3);
  EXPECT_EQ(r.missing, 0);
}

TEST(Rigidity, SquareCycleNeedsADiagonal) {
  const std::vector<Vec2> p{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  std::vector<Edge> e{{0, 1, 1}, {1, 2, 1}, {2, 3, 1}, {3, 0, 1}};
  RigidityReport r = checkRigidity(p, e);
  EXPECT_FALSE(r.rigid);
  EXPECT_EQ(r.required, 5);
  EXPECT_EQ(r.rank, 4);
  EXPECT_EQ(r.missing, 1);
  e.push_back({0, 2, std::sqrt(2.0)});
  r = checkRigidity(p, e);
  EXPECT_TRUE(r.rigid);
  EXPECT_EQ(r.missing, 0);
  // Direction and duplicates do not matter.
  e.push_back({2, 0, std::sqrt(2.0)});
  EXPECT_EQ(checkRigidity(p, e).rank, 5);
}

// Bounded work (issue 26): above its limit checkRigidity decides nothing (it took 18.5 GB at
// 10,000 robots and threw bad_alloc at 100,000), and rigidNeighbors refuses.
TEST(Rigidity, LargeGraphsAreNotCheckedAndNotMadeRigid) {
  const int n = kMaxRigidityCheckRobots + 1;
  std::vector<Vec2> p;
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i) p.emplace_back(i % 40, i / 40);
  for (int i = 0; i + 1 < n; ++i) edges.push_back({i, i + 1, 1.0});
  const RigidityReport r = checkRigidity(p, edges);
  EXPECT_FALSE(r.checked);
  EXPECT_FALSE(r.rigid);
  EXPECT_EQ(r.required, 2 * n - 3);
  std::vector<Vec2> many(static_cast<std::size_t>(kMaxRigidNeighborsRobots) + 1);
  for (std::size_t i = 0; i < many.size(); ++i) many[i] = Vec2(static_cast<double>(i % 30), static_cast<double>(i / 30));
  EXPECT_THROW(rigidNeighbors(many), std::invalid_argument);
  // (At the limits both still decide: the small cases here and in test_shapes are far below.)
}

TEST(Rigidity, SmallAndDegenerateCases) {
  EXPECT_TRUE(checkRigidity({Vec2(1, 1)}, {}).rigid);
  EXPECT_EQ(checkRigidity({Vec2(1, 1)}, {}).required, 0);
  RigidityReport two = checkRigidity({Vec2(0, 0), Vec2(1, 0)}, {});
  EXPECT_FALSE(two.rigid);
  EXPECT_EQ(two.required, 1);
  EXPECT_EQ(two.missing, 1);
  EXPECT_TRUE(checkRigidity({Vec2(0, 0), Vec2(1, 0)}, {{0, 1, 1}}).rigid);
  // Collinear triangle: infinitesimally flexible.
  EXPECT_FALSE(checkRigidity({Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)}, {{0, 1, 1}, {1, 2, 1}, {0, 2, 2}}).rigid);
  // Scale does not change the answer (relative tolerance).
  const std::vector<Vec2> big{Vec2(0, 0), Vec2(1e4, 0), Vec2(5e3, 8e3)};
  EXPECT_TRUE(checkRigidity(big, {{0, 1, 1}, {1, 2, 1}, {2, 0, 1}}).rigid);
  EXPECT_THROW(checkRigidity({Vec2(0, 0)}, {{0, 1, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace formsim
