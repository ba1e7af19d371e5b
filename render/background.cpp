#include "render/background.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/palette.hpp"

namespace formsim::render {

namespace {

// Coverage [0, 1] of each pixel cell [i, i+1) by lines of width 1 centred on the given
// pixel positions, and which line (major or not) covers it most.
struct LineCover {
  std::vector<float> coverage;
  std::vector<bool> major;
};

// Lines k = k_lo..k_hi at pixel positions pos(k), each one pixel wide.
template <class Pos>
LineCover cover(int n, double k_lo, double k_hi, Pos pos) {
  LineCover c;
  c.coverage.assign(static_cast<std::size_t>(n), 0.0f);
  c.major.assign(static_cast<std::size_t>(n), false);
  for (double k = std::ceil(k_lo); k <= std::floor(k_hi); k += 1.0) {
    const double p = pos(k);
    const bool is_major = std::fmod(std::fabs(k), 10.0) == 0.0;
    const int i0 = static_cast<int>(std::floor(p - 0.5));
    for (int i = i0; i <= i0 + 1; ++i) {
      if (i < 0 || i >= n) continue;
      const double overlap = std::min(p + 0.5, i + 1.0) - std::max(p - 0.5, double(i));
      auto& cv = c.coverage[static_cast<std::size_t>(i)];
      if (overlap > cv) {
        cv = static_cast<float>(overlap);
        c.major[static_cast<std::size_t>(i)] = is_major;
      }
    }
  }
  return c;
}

std::uint8_t mix(std::uint8_t a, std::uint8_t b, float t) {
  return static_cast<std::uint8_t>(std::lround(a + (b - a) * t));
}

}  // namespace

double gridStep(double meters_per_pixel) {
  double step = 1.0;
  while (step / meters_per_pixel < 8.0) step *= 10.0;
  return step;
}

void paintBackground(Image& img, int width, int height, const CameraView& view) {
  img.width = width;
  img.height = height;
  img.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  const double step = gridStep(view.meters_per_pixel);
  const double mpp = view.meters_per_pixel;
  // World x = k·step is at column W/2 + (k·step − cx)/mpp; world y = k·step at row
  // H/2 − (k·step − cy)/mpp (rows grow downward). One pixel of slack on each side.
  const double half_w = (0.5 * width + 1.0) * mpp, half_h = (0.5 * height + 1.0) * mpp;
  const LineCover vx = cover(width, (view.center.x - half_w) / step, (view.center.x + half_w) / step,
                             [&](double k) { return 0.5 * width + (k * step - view.center.x) / mpp; });
  const LineCover hy = cover(height, (view.center.y - half_h) / step, (view.center.y + half_h) / step,
                             [&](double k) { return 0.5 * height - (k * step - view.center.y) / mpp; });
  const auto bg = palette::toRgba8(palette::kBackground);
  const auto minor = palette::toRgba8(palette::kGridMinor);
  const auto major = palette::toRgba8(palette::kGridMajor);
  // One row with the vertical lines; each row starts as a copy of it.
  std::vector<std::uint8_t> row(static_cast<std::size_t>(width) * 4);
  for (int x = 0; x < width; ++x) {
    const float t = vx.coverage[static_cast<std::size_t>(x)];
    const auto& line = vx.major[static_cast<std::size_t>(x)] ? major : minor;
    for (int ch = 0; ch < 3; ++ch) row[4 * x + ch] = mix(bg[ch], line[ch], t);
    row[4 * x + 3] = 255;
  }
  for (int y = 0; y < height; ++y) {
    std::uint8_t* out = img.rgba.data() + img.offset(0, y);
    std::copy(row.begin(), row.end(), out);
    const float t = hy.coverage[static_cast<std::size_t>(y)];
    if (t <= 0.0f) continue;
    const auto& line = hy.major[static_cast<std::size_t>(y)] ? major : minor;
    for (int x = 0; x < width; ++x)
      for (int ch = 0; ch < 3; ++ch) out[4 * x + ch] = mix(out[4 * x + ch], line[ch], t);
  }
}

}  // namespace formsim::render
