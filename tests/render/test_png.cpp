#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "render/png_writer.hpp"
#include "render/renderer.hpp"
#include "test_helpers.hpp"

namespace formsim::render {
namespace {

Image pattern(int w, int h, bool with_alpha) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.rgba.data() + img.offset(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7 + y);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>((x ^ y) * 3);
      p[3] = with_alpha ? static_cast<std::uint8_t>(x * 11 + y * 5) : 255;
    }
  return img;
}

struct Header {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = -1;
};

// The IHDR of a PNG file, read with libpng itself.
Header readHeader(const std::string& path) {
  Header h;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return h;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png)) == 0) {
    png_init_io(png, f);
    png_read_info(png, info);
    png_get_IHDR(png, info, &h.width, &h.height, &h.bit_depth, &h.color_type, nullptr, nullptr,
                 nullptr);
  }
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  return h;
}

TEST(Png, OpaqueImageRoundTripsAsRgb) {
  const auto dir = test::freshDir("png");
  const std::string path = (dir / "opaque.png").string();
  const Image img = pattern(37, 23, false);  // odd sizes: no row padding assumptions
  writePng(path, img);
  const Header h = readHeader(path);
  EXPECT_EQ(h.width, 37u);
  EXPECT_EQ(h.height, 23u);
  EXPECT_EQ(h.bit_depth, 8);
  EXPECT_EQ(h.color_type, PNG_COLOR_TYPE_RGB);
  const Image back = readPng(path);
  EXPECT_EQ(back.width, img.width);
  EXPECT_EQ(back.height, img.height);
  EXPECT_EQ(back.rgba, img.rgba);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Png, TranslucentImageRoundTripsAsRgba) {
  const auto dir = test::freshDir("png");
  const std::string path = (dir / "alpha.png").string();
  const Image img = pattern(16, 9, true);
  writePng(path, img, PngOptions{9});
  EXPECT_EQ(readHeader(path).color_type, PNG_COLOR_TYPE_RGB_ALPHA);
  EXPECT_EQ(readPng(path).rgba, img.rgba);
}

TEST(Png, RenderedFrameRoundTrips) {
  RenderOptions o;
  o.width = 96;
  o.height = 64;
  Renderer r(o);
  Scene s;
  s.title = "png";
  SceneRobot robot;
  robot.p_WA = {0.2, 0.1};
  s.robots.push_back(robot);
  const Image& img = r.render(s, fitCamera(s, o.width, o.height));
  const auto dir = test::freshDir("png");
  const std::string path = (dir / "frame.png").string();
  writePng(path, img);
  const Image back = readPng(path);
  EXPECT_EQ(back.width, 96);
  EXPECT_EQ(back.height, 64);
  EXPECT_EQ(back.rgba, img.rgba);
}

TEST(Png, ErrorsNameThePath) {
  const Image img = pattern(4, 4, false);
  const std::string bad = "/nonexistent-formsim-dir/x/frame.png";
  try {
    writePng(bad, img);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  try {
    readPng(bad);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  // Not a PNG.
  const auto dir = test::freshDir("png");
  const std::string text = (dir / "not.png").string();
  {
    std::FILE* f = std::fopen(text.c_str(), "wb");
    std::fputs("hello", f);
    std::fclose(f);
  }
  EXPECT_THROW(readPng(text), std::runtime_error);
}

TEST(Png, InvalidImagesAndOptionsAreRejected) {
  const auto dir = test::freshDir("png");
  Image img = pattern(4, 4, false);
  img.rgba.pop_back();
  EXPECT_THROW(writePng((dir / "a.png").string(), img), std::invalid_argument);
  EXPECT_THROW(writePng((dir / "b.png").string(), Image{}), std::invalid_argument);
  EXPECT_THROW(writePng((dir / "c.png").string(), pattern(2, 2, false), PngOptions{10}),
               std::invalid_argument);
}

}  // namespace
}  // namespace formsim::render
