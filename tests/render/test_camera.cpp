#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "render/renderer.hpp"
#include "render/scene.hpp"

namespace formsim::render {
namespace {

Scene sampleScene() {
  Scene s;
  SceneObstacle box;
  box.outline = {{-12, -3}, {-8, -3}, {-8, 5}, {-12, 5}};
  s.polygons.push_back(box);
  SceneObstacle wall;
  wall.closed_solid = false;
  wall.outline = {{-10, -6}, {14, -6}};
  s.polygons.push_back(wall);
  s.circles.push_back({{6, 7}, 1.5});  // top edge at y = 8.5
  SceneRobot r;
  r.p_WA = {15, 0};  // right edge at x = 15.5
  r.radius = 0.5;
  r.p_WH = {15.25, 0};
  s.robots.push_back(r);
  s.has_leader = true;
  s.leader = {0, 0};
  s.leader_path = {{-3, -1}, {0, 0}};
  s.trails = {{{10, -7.5}, {15, 0}}};  // bottom at y = -7.5
  return s;
}

TEST(FitCamera, EverythingFitsInsideTheMargin) {
  const Scene s = sampleScene();
  const int W = 640, H = 480;
  const double margin = 0.06;
  const CameraView v = fitCamera(s, W, H, margin);
  // The scene's box: x in [-12, 15.5], y in [-7.5, 8.5].
  EXPECT_DOUBLE_EQ(v.center.x, 1.75);
  EXPECT_DOUBLE_EQ(v.center.y, 0.5);
  // Width 27.5 m over 640·0.88 px vs height 16 m over 480·0.88 px: width decides.
  EXPECT_NEAR(v.meters_per_pixel, 27.5 / (W * (1 - 2 * margin)), 1e-12);

  RenderOptions o;
  o.width = W;
  o.height = H;
  Renderer r(o);
  auto inside = [&](Point p) {
    const auto px = r.worldToPixel(v, p);
    EXPECT_GE(px[0], std::floor(margin * W) - 1) << p.x << "," << p.y;
    EXPECT_LE(px[0], std::ceil((1 - margin) * W)) << p.x << "," << p.y;
    EXPECT_GE(px[1], std::floor(margin * H) - 1) << p.x << "," << p.y;
    EXPECT_LE(px[1], std::ceil((1 - margin) * H)) << p.x << "," << p.y;
  };
  for (const auto& o2 : s.polygons)
    for (const auto& p : o2.outline) inside(p);
  inside({6, 8.5});
  inside({15.5, 0});
  inside({10, -7.5});
  // Tight along x: the extreme points sit on the margin.
  EXPECT_NEAR(r.worldToPixel(v, {-12, 0})[0], margin * W, 1.0);
  EXPECT_NEAR(r.worldToPixel(v, {15.5, 0})[0], (1 - margin) * W, 1.0);
}

TEST(FitCamera, TallSceneIsLimitedByHeight) {
  Scene s;
  s.leader_path = {{0, -50}, {1, 50}};
  const CameraView v = fitCamera(s, 400, 300, 0.1);
  EXPECT_NEAR(v.meters_per_pixel, 100.0 / (300 * 0.8), 1e-12);
  EXPECT_DOUBLE_EQ(v.center.x, 0.5);
  EXPECT_DOUBLE_EQ(v.center.y, 0.0);
}

TEST(FitCamera, EmptyAndDegenerateScenesGetAFiniteView) {
  const CameraView e = fitCamera(Scene{}, 500, 400);
  EXPECT_DOUBLE_EQ(e.meters_per_pixel, 10.0 / 500);
  Scene one;
  one.has_leader = true;
  one.leader = {3, 4};
  const CameraView v = fitCamera(one, 500, 400);
  EXPECT_TRUE(std::isfinite(v.meters_per_pixel));
  EXPECT_GT(v.meters_per_pixel, 0.0);
  EXPECT_DOUBLE_EQ(v.center.x, 3.0);
  EXPECT_DOUBLE_EQ(v.center.y, 4.0);
}

TEST(FitCamera, IgnoresNonFinitePoints) {
  Scene s = sampleScene();
  const CameraView ref = fitCamera(s, 640, 480);
  s.sensed_points.push_back({1e9, 1e9});  // sensed points and rays are not fitted
  s.formation_places.push_back({std::numeric_limits<double>::quiet_NaN(), 0});
  s.collision_marks.push_back({std::numeric_limits<double>::infinity(), 0});
  const CameraView v = fitCamera(s, 640, 480);
  EXPECT_DOUBLE_EQ(v.center.x, ref.center.x);
  EXPECT_DOUBLE_EQ(v.meters_per_pixel, ref.meters_per_pixel);
}

TEST(FitCamera, RejectsBadArguments) {
  EXPECT_THROW(fitCamera(Scene{}, 0, 10), std::invalid_argument);
  EXPECT_THROW(fitCamera(Scene{}, 10, -1), std::invalid_argument);
  EXPECT_THROW(fitCamera(Scene{}, 10, 10, 0.5), std::invalid_argument);
  EXPECT_THROW(fitCamera(Scene{}, 10, 10, -0.1), std::invalid_argument);
}

TEST(WorldToPixel, CentreAxesAndAspectRatio) {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  Renderer r(o);
  const CameraView v{{10, -5}, 0.05};
  EXPECT_EQ(r.worldToPixel(v, {10, -5}), (std::array<int, 2>{160, 120}));
  // +x goes right, +y goes up (row 0 is the top).
  EXPECT_EQ(r.worldToPixel(v, {11, -5}), (std::array<int, 2>{180, 120}));
  EXPECT_EQ(r.worldToPixel(v, {10, -4}), (std::array<int, 2>{160, 100}));
  // One metre is the same number of pixels along x and y.
  const auto a = r.worldToPixel(v, {10, -5});
  const auto bx = r.worldToPixel(v, {13, -5});
  const auto by = r.worldToPixel(v, {10, -2});
  EXPECT_EQ(bx[0] - a[0], a[1] - by[1]);
  // Pixels are half-open cells: a point just left of a cell border is in the previous one.
  EXPECT_EQ(r.worldToPixel(v, {10 - 1e-9, -5})[0], 159);
}

}  // namespace
}  // namespace formsim::render
