#include "sim/cell_grid.hpp"

#include <cassert>
#include <limits>

namespace formsim {

void CellGrid::layout(const Vec2& lo, const Vec2& hi, double cell, std::size_t n) {
  assert(cell > 0.0);
  origin_ = lo;
  const double ex = std::isfinite(hi.x() - lo.x()) ? std::max(hi.x() - lo.x(), 0.0) : 0.0;
  const double ey = std::isfinite(hi.y() - lo.y()) ? std::max(hi.y() - lo.y(), 0.0) : 0.0;
  const double max_cells = std::max(4.0 * static_cast<double>(n), 4096.0);
  // Enlarge the cell until the grid fits the budget (a sparse, spread-out set of items).
  while ((std::floor(ex / cell) + 1.0) * (std::floor(ey / cell) + 1.0) > max_cells) cell *= 2.0;
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  width_ = static_cast<int>(std::floor(ex / cell)) + 1;
  height_ = static_cast<int>(std::floor(ey / cell)) + 1;
  start_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) + 1, 0);
}

void CellGrid::buildPoints(std::span<const Vec2> points, double cell) {
  Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const Vec2& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (!(lo.x() <= hi.x())) lo = hi = Vec2::Zero();  // no finite point
  layout(lo, hi, cell, points.size());
  // Counting sort by cell; items within a cell keep ascending order.
  cell_of_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int c = cellY(points[i].y()) * width_ + cellX(points[i].x());
    cell_of_[i] = c;
    ++start_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  // Prefix sums: start_[c] is where cell c begins.
  items_.resize(points.size());
  points_.resize(points.size());
  // Forward fill in index order (so each cell stays ascending), start_[c] as cell c's cursor.
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto c = static_cast<std::size_t>(cell_of_[i]);
    const auto k = static_cast<std::size_t>(start_[c]++);
    items_[k] = static_cast<int>(i);
    points_[k] = points[i];
  }
  // start_[c] now holds the end of cell c, i.e. the start of cell c + 1: shift back.
  for (std::size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

void CellGrid::buildBoxes(std::span<const Vec2> lo, std::span<const Vec2> hi, double cell) {
  assert(lo.size() == hi.size());
  Vec2 glo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  Vec2 ghi = -glo;
  for (std::size_t k = 0; k < lo.size(); ++k) {
    glo = glo.cwiseMin(lo[k]);
    ghi = ghi.cwiseMax(hi[k]);
  }
  if (!(glo.x() <= ghi.x())) glo = ghi = Vec2::Zero();
  layout(glo, ghi, cell, lo.size());
  points_.clear();  // boxes have no points: queryPoints is for point grids
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // the grid spans every box, so cellRange never misses
  for (std::size_t k = 0; k < lo.size(); ++k) {
    if (!cellRange(lo[k], hi[k], x0, y0, x1, y1)) continue;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) ++start_[static_cast<std::size_t>(y * width_ + x) + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(static_cast<std::size_t>(start_.back()));
  for (std::size_t k = 0; k < lo.size(); ++k) {
    if (!cellRange(lo[k], hi[k], x0, y0, x1, y1)) continue;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) items_[static_cast<std::size_t>(start_[static_cast<std::size_t>(y * width_ + x)]++)] = static_cast<int>(k);
  }
  for (std::size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

}  // namespace formsim
