#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "render/fast_png.hpp"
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

std::vector<std::uint8_t> fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Decodes a PNG held in memory with libpng (which also checks the zlib stream's Adler-32).
bool decodes(const std::vector<std::uint8_t>& file, Image& out) {
  png_image pi;
  std::memset(&pi, 0, sizeof pi);
  pi.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&pi, file.data(), file.size())) return false;
  pi.format = PNG_FORMAT_RGBA;
  out.width = static_cast<int>(pi.width);
  out.height = static_cast<int>(pi.height);
  out.rgba.resize(PNG_IMAGE_SIZE(pi));
  const bool ok = png_image_finish_read(&pi, nullptr, out.rgba.data(), 0, nullptr) != 0;
  png_image_free(&pi);
  return ok;
}

// Pixels from a byte sequence (R, G, B of each pixel in turn; opaque).
Image fromBytes(int w, int h, const std::vector<std::uint8_t>& bytes) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(static_cast<std::size_t>(w) * h * 4, 255);
  for (std::size_t p = 0; p < static_cast<std::size_t>(w) * h; ++p)
    for (int c = 0; c < 3; ++c) img.rgba[4 * p + c] = bytes[(3 * p + c) % bytes.size()];
  return img;
}

void expectFastRoundTrip(const Image& img, const char* what) {
  std::vector<std::uint8_t> file;
  ASSERT_TRUE(fastpng::encodeRgb(img, file)) << what;
  Image back;
  ASSERT_TRUE(decodes(file, back)) << what;
  EXPECT_EQ(back.width, img.width) << what;
  EXPECT_EQ(back.height, img.height) << what;
  EXPECT_TRUE(back.rgba == img.rgba) << what;
  // The zlib stream inflates (Adler-32 checked by zlib) to the scanlines, filter NONE.
  std::size_t at = 8;
  std::vector<std::uint8_t> idat;
  while (at + 8 <= file.size()) {
    const std::uint32_t len = (std::uint32_t{file[at]} << 24) | (file[at + 1] << 16) | (file[at + 2] << 8) | file[at + 3];
    if (std::memcmp(&file[at + 4], "IDAT", 4) == 0) idat.insert(idat.end(), &file[at + 8], &file[at + 8] + len);
    at += 12 + len;
  }
  const std::size_t stride = 1 + 3 * static_cast<std::size_t>(img.width);
  std::vector<std::uint8_t> raw(stride * img.height + 1);
  uLongf raw_len = static_cast<uLongf>(raw.size());
  ASSERT_EQ(uncompress(raw.data(), &raw_len, idat.data(), static_cast<uLong>(idat.size())), Z_OK) << what;
  ASSERT_EQ(raw_len, stride * img.height) << what;
  for (int y = 0; y < img.height; ++y) {
    ASSERT_EQ(raw[stride * y], 0) << what;
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(raw[stride * y + 1 + 3 * x + c], img.rgba[img.offset(x, y) + c]) << what;
  }
}

TEST(FastPng, RoundTripsFlatNoisyAndRepeatingImages) {
  std::uint32_t seed = 12345;
  auto next = [&] { seed = seed * 1664525u + 1013904223u; return static_cast<std::uint8_t>(seed >> 24); };
  std::vector<std::uint8_t> noise(200000);
  for (auto& b : noise) b = next();
  expectFastRoundTrip(fromBytes(1, 1, {7, 8, 9}), "1x1");
  expectFastRoundTrip(fromBytes(2, 3, {1, 2, 3, 4}), "2x3");
  expectFastRoundTrip(fromBytes(640, 360, {245, 246, 241}), "flat");
  expectFastRoundTrip(fromBytes(333, 77, noise), "noise");
  expectFastRoundTrip(fromBytes(257, 50, {10, 20, 30, 40, 50, 60, 70}), "period 7 bytes");
  expectFastRoundTrip(pattern(37, 23, false), "pattern");
  // Rows of 3·11000 + 1 bytes: the row above is beyond deflate's 32 KiB window.
  expectFastRoundTrip(fromBytes(11000, 3, {1, 1, 1, 2, 2, 2, 9}), "wide");
  // A flat picture with a few noisy rows: long matches next to literals, block edges.
  Image mixed = fromBytes(300, 70, {200, 100, 50});
  for (int y : {0, 15, 16, 17, 69})
    for (int x = 0; x < 300; ++x)
      for (int c = 0; c < 3; ++c) mixed.rgba[mixed.offset(x, y) + c] = next();
  expectFastRoundTrip(mixed, "mixed");
  // Noise with chunks repeated from distances 5 .. 31616 bytes: matches that use most of
  // deflate's distance codes.
  std::vector<std::uint8_t> echoes = noise;
  for (std::size_t dist = 5, at = 40000; at + 64 < echoes.size() && dist <= 32769; dist = dist * 3 / 2 + 1, at += 900)
    std::copy_n(echoes.begin() + static_cast<std::ptrdiff_t>(at - dist), 64, echoes.begin() + static_cast<std::ptrdiff_t>(at));
  expectFastRoundTrip(fromBytes(400, 150, echoes), "echoes");
}

// Literal counts 1, 1, 2, 3, 5, 8, ... give a Huffman tree deeper than deflate's 15 bits:
// an encoder must limit the code lengths and still form a complete code.
TEST(FastPng, SkewedStatisticsNeedLengthLimitedCodes) {
  std::vector<std::uint8_t> bytes;
  std::uint32_t a = 1, b = 1;
  for (int sym = 0; sym < 26; ++sym) {
    for (std::uint32_t k = 0; k < a; ++k) bytes.push_back(static_cast<std::uint8_t>(9 * sym + 3));
    const std::uint32_t c = a + b;
    a = b;
    b = c;
  }
  std::uint32_t seed = 99;  // shuffle, so that few runs repeat
  for (std::size_t i = bytes.size() - 1; i > 0; --i) {
    seed = seed * 1664525u + 1013904223u;
    std::swap(bytes[i], bytes[(seed >> 8) % (i + 1)]);
  }
  const int w = 8192, h = static_cast<int>(bytes.size() / (3 * w));  // 12 rows
  expectFastRoundTrip(fromBytes(w, h, bytes), "fibonacci");
}

TEST(FastPng, TranslucentImagesAreLeftToLibpng) {
  std::vector<std::uint8_t> file;
  EXPECT_FALSE(fastpng::encodeRgb(pattern(16, 9, true), file));
  EXPECT_THROW(fastpng::encodeRgb(Image{}, file), std::invalid_argument);
}

TEST(FastPng, WritePngIsDeterministicAndDecodesLikeZlib) {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  Renderer r(o);
  Scene s;
  s.title = "fast png";
  for (int i = 0; i < 40; ++i) {
    SceneRobot robot;
    robot.p_WA = {0.3 * (i % 8) - 1.0, 0.25 * (i / 8) - 0.5};
    robot.theta = 0.4 * i;
    robot.radius = 0.1;
    robot.p_WH = robot.p_WA;
    robot.group = i;
    s.robots.push_back(robot);
  }
  s.circles.push_back({{0.8, 0.6}, 0.2});
  const Image img = r.render(s, fitCamera(s, o.width, o.height));
  const auto dir = test::freshDir("png");
  const std::string a = (dir / "a.png").string(), b = (dir / "b.png").string();
  const std::string z = (dir / "zlib.png").string();
  writePng(a, img);
  writePng(b, img);
  PngOptions zlib_options;
  zlib_options.fast = false;
  writePng(z, img, zlib_options);
  EXPECT_EQ(fileBytes(a), fileBytes(b));
  EXPECT_EQ(readHeader(a).color_type, PNG_COLOR_TYPE_RGB);
  EXPECT_EQ(readPng(a).rgba, img.rgba);
  EXPECT_EQ(readPng(z).rgba, img.rgba);
  // About as small as zlib's on a rendered frame.
  EXPECT_LT(fileBytes(a).size(), fileBytes(z).size() * 3 / 2);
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
