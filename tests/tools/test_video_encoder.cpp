#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <cstdlib>

#include "os/dir.hpp"
#include "render/renderer.hpp"
#include "sim/video_encoder.hpp"

// The ffmpeg pipe (moved from render/ to tools/sim/: render knows nothing of processes).
namespace formsim {
namespace {

using render::CameraView;
using render::Image;
using render::Renderer;
using render::RenderOptions;
using render::Scene;
using render::SceneRobot;

namespace test {

std::filesystem::path freshDir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("formsim_video_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + tag);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) {
      had_ = true;
      old_ = old;
    }
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (had_)
      ::setenv(name_, old_.c_str(), 1);
    else
      ::unsetenv(name_);
  }

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

}  // namespace test

// The encoder writes `name` in the folder of `path`.
struct Target {
  os::Dir dir;
  std::string name;
};
Target at(const std::string& path) {
  const std::filesystem::path p(path);
  return {os::Dir::open(p.parent_path().string(), false), p.filename().string()};
}

// Output of a shell command (for ffprobe), empty if it cannot run.
std::string run(const std::string& cmd) {
  std::string out;
  if (std::FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
    ::pclose(p);
  }
  return out;
}

bool ffprobeAvailable() { return run("command -v ffprobe >/dev/null 2>&1 && echo yes") == "yes\n"; }

TEST(VideoEncoder, EncodesH264Yuv420pMp4) {
  if (!ffmpegAvailable()) GTEST_SKIP() << "ffmpeg is not on PATH";
  const auto dir = test::freshDir("video");
  const std::string mp4 = (dir / "run.mp4").string();
  RenderOptions o;
  o.width = 96;
  o.height = 64;
  Renderer r(o);
  const CameraView view{{0, 0}, 0.05};
  {
    const Target t = at(mp4);
    VideoEncoder enc(t.dir, t.name, o.width, o.height, 10.0);
    for (int i = 0; i < 10; ++i) {
      Scene s;
      s.time = 0.1 * i;
      SceneRobot robot;
      robot.p_WA = {-1.5 + 0.3 * i, 0};
      s.robots.push_back(robot);
      enc.push(r.render(s, view));
    }
    EXPECT_EQ(enc.frames(), 10);
    enc.finish();
  }
  ASSERT_TRUE(std::filesystem::exists(mp4));
  EXPECT_GT(std::filesystem::file_size(mp4), 0u);
  if (!ffprobeAvailable()) GTEST_SKIP() << "ffprobe is not on PATH: stream not inspected";
  const std::string info = run("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                               "stream=codec_name,pix_fmt,width,height,nb_read_frames -of "
                               "default=noprint_wrappers=1 '" + mp4 + "'");
  EXPECT_NE(info.find("codec_name=h264"), std::string::npos) << info;
  EXPECT_NE(info.find("pix_fmt=yuv420p"), std::string::npos) << info;
  EXPECT_NE(info.find("width=96"), std::string::npos) << info;
  EXPECT_NE(info.find("height=64"), std::string::npos) << info;
  EXPECT_NE(info.find("nb_read_frames=10"), std::string::npos) << info;
}

TEST(VideoEncoder, RejectsOddSizesAndBadFps) {
  const std::string mp4 = (test::freshDir("video") / "x.mp4").string();
  const Target t = at(mp4);
  EXPECT_THROW(VideoEncoder(t.dir, t.name, 95, 64, 30), std::invalid_argument);
  EXPECT_THROW(VideoEncoder(t.dir, t.name, 96, 63, 30), std::invalid_argument);
  EXPECT_THROW(VideoEncoder(t.dir, t.name, 96, 64, 0), std::invalid_argument);
}

TEST(VideoEncoder, MissingFfmpegFailsAtConstruction) {
  const auto empty_bin = test::freshDir("bin");
  test::ScopedEnv path("PATH", empty_bin.string());
  EXPECT_FALSE(ffmpegAvailable());
  try {
    const Target t = at((empty_bin / "x.mp4").string());
    VideoEncoder enc(t.dir, t.name, 64, 64, 30);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos) << e.what();
  }
}

TEST(VideoEncoder, MissingOutputFolderFailsAtConstruction) {
  EXPECT_THROW(at("/nonexistent-formsim-dir/run.mp4"), std::runtime_error);
}

TEST(VideoEncoder, ReplacesAPlantedLinkInsteadOfWritingThroughIt) {
  if (!ffmpegAvailable()) GTEST_SKIP() << "ffmpeg is not on PATH";
  const auto dir = test::freshDir("video");
  { std::ofstream(dir / "victim") << "keep me"; }
  std::filesystem::create_symlink(dir / "victim", dir / "x.mp4");
  {
    const Target t = at((dir / "x.mp4").string());
    VideoEncoder enc(t.dir, t.name, 64, 48, 30);
    Image right;
    right.width = 64;
    right.height = 48;
    right.rgba.assign(64 * 48 * 4, 200);
    enc.push(right);
    enc.finish();
  }
  std::ifstream in(dir / "victim");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "keep me");
  EXPECT_FALSE(std::filesystem::is_symlink(dir / "x.mp4"));
  EXPECT_GT(std::filesystem::file_size(dir / "x.mp4"), 0u);
}

TEST(VideoEncoder, DyingFfmpegIsAnErrorWithItsStderrNotASigpipe) {
  // A stand-in "ffmpeg" that complains and exits without reading its input.
  const auto bin = test::freshDir("bin");
  const auto fake = bin / "ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\necho 'fake ffmpeg: boom' >&2\nexit 3\n";
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  test::ScopedEnv path("PATH", bin.string());
  ASSERT_TRUE(ffmpegAvailable());
  Image frame;
  frame.width = 256;
  frame.height = 256;  // 256 kB per frame: more than a pipe buffer
  frame.rgba.assign(256 * 256 * 4, 128);
  std::string message;
  try {
    const Target t = at((bin / "x.mp4").string());
    VideoEncoder enc(t.dir, t.name, 256, 256, 30);
    for (int i = 0; i < 50; ++i) enc.push(frame);
    enc.finish();
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("boom"), std::string::npos) << message;
  EXPECT_NE(message.find("exit status 3"), std::string::npos) << message;
}

TEST(VideoEncoder, FrameSizeMustMatch) {
  if (!ffmpegAvailable()) GTEST_SKIP() << "ffmpeg is not on PATH";
  const std::string mp4 = (test::freshDir("video") / "x.mp4").string();
  const Target t = at(mp4);
  VideoEncoder enc(t.dir, t.name, 64, 48, 30);
  Image wrong;
  wrong.width = 32;
  wrong.height = 48;
  wrong.rgba.assign(32 * 48 * 4, 0);
  EXPECT_THROW(enc.push(wrong), std::invalid_argument);
  Image right;
  right.width = 64;
  right.height = 48;
  right.rgba.assign(64 * 48 * 4, 200);
  enc.push(right);
  EXPECT_NO_THROW(enc.finish());
}

}  // namespace
}  // namespace formsim
