// The obstacle index's grid (physics/detail/obstacle_index.hpp) against a brute-force scan of
// every obstacle child: the same children for every query box a sensor can ask, at cell
// borders, with float-rounded boxes, off the field, and when the cell budget coarsens the
// grid. Boxes larger than the reach go to the tree and must give the same set too.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "physics/detail/obstacle_bodies.hpp"
#include "physics/detail/obstacle_index.hpp"

namespace formsim::detail {
namespace {

struct Field {
  b2World world{b2Vec2(0.0f, 0.0f)};
  std::vector<Obstacle> obstacles;
  explicit Field(std::vector<Obstacle> o) : obstacles(std::move(o)) {
    b2Body& body = *createObstacleBody(world);
    for (std::size_t i = 0; i < obstacles.size(); ++i) addObstacleFixtures(body, obstacles[i], static_cast<int>(i), {});
  }
};

std::vector<Obstacle> randomObstacles(int n, double size, std::uint64_t seed) {
  std::vector<Obstacle> out;
  for (int i = 0; i < n; ++i) {
    const auto u = [&](int k) { return hashUniform(seed, 0, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(k)); };
    const Vec2 c(size * u(0), size * u(1));
    Obstacle o;
    switch (i % 4) {
      case 0: o.shape = BoxObstacle{c, Vec2(0.2 + 3 * u(2), 0.2 + 3 * u(3)), 6.0 * u(4)}; break;
      case 1: o.shape = CircleObstacle{c, 0.1 + 2 * u(2)}; break;
      case 2: o.shape = PolygonObstacle{{c, c + Vec2(1 + u(2), 0), c + Vec2(0, 1 + u(3))}}; break;
      default: o.shape = WallObstacle{{c, c + Vec2(8 * u(2) - 4, 8 * u(3) - 4), c + Vec2(5, 0)}, i % 8 == 3}; break;
    }
    out.push_back(o);
  }
  return out;
}

// Every child, from a query box that holds the whole field (answered by the tree).
std::vector<const ObstacleChild*> allChildren(const ObstacleIndex& index) {
  std::vector<const ObstacleChild*> all;
  b2AABB everything;
  everything.lowerBound = b2Vec2(-1e6f, -1e6f);
  everything.upperBound = b2Vec2(1e6f, 1e6f);
  index.query(everything, all);
  return all;
}

std::vector<const ObstacleChild*> bruteForce(const std::vector<const ObstacleChild*>& all, const b2AABB& box) {
  std::vector<const ObstacleChild*> out;
  for (const ObstacleChild* c : all) {
    b2AABB fat = c->aabb;
    fat.lowerBound -= b2Vec2(b2_aabbExtension, b2_aabbExtension);
    fat.upperBound += b2Vec2(b2_aabbExtension, b2_aabbExtension);
    if (b2TestOverlap(fat, box)) out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expectSameAsBruteForce(const ObstacleIndex& index, const b2AABB& box, int q) {
  static thread_local std::vector<const ObstacleChild*> all;
  std::vector<const ObstacleChild*> fast;
  index.query(box, fast);
  std::sort(fast.begin(), fast.end());
  EXPECT_TRUE(std::adjacent_find(fast.begin(), fast.end()) == fast.end()) << "query " << q << ": a child twice";
  all = allChildren(index);
  EXPECT_EQ(fast, bruteForce(all, box)) << "query " << q;
}

TEST(ObstacleIndex, SensorBoxesFindWhatABruteForceScanFinds) {
  const Field field(randomObstacles(400, 120.0, 7));
  const double reach = 3.0;
  const ObstacleIndex index(field.world, reach);
  EXPECT_EQ(allChildren(index).size(), index.childCount());
  for (int q = 0; q < 3000; ++q) {
    const auto u = [&](int k) { return hashUniform(99, 0, static_cast<std::uint64_t>(q), static_cast<std::uint64_t>(k)); };
    // Centres also beyond the field; a third of the boxes are exactly a sensor's (origin ±
    // range in float, whose half-size rounds above the range), the rest any size <= reach.
    const b2Vec2 origin(static_cast<float>(140.0 * u(0) - 10.0), static_cast<float>(140.0 * u(1) - 10.0));
    const float half = q % 3 == 0 ? static_cast<float>(reach) : static_cast<float>(reach * u(2));
    b2AABB box;
    box.lowerBound = origin - b2Vec2(half, half);
    box.upperBound = origin + b2Vec2(half, half);
    expectSameAsBruteForce(index, box, q);
  }
}

TEST(ObstacleIndex, BoxesThatJustTouchAreFound) {
  // Circles placed so that their fat box ends within a few ulps of a sensor box's edge, on
  // either side: the float rounding of origin ± range must not lose a touching obstacle.
  std::vector<Obstacle> obstacles;
  const double range = 3.0, radius = 0.5;
  for (int k = 0; k < 400; ++k) {
    const double gap = (k - 200) * 2e-8 * 100.0;  // -4e-4 .. +4e-4 m around touching
    const Vec2 origin(17.3 + 20.0 * k, 11.1);
    obstacles.push_back(Obstacle{"", CircleObstacle{origin + Vec2(range + radius + b2_aabbExtension + gap, 0.0), radius}});
    obstacles.push_back(Obstacle{"", CircleObstacle{origin + Vec2(0.0, -(range + radius + b2_aabbExtension + gap)), radius}});
  }
  const Field field(obstacles);
  const ObstacleIndex index(field.world, range);
  for (int k = 0; k < 400; ++k) {
    const b2Vec2 origin(static_cast<float>(17.3 + 20.0 * k), 11.1f);
    b2AABB box;
    box.lowerBound = origin - b2Vec2(static_cast<float>(range), static_cast<float>(range));
    box.upperBound = origin + b2Vec2(static_cast<float>(range), static_cast<float>(range));
    expectSameAsBruteForce(index, box, k);
  }
}

TEST(ObstacleIndex, LargeBoxesAndCoarseGridsAgreeToo) {
  // Clusters 5 km apart: the cell budget makes the grid coarse; queries stay exact.
  std::vector<Obstacle> obstacles = randomObstacles(60, 30.0, 3);
  for (Obstacle o : randomObstacles(60, 30.0, 4)) {
    std::visit([](auto& s) {
      using T = std::decay_t<decltype(s)>;
      const Vec2 shift(5000.0, -5000.0);
      if constexpr (std::is_same_v<T, BoxObstacle> || std::is_same_v<T, CircleObstacle>) s.center += shift;
      else if constexpr (std::is_same_v<T, PolygonObstacle>) for (Vec2& v : s.vertices) v += shift;
      else for (Vec2& p : s.points) p += shift;
    }, o.shape);
    obstacles.push_back(o);
  }
  const Field field(obstacles);
  const ObstacleIndex index(field.world, 3.0);
  for (int q = 0; q < 2000; ++q) {
    const auto u = [&](int k) { return hashUniform(5, 0, static_cast<std::uint64_t>(q), static_cast<std::uint64_t>(k)); };
    const Vec2 base = q % 2 == 0 ? Vec2(0, 0) : Vec2(5000.0, -5000.0);
    const Vec2 c = base + Vec2(40.0 * u(0) - 5.0, 40.0 * u(1) - 5.0);
    const double half = q % 5 == 0 ? 3.0 + 20.0 * u(2) : 3.0 * u(2);  // some beyond the reach (the tree)
    b2AABB box;
    box.lowerBound = b2Vec2(static_cast<float>(c.x() - half), static_cast<float>(c.y() - half));
    box.upperBound = b2Vec2(static_cast<float>(c.x() + half), static_cast<float>(c.y() + half));
    expectSameAsBruteForce(index, box, q);
  }
}

TEST(ObstacleIndex, NoObstaclesAndNaNBoxesFindNothing) {
  const Field empty({});
  const ObstacleIndex none(empty.world, 3.0);
  std::vector<const ObstacleChild*> out{nullptr};
  b2AABB box;
  box.lowerBound = b2Vec2(-1, -1);
  box.upperBound = b2Vec2(1, 1);
  none.query(box, out);
  EXPECT_TRUE(out.empty());

  const Field one({Obstacle{"", CircleObstacle{Vec2(0, 0), 1.0}}});
  const ObstacleIndex index(one.world, 3.0);
  index.query(box, out);
  EXPECT_EQ(out.size(), 1u);
  box.lowerBound = b2Vec2(NAN, NAN);
  box.upperBound = b2Vec2(NAN, NAN);
  index.query(box, out);
  EXPECT_TRUE(out.empty());
}

TEST(ObstacleIndex, ChildrenAreInObstacleOrder) {
  const Field field(randomObstacles(40, 10.0, 11));
  const ObstacleIndex index(field.world, 3.0);
  b2AABB box;
  box.lowerBound = b2Vec2(2.0f, 2.0f);
  box.upperBound = b2Vec2(8.0f, 8.0f);
  std::vector<const ObstacleChild*> out;
  index.query(box, out);
  ASSERT_GT(out.size(), 3u);
  for (std::size_t k = 1; k < out.size(); ++k) {
    EXPECT_LE(out[k - 1]->obstacle, out[k]->obstacle);
    if (out[k - 1]->obstacle == out[k]->obstacle) {
      EXPECT_LT(out[k - 1], out[k]);  // a wall's segments in order
    }
  }
}

}  // namespace
}  // namespace formsim::detail
