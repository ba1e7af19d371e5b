#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "render/png_writer.hpp"
#include "test_helpers.hpp"

namespace formsim::render {
namespace {

// A small frame whose first pixel encodes its index.
Image numbered(std::size_t i) {
  Image img;
  img.width = 8;
  img.height = 6;
  img.rgba.assign(8 * 6 * 4, 255);
  img.rgba[0] = static_cast<std::uint8_t>(i);
  img.rgba[1] = static_cast<std::uint8_t>(i * 3);
  return img;
}

TEST(FrameSink, FrameNames) {
  EXPECT_EQ(FrameSink::frameName(0), "frame_000000.png");
  EXPECT_EQ(FrameSink::frameName(42), "frame_000042.png");
  EXPECT_EQ(FrameSink::frameName(1234567), "frame_1234567.png");
}

TEST(FrameSink, WritesNumberedFramesInOrderWithSeveralThreads) {
  const auto dir = test::freshDir("frames") / "nested" / "out";  // created by the sink
  const std::size_t n = 13;
  {
    FrameSink sink(dir.string(), 2, 3);
    for (std::size_t i = 0; i < n; ++i) sink.push(numbered(i));
    sink.finish();
    EXPECT_EQ(sink.written(), n);
    sink.finish();  // a second call does nothing
  }
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, n);  // no stray temporary or probe files
  for (std::size_t i = 0; i < n; ++i) {
    const Image img = readPng((dir / FrameSink::frameName(i)).string());
    EXPECT_EQ(img.rgba[0], static_cast<std::uint8_t>(i)) << i;
    EXPECT_EQ(img.rgba[1], static_cast<std::uint8_t>(i * 3)) << i;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / FrameSink::frameName(n)));
}

// push(const Image&) copies into the buffers of frames already written: each file must
// still hold exactly its own frame, also when the size changes between frames.
TEST(FrameSink, CopiedFramesReuseBuffersWithoutMixingThem) {
  const auto dir = test::freshDir("frames");
  const std::size_t n = 40;
  std::vector<Image> sent;
  {
    FrameSink sink(dir.string(), 2, 2);
    Image frame;
    for (std::size_t i = 0; i < n; ++i) {
      frame = numbered(i);
      if (i % 7 == 3) {  // a different size now and then
        frame.width = 5;
        frame.height = 3;
        frame.rgba.assign(5 * 3 * 4, 255);
        frame.rgba[0] = static_cast<std::uint8_t>(i);
      }
      frame.rgba[frame.rgba.size() - 2] = static_cast<std::uint8_t>(200 - i);
      sink.push(frame);  // a copy: frame is changed right after
      sent.push_back(frame);
      frame.rgba.assign(frame.rgba.size(), 0);
    }
    sink.finish();
    EXPECT_EQ(sink.written(), n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Image back = readPng((dir / FrameSink::frameName(i)).string());
    EXPECT_EQ(back.width, sent[i].width) << i;
    EXPECT_EQ(back.rgba, sent[i].rgba) << i;
  }
}

TEST(FrameSink, DestructorFinishesTheQueue) {
  const auto dir = test::freshDir("frames");
  {
    FrameSink sink(dir.string(), 1, 1);
    for (std::size_t i = 0; i < 4; ++i) sink.push(numbered(i));
  }
  EXPECT_TRUE(std::filesystem::exists(dir / FrameSink::frameName(3)));
}

TEST(FrameSink, UnwritableFolderIsAClearErrorAtConstruction) {
  const auto base = test::freshDir("frames");
  const auto file = base / "a-file";
  std::ofstream(file) << "x";
  const std::string bad = (file / "frames").string();  // a folder inside a regular file
  try {
    FrameSink sink(bad);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

TEST(FrameSink, WriteErrorIsRethrownByFinish) {
  const auto dir = test::freshDir("frames") / "gone";
  FrameSink sink(dir.string(), 4, 1);
  std::filesystem::remove_all(dir);  // the folder disappears during the run
  sink.push(numbered(0));
  try {
    sink.finish();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("frame_000000.png"), std::string::npos) << e.what();
  }
  EXPECT_EQ(sink.written(), 0u);
  EXPECT_THROW(sink.push(numbered(1)), std::logic_error);
}

TEST(FrameSink, BadParametersAreRejected) {
  const auto dir = test::freshDir("frames");
  EXPECT_THROW(FrameSink(dir.string(), 0, 1), std::invalid_argument);
  EXPECT_THROW(FrameSink(dir.string(), 4, 0), std::invalid_argument);
}

}  // namespace
}  // namespace formsim::render
