#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "render/background.hpp"
#include "render/palette.hpp"
#include "render/resolve.hpp"
#include "test_helpers.hpp"

namespace formsim::render {
namespace {

using test::pixel;

TEST(Background, GridStepCoarsensByTens) {
  EXPECT_DOUBLE_EQ(gridStep(0.01), 1.0);     // 100 px per metre
  EXPECT_DOUBLE_EQ(gridStep(0.125), 1.0);    // exactly 8 px
  EXPECT_DOUBLE_EQ(gridStep(0.2), 10.0);     // 5 px per metre: too dense
  EXPECT_DOUBLE_EQ(gridStep(2.0), 100.0);
}

TEST(Background, LinesSitOnMetresWithExactCoverage) {
  // 20 px per metre. Columns: x = k m is at 40 + (k − 0.025)·20 = 39.5 + 20k, the centre
  // of column 39 + 20k, which that line covers fully. Rows: y = k m is at 30 − 20k, a pixel
  // border, so rows 29 − 20k and 30 − 20k are each half covered.
  Image img;
  paintBackground(img, 80, 60, CameraView{{0.025, 0.0}, 0.05});
  ASSERT_EQ(img.width, 80);
  ASSERT_EQ(img.height, 60);
  const auto bg = palette::toRgba8(palette::kBackground);
  const auto major = palette::toRgba8(palette::kGridMajor);  // k = 0 (every 10th line)
  const auto minor = palette::toRgba8(palette::kGridMinor);
  EXPECT_EQ(pixel(img, 39, 20), major);
  EXPECT_EQ(pixel(img, 59, 20), minor);
  EXPECT_EQ(pixel(img, 19, 20), minor);
  EXPECT_EQ(pixel(img, 45, 20), bg);
  EXPECT_EQ(pixel(img, 40, 20), bg);  // a fully covered column leaves its neighbours alone
  auto half = [&](palette::Rgba8 line) {
    palette::Rgba8 m{0, 0, 0, 255};
    for (int ch = 0; ch < 3; ++ch)
      m[ch] = static_cast<std::uint8_t>(std::lround(bg[ch] + (line[ch] - bg[ch]) * 0.5));
    return m;
  };
  EXPECT_EQ(pixel(img, 45, 29), half(major));
  EXPECT_EQ(pixel(img, 45, 30), half(major));
  EXPECT_EQ(pixel(img, 45, 9), half(minor));
  EXPECT_EQ(pixel(img, 45, 50), half(minor));
  EXPECT_EQ(pixel(img, 45, 31), bg);
  EXPECT_EQ(pixel(img, 39, 30), major);  // crossing: major over major
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) ASSERT_EQ(img.rgba[i], 255);
}

// Reference for resolveOver, straight from its documented formula.
std::uint8_t referenceOver(const std::vector<std::uint8_t>& fb, int ss, int w, int x, int y, int ch,
                           std::uint8_t bg) {
  const int n = ss * ss;
  unsigned c = 0, a = 0;
  for (int sy = 0; sy < ss; ++sy)
    for (int sx = 0; sx < ss; ++sx) {
      const std::size_t o = ((static_cast<std::size_t>(y) * ss + sy) * w * ss + x * ss + sx) * 4;
      c += fb[o + ch];
      a += fb[o + 3];
    }
  c = (c + n / 2) / n;
  a = (a + n / 2) / n;
  const double q = std::round((255.0 - a) * bg / 255.0);
  return static_cast<std::uint8_t>(std::min(255.0, c + q));
}

TEST(Resolve, MatchesTheFormulaForEverySupersamplingAndWidth) {
  for (int ss : {1, 2, 3, 4}) {
    for (int w : {1, 5, 8, 13}) {  // odd widths exercise the SSE2 path's scalar tail
      const int h = 3;
      Image bg;
      bg.width = w;
      bg.height = h;
      bg.rgba.resize(static_cast<std::size_t>(w) * h * 4);
      for (std::size_t i = 0; i < bg.rgba.size(); ++i)
        bg.rgba[i] = (i % 4 == 3) ? 255 : static_cast<std::uint8_t>(i * 37 + 11);
      // Premultiplied pixels: colour <= alpha, including fully opaque and empty ones.
      std::vector<std::uint8_t> fb(static_cast<std::size_t>(w) * ss * h * ss * 4);
      for (std::size_t p = 0; p < fb.size() / 4; ++p) {
        const unsigned a = (p % 5 == 0) ? 255u : (p % 7 == 0) ? 0u : static_cast<unsigned>((p * 97) % 256);
        fb[4 * p + 3] = static_cast<std::uint8_t>(a);
        for (int ch = 0; ch < 3; ++ch)
          fb[4 * p + ch] = static_cast<std::uint8_t>(a == 0 ? 0 : (p * 31 + ch * 71) % (a + 1));
      }
      Image out;
      resolveOver(fb.data(), ss, bg, out);
      ASSERT_EQ(out.width, w);
      ASSERT_EQ(out.height, h);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          for (int ch = 0; ch < 3; ++ch)
            ASSERT_EQ(out.rgba[out.offset(x, y) + ch],
                      referenceOver(fb, ss, w, x, y, ch, bg.rgba[bg.offset(x, y) + ch]))
                << "ss " << ss << " w " << w << " at " << x << "," << y << " ch " << ch;
          ASSERT_EQ(out.rgba[out.offset(x, y) + 3], 255);
        }
    }
  }
}

TEST(Resolve, OpaqueBlocksKeepTheirColourEmptyBlocksShowTheBackground) {
  Image bg;
  bg.width = 4;
  bg.height = 1;
  bg.rgba = {10, 20, 30, 255, 40, 50, 60, 255, 70, 80, 90, 255, 100, 110, 120, 255};
  std::vector<std::uint8_t> fb(8 * 2 * 4, 0);  // ss = 2: 8 × 2 pixels, all empty
  for (int sy = 0; sy < 2; ++sy)
    for (int sx = 0; sx < 2; ++sx) {  // output pixel 1: opaque (200, 150, 100)
      const std::size_t o = (static_cast<std::size_t>(sy) * 8 + 2 + sx) * 4;
      fb[o] = 200;
      fb[o + 1] = 150;
      fb[o + 2] = 100;
      fb[o + 3] = 255;
    }
  Image out;
  resolveOver(fb.data(), 2, bg, out);
  EXPECT_EQ(pixel(out, 0, 0), (palette::Rgba8{10, 20, 30, 255}));
  EXPECT_EQ(pixel(out, 1, 0), (palette::Rgba8{200, 150, 100, 255}));
  EXPECT_EQ(pixel(out, 3, 0), (palette::Rgba8{100, 110, 120, 255}));
  EXPECT_THROW(resolveOver(fb.data(), 5, bg, out), std::invalid_argument);
}

}  // namespace
}  // namespace formsim::render
