#include "core/hull_grid.hpp"

#include <algorithm>
#include <cmath>

namespace formsim {

HullGrid::HullGrid(const std::vector<ConvexRegion>& regions) : regions_(regions.size()) {
  multi_.assign(regions.size(), 0);
  if (regions.empty()) {
    start_.assign(2, 0);
    return;
  }
  Vec2 lo = regions.front().lo, hi = regions.front().hi;
  double extent = 0.0;
  for (const ConvexRegion& r : regions) {
    lo = lo.cwiseMin(r.lo);
    hi = hi.cwiseMax(r.hi);
    extent += std::max(r.hi.x() - r.lo.x(), r.hi.y() - r.lo.y());
  }
  // Rounding of coordinates near `scale` is about 1e-16 · scale: a pad a million times that
  // keeps every box and every swept column on the safe side of a cell boundary.
  const double scale = std::max({1.0, std::abs(lo.x()), std::abs(lo.y()), std::abs(hi.x()), std::abs(hi.y())});
  pad_ = 1e-9 * scale;
  lo -= Vec2(2 * pad_, 2 * pad_);
  hi += Vec2(2 * pad_, 2 * pad_);
  ox_ = lo.x();
  oy_ = lo.y();
  const double width = hi.x() - lo.x(), height = hi.y() - lo.y();
  const double n = static_cast<double>(regions.size());
  // Cells as large as a typical region, or larger when the regions are sparse (about one per
  // cell); at most 4 per region + 16 in all.
  cell_ = std::max({extent / n, std::sqrt(width * height / n), 1e-6 * scale});
  const double cap = 4.0 * n + 16.0;
  for (;;) {
    const double cx = std::max(1.0, std::ceil(width / cell_)), cy = std::max(1.0, std::ceil(height / cell_));
    if (cx * cy <= cap) {
      nx_ = static_cast<int>(cx);
      ny_ = static_cast<int>(cy);
      break;
    }
    cell_ *= 1.25;
  }
  // Counting pass, then the lists (one array: cell c's ids at start_[c] .. start_[c + 1]).
  const std::size_t cells = cellCount();
  start_.assign(cells + 1, 0);
  auto range = [&](const ConvexRegion& r, int& x0, int& x1, int& y0, int& y1) {
    x0 = cellX(r.lo.x() - pad_);
    x1 = cellX(r.hi.x() + pad_);
    y0 = cellY(r.lo.y() - pad_);
    y1 = cellY(r.hi.y() + pad_);
  };
  for (std::size_t k = 0; k < regions.size(); ++k) {
    int x0, x1, y0, y1;
    range(regions[k], x0, x1, y0, y1);
    multi_[k] = (x0 != x1 || y0 != y1) ? 1 : 0;
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) ++start_[static_cast<std::size_t>(iy) * nx_ + ix + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  ids_.resize(start_[cells]);
  std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < regions.size(); ++k) {
    int x0, x1, y0, y1;
    range(regions[k], x0, x1, y0, y1);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) ids_[fill[static_cast<std::size_t>(iy) * nx_ + ix]++] = static_cast<std::uint32_t>(k);
  }
}

}  // namespace formsim
