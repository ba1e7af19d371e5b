#pragma once
// A uniform grid over the bounding boxes of convex regions (core/convex_region.hpp), so that a
// point or segment query of the escape road map (core/escape_roadmap.hpp) tests only the
// regions near it instead of all of them (with 2,000 obstacles the road map's build did
// O(corners² · obstacles) segment tests: 465 s; issue 26).
//
// Exactness, not approximation: a region is listed in every cell its box overlaps, the box
// grown by pad(), and a point or segment visits every cell that holds a point of it (with the
// same pad against rounding). A region that contains a point, or that a segment enters,
// contains points of its box only, so it is always among the candidates: a query answered
// over the candidates gives the very answer of a test of every region, bit for bit.
// Candidates come in ascending region index within a cell (the order they were given).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/convex_region.hpp"
#include "core/geometry.hpp"

namespace formsim {

class HullGrid {
 public:
  HullGrid() = default;
  /// Grid over `regions`' boxes; cells are about the size of a typical region (at most about
  /// 4 per region plus 16, whatever the extent, so memory stays linear in the regions).
  explicit HullGrid(const std::vector<ConvexRegion>& regions);

  /// The rounding margin [m] by which boxes are grown and queries widened.
  double pad() const { return pad_; }
  /// True when region r's grown box spans more than one cell (it may come up more than once
  /// along a segment).
  bool spansCells(int r) const { return multi_[static_cast<std::size_t>(r)] != 0; }

  /// Calls visit(r) for each region listed in the cell of p, ascending r, until visit
  /// returns false; returns false when it was stopped so.
  template <class Visit>
  bool forEachAt(const Vec2& p, Visit&& visit) const {
    if (regions_ == 0) return true;
    return visitCell(cellX(p.x()), cellY(p.y()), visit);
  }

  /// Calls visit(r) for each region listed in a cell that the segment a–b passes through,
  /// cells in order from a toward b, until visit returns false; returns false when it was
  /// stopped so. A region listed in several of those cells may be visited more than once.
  template <class Visit>
  bool forEachAlong(const Vec2& a, const Vec2& b, Visit&& visit) const {
    if (regions_ == 0) return true;
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    // Sweep along the major axis, so the other coordinate changes by at most one cell per
    // cell (|slope| <= 1): its rounding stays within pad.
    if (std::abs(dx) >= std::abs(dy)) return sweep<false>(a.x(), a.y(), b.x(), b.y(), visit);
    return sweep<true>(a.y(), a.x(), b.y(), b.x(), visit);
  }

  std::size_t cellCount() const { return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_); }

 private:
  int cellX(double x) const { return clampCell((x - ox_) / cell_, nx_); }
  int cellY(double y) const { return clampCell((y - oy_) / cell_, ny_); }
  static int clampCell(double u, int n) {
    // floor is monotone, and so is this clamp: a point inside a box maps into the box's cells.
    if (!(u >= 0.0)) return 0;  // also NaN
    if (u >= static_cast<double>(n - 1)) return n - 1;
    return static_cast<int>(u);
  }

  template <class Visit>
  bool visitCell(int ix, int iy, Visit& visit) const {
    const std::size_t c = static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix);
    for (std::size_t k = start_[c]; k < start_[c + 1]; ++k)
      if (!visit(static_cast<int>(ids_[k]))) return false;
    return true;
  }

  // u: the major axis (x, or y when Swapped), w: the other one.
  template <bool Swapped, class Visit>
  bool sweep(double ua, double wa, double ub, double wb, Visit& visit) const {
    const double du = ub - ua, dw = wb - wa;
    const double slope = du != 0.0 ? dw / du : 0.0;
    const double o_u = Swapped ? oy_ : ox_;
    const int nu = Swapped ? ny_ : nx_;
    auto cellU = [&](double u) { return Swapped ? cellY(u) : cellX(u); };
    auto cellW = [&](double w) { return Swapped ? cellX(w) : cellY(w); };
    const int first = cellU(ua), last = cellU(ub);
    const int step = last >= first ? 1 : -1;
    const double u_lo = std::min(ua, ub), u_hi = std::max(ua, ub);
    for (int i = first;; i += step) {
      // The part of the segment in this column (a border column reaches to infinity, as
      // clampCell maps everything beyond the grid into it), widened by pad.
      double s0 = i == 0 ? u_lo : o_u + static_cast<double>(i) * cell_ - pad_;
      double s1 = i == nu - 1 ? u_hi : o_u + static_cast<double>(i + 1) * cell_ + pad_;
      s0 = std::max(s0, u_lo);
      s1 = std::min(s1, u_hi);
      if (s0 > s1) s0 = s1 = (i == first ? ua : ub);
      const double w0 = wa + (s0 - ua) * slope, w1 = wa + (s1 - ua) * slope;
      int j0 = cellW(std::min(w0, w1) - pad_), j1 = cellW(std::max(w0, w1) + pad_);
      if (dw < 0.0) std::swap(j0, j1);
      const int jstep = j1 >= j0 ? 1 : -1;
      for (int j = j0;; j += jstep) {
        if (!(Swapped ? visitCell(j, i, visit) : visitCell(i, j, visit))) return false;
        if (j == j1) break;
      }
      if (i == last) break;
    }
    return true;
  }

  std::size_t regions_ = 0;
  double ox_ = 0, oy_ = 0, cell_ = 1, pad_ = 0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::size_t> start_;  ///< cell c lists ids_[start_[c] .. start_[c + 1])
  std::vector<std::uint32_t> ids_;
  std::vector<char> multi_;
};

}  // namespace formsim
