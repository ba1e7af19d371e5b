#pragma once
// A uniform grid of square cells over items with axis-aligned boxes (points are boxes of
// zero size), stored as compressed rows (one counting sort, no per-cell allocation): the
// run's neighbour searches (robots near a robot, obstacles near a robot) without a tree
// walk per query. Rebuilt every step for moving robots, once for static obstacles.
//
// query(lo, hi, f) calls f(item) for every item registered in a cell that overlaps the box
// [lo, hi]: a superset of the items whose box overlaps it, which the caller filters by exact
// distance. A point item is in exactly one cell, so it is reported at most once; a box item
// once per overlapped cell it spans (query a single point to get each at most once).
// Within a cell items are in ascending index order. A point grid also keeps each point in
// that order (queryPoints), so a query's distance filter reads memory front to back instead
// of indexing the caller's array at random.
//
// Deterministic and allocation-free once the buffers have grown: the layout depends only on
// the items. Non-finite coordinates land in cell (0, 0), where exact-distance filters
// reject them as they would anywhere.

#include <algorithm>
#include <cassert>
#include <cmath>
#include <span>
#include <vector>

#include "core/types.hpp"

namespace formsim {

class CellGrid {
 public:
  /// One item per point. cell [m] > 0; it is enlarged when the points' extent would need
  /// more than max(4·n, 4096) cells, so memory stays O(n).
  void buildPoints(std::span<const Vec2> points, double cell);
  /// One item per box [lo_k, hi_k] (lo <= hi componentwise), registered in every cell the
  /// box overlaps. Same cell rule as buildPoints, with n the number of boxes.
  void buildBoxes(std::span<const Vec2> lo, std::span<const Vec2> hi, double cell);

  template <class F>
  void query(const Vec2& lo, const Vec2& hi, F&& f) const {
    if (start_.empty()) return;
    int x0, y0, x1, y1;
    if (!cellRange(lo, hi, x0, y0, x1, y1)) return;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const auto c = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
        for (int k = start_[c]; k < start_[c + 1]; ++k) f(items_[static_cast<std::size_t>(k)]);
      }
    }
  }
  /// query() for a point grid, passing each item's point as well: f(item, point).
  template <class F>
  void queryPoints(const Vec2& lo, const Vec2& hi, F&& f) const {
    if (start_.empty()) return;
    assert(points_.size() == items_.size());  // built by buildPoints
    int x0, y0, x1, y1;
    if (!cellRange(lo, hi, x0, y0, x1, y1)) return;
    // Local copies: f may write memory the compiler cannot tell apart from the members.
    const int* const items = items_.data();
    const Vec2* const points = points_.data();
    for (int y = y0; y <= y1; ++y) {
      const auto row = static_cast<std::size_t>(y) * static_cast<std::size_t>(width_);
      // The cells x0..x1 of a row are contiguous in items_ and points_.
      const auto first = static_cast<std::size_t>(start_[row + static_cast<std::size_t>(x0)]);
      const auto last = static_cast<std::size_t>(start_[row + static_cast<std::size_t>(x1) + 1]);
      for (std::size_t k = first; k < last; ++k) f(items[k], points[k]);
    }
  }
  double cellSize() const { return cell_; }

 private:
  void layout(const Vec2& lo, const Vec2& hi, double cell, std::size_t n);
  int cellX(double x) const;
  int cellY(double y) const;
  /// The clamped cell range of a box; false when it misses the grid entirely.
  bool cellRange(const Vec2& lo, const Vec2& hi, int& x0, int& y0, int& x1, int& y1) const;

  Vec2 origin_ = Vec2::Zero();
  double cell_ = 1.0, inv_cell_ = 1.0;
  int width_ = 0, height_ = 0;
  std::vector<int> start_;  ///< cell c holds items_[start_[c] .. start_[c + 1])
  std::vector<int> items_;
  std::vector<Vec2> points_;  ///< buildPoints: points_[k] is the point of items_[k]
  std::vector<int> cell_of_;  ///< scratch of buildPoints: each point's cell
};

// Inline: every query of every robot in every step computes its cell range.
inline int CellGrid::cellX(double x) const {
  const double c = std::floor((x - origin_.x()) * inv_cell_);
  if (!(c >= 0.0)) return 0;  // also NaN
  return c >= width_ ? width_ - 1 : static_cast<int>(c);
}

inline int CellGrid::cellY(double y) const {
  const double c = std::floor((y - origin_.y()) * inv_cell_);
  if (!(c >= 0.0)) return 0;
  return c >= height_ ? height_ - 1 : static_cast<int>(c);
}

inline bool CellGrid::cellRange(const Vec2& lo, const Vec2& hi, int& x0, int& y0, int& x1, int& y1) const {
  const double gx1 = origin_.x() + width_ * cell_, gy1 = origin_.y() + height_ * cell_;
  if (hi.x() < origin_.x() || hi.y() < origin_.y() || lo.x() > gx1 || lo.y() > gy1) return false;
  x0 = cellX(lo.x());
  y0 = cellY(lo.y());
  x1 = cellX(hi.x());
  y1 = cellY(hi.y());
  return true;
}

}  // namespace formsim
