// compare_frames DIR_A DIR_B MAX_CHANNEL_DIFF MAX_DIFFERING_FRACTION
// Compares the frame_*.png of two folders pixel by pixel (the same names in both, at least
// one): prints the largest per-channel difference [0..255] and the fraction of pixels that
// differ in any channel, over all frames; exit 0 when both are within the bounds, 1 when
// not, 2 on bad input. Used to check that the OSMesa and EGL back ends agree.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "render/png_writer.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: compare_frames DIR_A DIR_B MAX_CHANNEL_DIFF MAX_DIFFERING_FRACTION\n");
    return 2;
  }
  const fs::path a = argv[1], b = argv[2];
  const int max_channel = std::atoi(argv[3]);
  const double max_fraction = std::atof(argv[4]);
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(a, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("frame_", 0) == 0 && e.path().extension() == ".png") names.push_back(n);
  }
  std::sort(names.begin(), names.end());
  std::size_t b_count = 0;
  for (const auto& e : fs::directory_iterator(b, ec)) b_count += e.path().extension() == ".png";
  if (names.empty() || names.size() != b_count) {
    std::fprintf(stderr, "compare_frames: %zu frames in %s, %zu in %s\n", names.size(), a.c_str(), b_count, b.c_str());
    return 2;
  }
  int worst = 0;
  std::string worst_frame;
  unsigned long long pixels = 0, differing = 0, differing_frames = 0;
  try {
    for (const std::string& n : names) {
      const formsim::render::Image x = formsim::render::readPng((a / n).string());
      const formsim::render::Image y = formsim::render::readPng((b / n).string());
      if (x.width != y.width || x.height != y.height) {
        std::fprintf(stderr, "compare_frames: %s: %dx%d against %dx%d\n", n.c_str(), x.width, x.height, y.width, y.height);
        return 2;
      }
      bool frame_differs = false;
      for (std::size_t p = 0; p < x.rgba.size(); p += 4) {
        int d = 0;
        for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(x.rgba[p + c]) - int(y.rgba[p + c])));
        if (d > 0) {
          ++differing;
          frame_differs = true;
        }
        if (d > worst) {
          worst = d;
          worst_frame = n;
        }
      }
      differing_frames += frame_differs;
      pixels += x.rgba.size() / 4;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare_frames: %s\n", e.what());
    return 2;
  }
  const double fraction = static_cast<double>(differing) / static_cast<double>(pixels);
  std::printf("%zu frames, %llu differ; max channel difference %d%s%s; differing pixels %llu of %llu (%.3g)\n",
              names.size(), differing_frames, worst, worst_frame.empty() ? "" : " in ", worst_frame.c_str(), differing,
              pixels, fraction);
  const bool ok = worst <= max_channel && fraction <= max_fraction;
  if (!ok) std::printf("outside the tolerance: max channel difference <= %d and fraction <= %g\n", max_channel, max_fraction);
  return ok ? 0 : 1;
}
