#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/triangle_batch.hpp"

namespace formsim::render {
namespace {

TEST(TriangleBatch, SegmentCountMeetsTheSagittaTolerance) {
  for (float r : {5.0f, 20.0f, 100.0f, 400.0f}) {
    const int n = TriangleBatch::segmentsFor(r, 0.25f);
    EXPECT_LE(r * (1 - std::cos(std::numbers::pi / n)), 0.25 + 1e-6) << r;
    if (n > 8 && n < 256) {  // and not wastefully fine
      EXPECT_GT(r * (1 - std::cos(std::numbers::pi / (n - 1))), 0.25) << r;
    }
  }
  EXPECT_EQ(TriangleBatch::segmentsFor(0.0f), 8);
  EXPECT_EQ(TriangleBatch::segmentsFor(1e6f), 256);
}

TEST(TriangleBatch, DiskVerticesLieOnTheCircle) {
  TriangleBatch b;
  b.disk({10, 20}, 5, 16, {1, 2, 3, 4});
  ASSERT_EQ(b.vertices().size(), 3u * 16);
  for (std::size_t i = 0; i < b.vertices().size(); ++i) {
    const auto& v = b.vertices()[i];
    const double d = std::hypot(v.x - 10, v.y - 20);
    if (i % 3 == 0) EXPECT_NEAR(d, 0, 1e-6); else EXPECT_NEAR(d, 5, 1e-4);
    EXPECT_EQ(v.rgba[3], 4);
  }
}

TEST(TriangleBatch, StraightPolylineHasTheRequestedWidth) {
  TriangleBatch b;
  b.polyline({{0, 0}, {10, 0}, {20, 0}}, 4.0f, {0, 0, 0, 255}, false);
  ASSERT_EQ(b.vertices().size(), 12u);  // two segments, two triangles each
  for (const auto& v : b.vertices()) EXPECT_NEAR(std::fabs(v.y), 2.0, 1e-5);
}

TEST(TriangleBatch, MiterKeepsWidthAtARightAngle) {
  TriangleBatch b;
  b.polyline({{0, 0}, {10, 0}, {10, 10}}, 2.0f, {0, 0, 0, 255}, false);
  // The joint's offset points are (10 ∓ 1, ±1): the miter of a 90° corner, √2 half-widths.
  bool found_outer = false, found_inner = false;
  for (const auto& v : b.vertices()) {
    if (std::fabs(v.x - 11) < 1e-4 && std::fabs(v.y + 1) < 1e-4) found_outer = true;
    if (std::fabs(v.x - 9) < 1e-4 && std::fabs(v.y - 1) < 1e-4) found_inner = true;
  }
  EXPECT_TRUE(found_outer);
  EXPECT_TRUE(found_inner);
}

TEST(TriangleBatch, FadingPolylineRampsAlpha) {
  TriangleBatch b;
  b.polyline({{0, 0}, {10, 0}, {20, 0}}, 2.0f, {10, 20, 30, 200}, false, 0.0f, 1.0f);
  int alpha_at_start = -1, alpha_at_end = -1;
  for (const auto& v : b.vertices()) {
    if (v.x == 0) alpha_at_start = v.rgba[3];
    if (v.x == 20) alpha_at_end = v.rgba[3];
  }
  EXPECT_EQ(alpha_at_start, 0);
  EXPECT_EQ(alpha_at_end, 200);
}

TEST(TriangleBatch, DegeneratePolylinesDrawNothing) {
  TriangleBatch b;
  b.polyline({}, 2.0f, {0, 0, 0, 255}, false);
  b.polyline({{1, 1}}, 2.0f, {0, 0, 0, 255}, false);
  b.polyline({{1, 1}, {1, 1}}, 2.0f, {0, 0, 0, 255}, true);
  b.polyline({{NAN, 1}, {1, 1}}, 2.0f, {0, 0, 0, 255}, false);
  EXPECT_TRUE(b.vertices().empty());
}

}  // namespace
}  // namespace formsim::render
