#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/triangle_batch.hpp"

namespace formsim::render {
namespace {

// The batch's triangles as vertex triples, in drawing order.
std::vector<BatchVertex> expand(const TriangleBatch& b) {
  std::vector<BatchVertex> out;
  for (std::uint32_t i : b.indices()) {
    EXPECT_LT(i, b.vertices().size());
    if (i < b.vertices().size()) out.push_back(b.vertices()[i]);
  }
  return out;
}

// Total unsigned area of the batch's triangles [px²].
double area(const TriangleBatch& b) {
  const auto t = expand(b);
  double a = 0;
  for (std::size_t i = 0; i + 2 < t.size(); i += 3)
    a += 0.5 * std::fabs((t[i + 1].x - t[i].x) * (t[i + 2].y - t[i].y) -
                         (t[i + 1].y - t[i].y) * (t[i + 2].x - t[i].x));
  return a;
}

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
  ASSERT_EQ(b.vertices().size(), 17u);  // centre + 16 shared rim vertices
  ASSERT_EQ(b.indices().size(), 3u * 16);
  for (std::size_t i = 0; i < b.vertices().size(); ++i) {
    const auto& v = b.vertices()[i];
    const double d = std::hypot(v.x - 10, v.y - 20);
    if (i == 0) EXPECT_NEAR(d, 0, 1e-6); else EXPECT_NEAR(d, 5, 1e-4);
    EXPECT_EQ(v.rgba[3], 4);
  }
  // The fan covers the regular 16-gon: area n/2 r² sin(2π/n).
  EXPECT_NEAR(area(b), 8 * 25 * std::sin(2 * std::numbers::pi / 16), 1e-3);
}

TEST(TriangleBatch, RingCoversTheAnnulus) {
  TriangleBatch b;
  const int n = 64;
  b.ring({0, 0}, 3, 5, n, {0, 0, 0, 255});
  const double polygon = 0.5 * n * std::sin(2 * std::numbers::pi / n);  // area of the n-gon / r²
  EXPECT_NEAR(area(b), polygon * (25 - 9), 1e-3);
  EXPECT_EQ(b.vertices().size(), 2u * n);
}

TEST(TriangleBatch, ClearEmptiesBoth) {
  TriangleBatch b;
  b.rect(0, 0, 1, 1, {0, 0, 0, 255});
  EXPECT_NEAR(area(b), 1.0, 1e-6);
  b.clear();
  EXPECT_TRUE(b.vertices().empty());
  EXPECT_TRUE(b.indices().empty());
}

TEST(TriangleBatch, StraightPolylineHasTheRequestedWidth) {
  TriangleBatch b;
  b.polyline({{0, 0}, {10, 0}, {20, 0}}, 4.0f, {0, 0, 0, 255}, false);
  EXPECT_EQ(b.vertices().size(), 6u);  // two per point
  EXPECT_EQ(b.indices().size(), 12u);  // two segments, two triangles each
  for (const auto& v : b.vertices()) EXPECT_NEAR(std::fabs(v.y), 2.0, 1e-5);
  EXPECT_NEAR(area(b), 20 * 4, 1e-3);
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

TEST(TriangleBatch, ClosedPolylineWrapsAround) {
  TriangleBatch b;
  // Square outline of side 10, width 2, centred on the boundary: area 12² − 8².
  b.polyline({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 2.0f, {0, 0, 0, 255}, true);
  EXPECT_NEAR(area(b), 144 - 64, 1e-3);
}

TEST(TriangleBatch, MinStepThinsDensePointsButKeepsTheEnds) {
  std::vector<PixelPoint> pts;
  for (int i = 0; i <= 100; ++i) pts.push_back({0.1f * i, 0});  // 0.1 px apart, 10 px long
  TriangleBatch b;
  b.polyline(pts, 2.0f, {0, 0, 0, 255}, false, 1, 1, 1.0f);
  EXPECT_LE(b.vertices().size(), 2u * 12);
  EXPECT_NEAR(area(b), 10 * 2, 1e-3);  // still reaches both ends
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
