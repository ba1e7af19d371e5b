#pragma once
// Helpers shared by the render tests.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image.hpp"
#include "render/palette.hpp"

namespace formsim::render::test {

/// A fresh, empty folder for the running test (removed first if it exists).
inline std::filesystem::path freshDir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("formsim_render_" + std::string(info->test_suite_name()) +
                                     "_" + info->name() + "_" + tag);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline palette::Rgba8 pixel(const Image& img, int col, int row) {
  const std::size_t o = img.offset(col, row);
  return {img.rgba[o], img.rgba[o + 1], img.rgba[o + 2], img.rgba[o + 3]};
}

/// Largest per-channel RGB difference.
inline int colorDistance(palette::Rgba8 a, palette::Rgba8 b) {
  int d = 0;
  for (int i = 0; i < 3; ++i) d = std::max(d, std::abs(int(a[i]) - int(b[i])));
  return d;
}

/// Sets an environment variable for the scope, restoring the previous value after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) { had_ = true; old_ = old; }
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (had_) ::setenv(name_, old_.c_str(), 1); else ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

}  // namespace formsim::render::test
