#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "render/palette.hpp"
#include "render/renderer.hpp"
#include "test_helpers.hpp"

namespace formsim::render {
namespace {

using test::colorDistance;
using test::pixel;

// 320×240 view of [-4, 4] × [-3, 3] m: 40 px per metre, the origin at pixel (160, 120).
constexpr int kW = 320, kH = 240;
const CameraView kView{{0, 0}, 0.025};

SceneRobot robotAt(Point p, double theta, double radius = 0.5, int group = 0) {
  SceneRobot r;
  r.p_WA = p;
  r.theta = theta;
  r.radius = radius;
  const double L = 0.5 * radius;  // handle half-way to the rim
  r.p_WH = {p.x + L * std::cos(theta), p.y + L * std::sin(theta)};
  r.group = group;
  return r;
}

SceneObstacle box(Point c, double w, double h) {
  SceneObstacle o;
  o.outline = {{c.x - w / 2, c.y - h / 2}, {c.x + w / 2, c.y - h / 2},
               {c.x + w / 2, c.y + h / 2}, {c.x - w / 2, c.y + h / 2}};
  return o;
}

class RendererTest : public ::testing::Test {
 protected:
  static RenderOptions options(int ss = 2) {
    RenderOptions o;
    o.width = kW;
    o.height = kH;
    o.supersample = ss;
    return o;
  }
  palette::Rgba8 at(const Image& img, Point p) const {
    const auto px = renderer_.worldToPixel(kView, p);
    return pixel(img, px[0], px[1]);
  }
  Renderer renderer_{options()};
};

TEST_F(RendererTest, ImageSizeAndOpacity) {
  const Image& img = renderer_.render(Scene{}, kView);
  EXPECT_EQ(img.width, kW);
  EXPECT_EQ(img.height, kH);
  ASSERT_EQ(img.rgba.size(), static_cast<std::size_t>(kW * kH * 4));
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) ASSERT_EQ(img.rgba[i], 255);
}

TEST_F(RendererTest, RobotObstacleAndBackgroundColours) {
  Scene s;
  s.robots.push_back(robotAt({-2, 0.5}, 0.3, 0.5, 0));
  s.robots.push_back(robotAt({-2, -1.5}, 2.0, 0.5, 3));
  s.polygons.push_back(box({2, 0}, 1.5, 1.5));
  s.circles.push_back({{2.5, -2.2}, 0.5});
  const Image& img = renderer_.render(s, kView);
  EXPECT_LE(colorDistance(at(img, {-2, 0.5}), palette::toRgba8(palette::robot(0))), 1);
  EXPECT_LE(colorDistance(at(img, {-2, -1.5}), palette::toRgba8(palette::robot(3))), 1);
  EXPECT_LE(colorDistance(at(img, {2, 0}), palette::toRgba8(palette::kObstacleFill)), 1);
  EXPECT_LE(colorDistance(at(img, {2.5, -2.2}), palette::toRgba8(palette::kObstacleFill)), 1);
  // Empty space half-way between metre grid lines.
  EXPECT_LE(colorDistance(at(img, {0.5, 1.5}), palette::toRgba8(palette::kBackground)), 1);
  EXPECT_LE(colorDistance(at(img, {-0.5, -1.5}), palette::toRgba8(palette::kBackground)), 1);
  // A grid line is drawn at x = 1 m (and differs from the background).
  const auto px = renderer_.worldToPixel(kView, {1.0, 1.5});
  EXPECT_GT(colorDistance(pixel(img, px[0], px[1]), palette::toRgba8(palette::kBackground)), 3);
  // The obstacle has a darker outline on its boundary.
  const auto edge = at(img, {2.75 - 1e-6, 0.0});
  EXPECT_LT(int(edge[0]) + edge[1] + edge[2],
            int(palette::toRgba8(palette::kObstacleFill)[0]) +
                palette::toRgba8(palette::kObstacleFill)[1] + palette::toRgba8(palette::kObstacleFill)[2]);
}

TEST_F(RendererTest, HeadingMarkFollowsTheta) {
  const double r = 0.5;
  const Point c{0.5, 0.5};
  const Point above{c.x, c.y + 0.8 * r};  // on the heading mark when θ = 90°
  const auto mark = palette::toRgba8(palette::robotOutline(0));
  const auto fill = palette::toRgba8(palette::robot(0));

  Scene up;
  up.robots.push_back(robotAt(c, std::numbers::pi / 2, r));
  const Image img_up = renderer_.render(up, kView);  // copy: the buffer is reused
  EXPECT_LE(colorDistance(at(img_up, above), mark), 1);
  EXPECT_LE(colorDistance(at(img_up, c), fill), 1);

  Scene right;
  right.robots.push_back(robotAt(c, 0.0, r));
  const Image& img_right = renderer_.render(right, kView);
  EXPECT_LE(colorDistance(at(img_right, above), fill), 1);
  EXPECT_GT(colorDistance(at(img_right, above), mark), 20);
  EXPECT_LE(colorDistance(at(img_right, {c.x + 0.8 * r, c.y}), mark), 1);
  EXPECT_LE(colorDistance(at(img_right, c), fill), 1);
}

TEST_F(RendererTest, WheelsHandleDotAndCollisionHalo) {
  const double r = 0.5;
  Scene s;
  s.robots.push_back(robotAt({-1.5, 0.5}, 0.0, r));
  SceneRobot hit = robotAt({1.5, 0.5}, 0.0, r, 1);
  hit.colliding = true;
  s.robots.push_back(hit);
  const Image& img = renderer_.render(s, kView);
  // Wheels sit on the axle at ±radius (θ = 0: straight above and below the centre).
  EXPECT_LE(colorDistance(at(img, {-1.5, 0.5 + r}), palette::toRgba8(palette::kWheel)), 1);
  EXPECT_LE(colorDistance(at(img, {-1.5, 0.5 - r}), palette::toRgba8(palette::kWheel)), 1);
  EXPECT_LE(colorDistance(at(img, s.robots[0].p_WH), palette::toRgba8(palette::kHandleDot)), 1);
  // A colliding robot keeps its fill but has a red halo just outside its rim.
  EXPECT_LE(colorDistance(at(img, {1.5, 0.5}), palette::toRgba8(palette::robot(1))), 1);
  const auto halo = at(img, {1.5 - 1.15 * r, 0.5});
  EXPECT_GT(int(halo[0]) - int(halo[1]), 40);
  // No halo around the other robot.
  EXPECT_LE(colorDistance(at(img, {-1.5 - 1.15 * r, 0.5}), palette::toRgba8(palette::kBackground)), 1);
}

TEST_F(RendererTest, LeaderMarksPlacesWallsAndLinks) {
  Scene s;
  s.has_leader = true;
  s.leader = {0.5, 0.5};
  s.leader_path = {{-3.5, -2.5}, {0.5, 0.5}};
  s.collision_marks = {{-2.5, 1.5}};
  // At a pixel centre, so the cross's 1.5 px arms cover the sampled pixel fully.
  const Point place{2.5125, 1.4875};
  s.formation_places = {place};
  SceneObstacle wall;
  wall.closed_solid = false;
  wall.outline = {{-3.5, -2.5 + 0.5}, {3.5, -2.5 + 0.5}};
  s.polygons.push_back(wall);
  // Handles at y = 1.2375 m, the centre of pixel row 70, away from grid lines.
  s.robots.push_back(robotAt({-1.5, 1.2375}, 0.0, 0.3));
  s.robots.push_back(robotAt({1.5, 1.2375}, std::numbers::pi, 0.3));
  s.links = {{0, 1}, {0, 7}, {-1, 0}};  // invalid links are ignored
  const Image& img = renderer_.render(s, kView);
  EXPECT_LE(colorDistance(at(img, s.leader), palette::toRgba8(palette::kLeaderFill)), 1);
  EXPECT_LE(colorDistance(at(img, {-2.5, 1.5}), palette::toRgba8(palette::kCollision)), 1);
  EXPECT_LE(colorDistance(at(img, {-0.5, -2.0}), palette::toRgba8(palette::kWall)), 1);
  // The place cross is translucent: its colour blended over the background.
  {
    const auto c = palette::toRgba8(palette::kFormationPlace);
    const auto bg = palette::toRgba8(palette::kBackground);
    const float a = palette::kFormationPlace.a;
    const auto got = at(img, place);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(got[ch], a * c[ch] + (1 - a) * bg[ch], 3.0) << ch;
  }
  // The link between the handles is drawn, translucent (darker than the background,
  // lighter than the opaque link colour).
  const auto link = at(img, {0.5, 1.2375});
  const auto bg = palette::toRgba8(palette::kBackground);
  EXPECT_LT(link[0], bg[0] - 20);
  EXPECT_GT(link[0], palette::toRgba8(palette::kLink)[0] + 20);
  // The leader path is the line y = -2.5 + 0.75 (x + 3.5): it passes (-1.5, -1).
  EXPECT_GT(colorDistance(at(img, {-1.5, -1.0}), bg), 10);
}

TEST_F(RendererTest, TrailsFadeTowardTheOldestEnd) {
  Scene s;
  s.trails = {{{-3.5, -1.5}, {-1.5, -1.5}, {0.5, -1.5}, {2.5, -1.5}}};  // no robot: group 0
  const Image& img = renderer_.render(s, kView);
  const auto bg = palette::toRgba8(palette::kBackground);
  const int newest = colorDistance(at(img, {2.4, -1.5}), bg);
  const int middle = colorDistance(at(img, {-0.5, -1.5}), bg);
  const int oldest = colorDistance(at(img, {-3.4, -1.5}), bg);
  EXPECT_GT(newest, 40);
  EXPECT_GT(newest, middle);
  EXPECT_GT(middle, oldest);
  EXPECT_LT(oldest, 8);
}

TEST_F(RendererTest, RaysOnlyWhenAskedSensedPointsAlways) {
  Scene s;
  s.rays = {{{-3.5, 1.5}, {3.5, 1.5}}};
  s.sensed_points = {{-2.5, -1.5}};
  const auto bg = palette::toRgba8(palette::kBackground);
  {
    const Image& img = renderer_.render(s, kView);
    EXPECT_LE(colorDistance(at(img, {0.5, 1.5}), bg), 1);
    EXPECT_LE(colorDistance(at(img, {-2.5, -1.5}), palette::toRgba8(palette::kSensedPoint)), 1);
  }
  RenderOptions o = options();
  o.show_rays = true;
  Renderer with_rays(o);
  const Image& img = with_rays.render(s, kView);
  EXPECT_GT(colorDistance(at(img, {0.5, 1.5}), bg), 5);
}

TEST_F(RendererTest, TitleTextAndScaleBarAreDrawn) {
  auto darkIn = [](const Image& img, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        if (pixel(img, x, y)[0] < 100) ++n;
    return n;
  };
  Scene s;
  s.time = 12.345;
  const int short_title = darkIn(renderer_.render(s, kView), 0, 0, kW / 2, 40);
  s.title = "corner";
  const int long_title = darkIn(renderer_.render(s, kView), 0, 0, kW / 2, 40);
  EXPECT_GT(short_title, 30);              // "t = 12.35 s" alone
  EXPECT_GT(long_title, short_title + 20);  // the scenario name adds ink
  // The scale bar: 0.2 · 320 px · 0.025 m = 1.6 m rounds down to 1 m = 40 px, bottom-left.
  RenderOptions no_bar = options();
  no_bar.show_scale_bar = false;
  Renderer plain(no_bar);
  const int with_bar = darkIn(renderer_.render(s, kView), 0, kH - 40, 80, kH);
  const int without_bar = darkIn(plain.render(s, kView), 0, kH - 40, 80, kH);
  EXPECT_EQ(without_bar, 0);
  EXPECT_GT(with_bar, 40 * 3);  // at least the 40 px bar, 3 px thick
}

TEST_F(RendererTest, DeterministicAcrossCallsAndInstances) {
  Scene s;
  s.title = "determinism";
  s.time = 3.0;
  for (int i = 0; i < 20; ++i)
    s.robots.push_back(robotAt({-3 + 0.3 * i, std::sin(i) * 2}, 0.7 * i, 0.2, i));
  s.polygons.push_back(box({1, 1}, 1, 0.5));
  s.trails = {{{-3, -2}, {0, -2.5}, {3, -1}}};
  const Image a = renderer_.render(s, kView);
  const Image b = renderer_.render(s, kView);
  Renderer other(options());
  const Image& c = other.render(s, kView);
  EXPECT_EQ(a.rgba, b.rgba);
  EXPECT_EQ(a.rgba, c.rgba);
}

TEST_F(RendererTest, RenderersInTwoThreadsAgreeWithOneThread) {
  Scene s;
  s.title = "threads";
  for (int i = 0; i < 30; ++i)
    s.robots.push_back(robotAt({-3.5 + 0.25 * i, std::cos(i) * 2}, 0.3 * i, 0.15, i));
  s.trails = {{{-3, 2}, {0, 2.5}, {3, 2}}};
  const Image reference = renderer_.render(s, kView);
  Image a, b;
  std::thread ta([&] {
    Renderer r(options());
    for (int k = 0; k < 3; ++k) a = r.render(s, kView);
  });
  std::thread tb([&] {
    Renderer r(options());
    for (int k = 0; k < 3; ++k) b = r.render(s, kView);
  });
  ta.join();
  tb.join();
  EXPECT_EQ(a.rgba, reference.rgba);
  EXPECT_EQ(b.rgba, reference.rgba);
}

// The static layers are drawn once per (static content, view) and reused: the output
// must not depend on what was rendered before.
TEST_F(RendererTest, StaticLayersAreRedrawnWhenTheyOrTheViewChange) {
  Scene a;
  a.title = "static cache";
  a.polygons.push_back(box({1, 1}, 1, 0.5));
  a.circles.push_back({{-2, -1}, 0.4});
  a.leader_path = {{-3, -2}, {3, 2}};
  SceneObstacle wall;
  wall.closed_solid = false;
  wall.outline = {{-3, 2.5}, {3, 2.5}};
  a.polygons.push_back(wall);
  for (int i = 0; i < 10; ++i) a.robots.push_back(robotAt({-3 + 0.6 * i, 0.2 * i - 1}, 0.5 * i, 0.2, i));
  a.trails = {{{-3, -2}, {0, -2.5}, {3, -1}}};
  Scene moved = a;
  moved.polygons[0] = box({1.2, 1}, 1, 0.5);
  Scene fewer = a;
  fewer.circles.clear();
  Scene bad = a;  // a non-finite vertex is skipped, and must not defeat the reuse
  bad.polygons[0].outline[1].x = NAN;
  const CameraView other_view{{0.5, -0.25}, 0.02};
  auto fresh = [&](const Scene& s, const CameraView& v) {
    Renderer r(options());
    return r.render(s, v).rgba;
  };
  const auto ref_a = fresh(a, kView);
  EXPECT_EQ(renderer_.render(a, kView).rgba, ref_a);
  EXPECT_EQ(renderer_.render(a, kView).rgba, ref_a);  // reused
  EXPECT_EQ(renderer_.render(moved, kView).rgba, fresh(moved, kView));
  EXPECT_EQ(renderer_.render(fewer, kView).rgba, fresh(fewer, kView));
  EXPECT_EQ(renderer_.render(a, other_view).rgba, fresh(a, other_view));
  EXPECT_EQ(renderer_.render(bad, kView).rgba, fresh(bad, kView));
  EXPECT_EQ(renderer_.render(bad, kView).rgba, fresh(bad, kView));
  EXPECT_EQ(renderer_.render(Scene{}, kView).rgba, fresh(Scene{}, kView));
  EXPECT_EQ(renderer_.render(a, kView).rgba, ref_a);
}

// Only the bounding box of what moves is drawn, cleared and read back, at an offset that
// depends on that box: a robot looks the same wherever the rest of the scene puts the box.
TEST_F(RendererTest, DrawnRegionDoesNotShiftOrClipWhatMoves) {
  Scene one;
  one.robots.push_back(robotAt({0.3, 0.2}, 0.8, 0.4, 1));
  one.trails = {{{-0.5, -0.4}, {0.0, 0.0}, {0.3, 0.2}}};
  one.formation_places = {{0.6, 0.5}};
  Scene two = one;
  two.robots.push_back(robotAt({3.5, -2.5}, 2.0, 0.4, 2));  // far corner: a much larger box
  two.collision_marks = {{3.6, 2.6}};
  const Image a = renderer_.render(one, kView);
  const Image& b = renderer_.render(two, kView);
  const auto lo = renderer_.worldToPixel(kView, {-0.8, 0.9});
  const auto hi = renderer_.worldToPixel(kView, {1.0, -0.7});
  int differ = 0, total = 0, worst = 0;
  for (int y = lo[1]; y <= hi[1]; ++y)
    for (int x = lo[0]; x <= hi[0]; ++x) {
      const int d = colorDistance(pixel(a, x, y), pixel(b, x, y));
      worst = std::max(worst, d);
      differ += d > 2;
      ++total;
    }
  // llvmpipe snaps vertices to 1/256 pixel after the projection, so an edge sample may
  // flip; nothing more.
  EXPECT_LE(differ, total / 200) << "of " << total << ", worst " << worst;
  EXPECT_LE(colorDistance(at(b, {0.3, 0.2}), palette::toRgba8(palette::robot(1))), 1);
  EXPECT_LE(colorDistance(at(b, {3.5, -2.5}), palette::toRgba8(palette::robot(2))), 1);
  EXPECT_LE(colorDistance(at(b, {3.6, 2.6}), palette::toRgba8(palette::kCollision)), 1);
  // What the last frame drew elsewhere is gone in the next one, and a longer title is
  // drawn whole.
  Scene longer = one;
  longer.title = "a much longer title than before, to widen its panel";
  longer.time = 12345.678;
  for (const Scene* s : {&one, &two, &longer, &one, &two, &two}) {
    Renderer fresh(options());
    const auto& expected = fresh.render(*s, kView).rgba;
    EXPECT_TRUE(renderer_.render(*s, kView).rgba == expected);
  }
}

// Moving layers are drawn over the static ones (obstacles, walls, leader path).
TEST_F(RendererTest, MovingLayersAreDrawnOverObstacles) {
  Scene s;
  s.polygons.push_back(box({1, 0}, 2, 2));
  s.robots.push_back(robotAt({0.5, 0.5}, 0.0, 0.3, 4));
  s.trails = {{{0.0, -0.5}, {2.0, -0.5}}};
  for (int k = 0; k < 2; ++k) {  // once with the static layers drawn, once reused
    const Image& img = renderer_.render(s, kView);
    EXPECT_LE(colorDistance(at(img, {0.5, 0.5}), palette::toRgba8(palette::robot(4))), 1);
    const auto fill = palette::toRgba8(palette::kObstacleFill);
    EXPECT_LE(colorDistance(at(img, {1.5, 0.5}), fill), 1);
    // The trail's newest end, over the obstacle, is not the obstacle's colour.
    EXPECT_GT(colorDistance(at(img, {1.9, -0.5}), fill), 10);
  }
}

TEST_F(RendererTest, CentreColourIsExactAtEverySupersampling) {
  Scene s;
  s.robots.push_back(robotAt({0.5, 0.5}, 1.0, 0.5, 2));
  for (int ss : {1, 3, 4}) {
    Renderer r(options(ss));
    const Image& img = r.render(s, kView);
    const auto px = r.worldToPixel(kView, {0.5, 0.5});
    EXPECT_LE(colorDistance(pixel(img, px[0], px[1]), palette::toRgba8(palette::robot(2))), 1)
        << "supersample " << ss;
  }
}

TEST_F(RendererTest, OffscreenAndNonFiniteInputsAreSkipped) {
  Scene s;
  s.robots.push_back(robotAt({1e6, 1e6}, 0.0));
  s.robots.push_back(robotAt({NAN, 0}, 0.0));
  SceneRobot zero = robotAt({0.5, 0.5}, 0.0);
  zero.radius = 0;
  s.robots.push_back(zero);
  s.trails = {{{NAN, 0}, {1, 1}}};
  const Image& img = renderer_.render(s, kView);
  EXPECT_LE(colorDistance(at(img, {0.5, 0.5}), palette::toRgba8(palette::kBackground)), 1);
}

TEST(RendererOptions, ValidationRejectsBadValues) {
  RenderOptions o;
  EXPECT_NO_THROW(validate(o));
  o.width = 321;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = RenderOptions{};
  o.height = 8;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = RenderOptions{};
  o.supersample = 5;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = RenderOptions{};
  o.width = 8192;
  o.supersample = 4;
  EXPECT_THROW(validate(o), std::invalid_argument);
  o = RenderOptions{};
  o.width = 321;
  EXPECT_THROW(Renderer{o}, std::invalid_argument);
}

TEST(RendererOptions, BadCameraIsRejected) {
  RenderOptions o;
  o.width = 64;
  o.height = 64;
  Renderer r(o);
  EXPECT_THROW(r.render(Scene{}, CameraView{{0, 0}, 0.0}), std::invalid_argument);
  EXPECT_THROW(r.render(Scene{}, CameraView{{NAN, 0}, 0.1}), std::invalid_argument);
}

TEST(RendererOptions, MissingFontIsAClearError) {
  test::ScopedEnv env("FORMSIM_FONT", "/nonexistent/formsim/font.ttf");
  RenderOptions o;
  o.width = 64;
  o.height = 64;
  try {
    Renderer r(o);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("font"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace formsim::render

namespace formsim::render {
namespace {

TEST(GlBackends, NamesRoundTrip) {
  for (GlBackend b : {GlBackend::OSMesa, GlBackend::Egl}) EXPECT_EQ(parseGlBackend(glBackendName(b)), b);
  EXPECT_EQ(glBackendName(GlBackend::Egl), std::string("egl"));
  EXPECT_FALSE(parseGlBackend("OSMesa"));
  EXPECT_FALSE(parseGlBackend(""));
  EXPECT_EQ(RenderOptions{}.gl, GlBackend::OSMesa);  // the default stays OSMesa
}

// Both modules in one process (each keeps its own GL library: RTLD_LOCAL), the same scene,
// alternating frames: the same pixels within the tolerance of docs/performance.md (on
// Debian 12 they are equal). EGL must be available: this fails, never skips, without it.
TEST(GlBackends, EglAndOsmesaDrawTheSameFramesInOneProcess) {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.show_rays = true;
  Renderer osmesa(o);
  o.gl = GlBackend::Egl;
  Renderer egl(o);
  EXPECT_EQ(egl.options().gl, GlBackend::Egl);
  Scene s;
  s.title = "backends";
  s.polygons.push_back({{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, true});
  s.circles.push_back({{2.5, 1.5}, 0.6});
  s.leader_path = {{-3, -2}, {3, 2}};
  s.has_leader = true;
  for (int frame = 0; frame < 3; ++frame) {
    s.time = frame * 0.5;
    s.robots.clear();
    for (int k = 0; k < 5; ++k) {
      SceneRobot r;
      r.p_WA = {-3.0 + 1.4 * k + 0.2 * frame, -2.0 + 0.3 * k};
      r.theta = 0.7 * k + 0.1 * frame;
      r.radius = 0.35;
      r.p_WH = {r.p_WA.x + 0.1, r.p_WA.y};
      r.group = k;
      s.robots.push_back(r);
    }
    s.rays = {{{-3, -2}, {0, 0}}};
    s.leader = {0.5 * frame, 0.2};
    const CameraView view{{0, 0}, 0.025};
    const Image a = osmesa.render(s, view);  // a copy: the next render reuses the buffer
    const Image& b = egl.render(s, view);
    ASSERT_EQ(a.rgba.size(), b.rgba.size());
    int worst = 0;
    std::size_t differing = 0;
    for (std::size_t p = 0; p < a.rgba.size(); p += 4) {
      int d = 0;
      for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a.rgba[p + c]) - int(b.rgba[p + c])));
      worst = std::max(worst, d);
      differing += d > 0;
    }
    EXPECT_LE(worst, 2) << "frame " << frame;
    EXPECT_LE(static_cast<double>(differing) / (a.rgba.size() / 4), 0.001) << "frame " << frame;
  }
}

}  // namespace
}  // namespace formsim::render

namespace formsim::render {
namespace {

// A Renderer may move between threads (one at a time): EGL, which refuses a context current
// on another thread, releases it after each frame.
TEST(GlBackends, EglRendererMovesBetweenThreads) {
  RenderOptions o;
  o.width = 160;
  o.height = 120;
  o.gl = GlBackend::Egl;
  Scene s;
  s.title = "threads";
  s.robots.push_back({{0.5, 0.2}, 0.3, 0.4, {0.6, 0.2}, 1, false});
  const CameraView view{{0, 0}, 0.05};
  Renderer r(o);  // made here, drawn there, then here again
  Image there;
  std::thread t([&] { there = r.render(s, view); });
  t.join();
  const Image here = r.render(s, view);
  Renderer fresh(o);
  EXPECT_EQ(there.rgba, fresh.render(s, view).rgba);
  EXPECT_EQ(here.rgba, there.rgba);
}

}  // namespace
}  // namespace formsim::render
