#include "physics/detail/obstacle_index.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "physics/detail/box2d_tags.hpp"

namespace formsim::detail {
namespace {

class Collector {
 public:
  Collector(const b2DynamicTree& tree, std::vector<const ObstacleChild*>& out) : tree_(tree), out_(out) {}
  bool QueryCallback(int32 proxy) {
    out_.push_back(static_cast<const ObstacleChild*>(tree_.GetUserData(proxy)));
    return true;  // keep querying
  }

 private:
  const b2DynamicTree& tree_;
  std::vector<const ObstacleChild*>& out_;
};

// Box2D's b2TestOverlap: boxes that touch overlap.
bool overlaps(float lx, float ly, float ux, float uy, const b2AABB& b) {
  return !(b.lowerBound.x > ux || b.lowerBound.y > uy || lx > b.upperBound.x || ly > b.upperBound.y);
}

}  // namespace

ObstacleIndex::ObstacleIndex(const b2World& world, double reach) {
  std::vector<const b2Fixture*> fixtures;
  for (const b2Body* b = world.GetBodyList(); b != nullptr; b = b->GetNext()) {
    if (b->GetType() != b2_staticBody) continue;
    for (const b2Fixture* f = b->GetFixtureList(); f != nullptr; f = f->GetNext())
      if (isObstacle(*f)) fixtures.push_back(f);
  }
  // Box2D prepends bodies and fixtures to its lists: reversed, the list is creation order.
  std::reverse(fixtures.begin(), fixtures.end());
  std::stable_sort(fixtures.begin(), fixtures.end(),
                   [](const b2Fixture* a, const b2Fixture* b) { return tagIndex(*a) < tagIndex(*b); });
  for (const b2Fixture* f : fixtures)
    for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) {
      ObstacleChild oc;
      oc.shape = f->GetShape();
      oc.xf = f->GetBody()->GetTransform();
      oc.shape->ComputeAABB(&oc.aabb, oc.xf, c);
      oc.bound_centre = toVec2(oc.aabb.GetCenter());
      oc.bound_radius = toVec2(oc.aabb.GetExtents()).norm() * (1.0 + 1e-4) + 1e-3;
      oc.child = c;
      oc.obstacle = tagIndex(*f);
      children_.push_back(oc);
    }
  // children_ is complete: pointers into it stay valid from here on.
  const float ext = b2_aabbExtension;
  fat_.reserve(children_.size());
  for (ObstacleChild& oc : children_) {
    const b2AABB& box = oc.aabb;
    tree_.CreateProxy(box, &oc);
    fat_.push_back(FatBox{box.lowerBound.x - ext, box.lowerBound.y - ext, box.upperBound.x + ext, box.upperBound.y + ext});
  }
  if (!buildGrid(reach)) reach_ = -1.0;  // no grid: every query goes to the tree
}

bool ObstacleIndex::buildGrid(double reach) {
  if (children_.empty() || !(reach >= 0.0) || !std::isfinite(reach)) return false;
  // Each child is listed in every cell its fat box grown by `grow` touches. The growth has a
  // slack over `reach`: a sensor's box is origin ± range in float, whose half-size can come
  // out a few ulps above the range, and the cell arithmetic rounds.
  const double accept = reach * (1.0 + 1e-5) + 0.5e-3;  // query half-sizes the grid answers
  const double grow = accept + 0.5e-3;
  double lx = std::numeric_limits<double>::infinity(), ly = lx, ux = -lx, uy = -lx;
  for (const FatBox& f : fat_) {
    lx = std::min(lx, f.lx - grow);
    ly = std::min(ly, f.ly - grow);
    ux = std::max(ux, f.ux + grow);
    uy = std::max(uy, f.uy + grow);
  }
  // An extent that is not finite (a body past float range: the loaders keep them within the
  // world) has no grid: the doubling below would never end. A finite one ends it in at most
  // ~1100 doublings (cell reaches the extent), so the build cannot run long.
  if (!std::isfinite(ux - lx) || !std::isfinite(uy - ly)) return false;
  // Cells of half the reach: a query's cell then holds few children beyond its box. Coarser
  // when the field or the listing would pass a budget proportional to the obstacle count
  // (a field of 1e5 m with 3 m of range would otherwise need 1e9 cells).
  const double n = static_cast<double>(children_.size());
  const double cell_budget = std::max(4096.0, 64.0 * n), listing_budget = std::max(65536.0, 256.0 * n);
  double cell = std::max(0.5 * reach, 0.1);
  // Cells a fat box of extent e is listed in, at most: (e + 2 grow) / cell + 2 per axis.
  const auto span = [&](float lo, float hi) { return (static_cast<double>(hi) - lo + 2.0 * grow) / cell + 2.0; };
  for (;;) {
    const double w = std::floor((ux - lx) / cell) + 1.0, h = std::floor((uy - ly) / cell) + 1.0;
    if (w * h <= cell_budget) {
      double listed = 0.0;
      for (const FatBox& f : fat_) listed += span(f.lx, f.ux) * span(f.ly, f.uy);
      if (listed <= listing_budget) break;
    }
    cell *= 2.0;
    if (!std::isfinite(cell)) return false;
  }
  reach_ = accept;
  lo_x_ = lx;
  lo_y_ = ly;
  cell_ = cell;
  w_ = static_cast<int>(std::floor((ux - lx) / cell)) + 1;
  h_ = static_cast<int>(std::floor((uy - ly) / cell)) + 1;

  // Counting sort into the cells: items stay in ascending child order within each cell.
  const auto cells = static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_);
  cell_begin_.assign(cells + 1, 0);
  const auto range = [&](const FatBox& f, int& x0, int& y0, int& x1, int& y1) {
    x0 = std::max(0, static_cast<int>(std::floor((f.lx - grow - lo_x_) / cell_)));
    y0 = std::max(0, static_cast<int>(std::floor((f.ly - grow - lo_y_) / cell_)));
    x1 = std::min(w_ - 1, static_cast<int>(std::floor((f.ux + grow - lo_x_) / cell_)));
    y1 = std::min(h_ - 1, static_cast<int>(std::floor((f.uy + grow - lo_y_) / cell_)));
  };
  for (const FatBox& f : fat_) {
    int x0, y0, x1, y1;
    range(f, x0, y0, x1, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) ++cell_begin_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(x) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_begin_[c + 1] += cell_begin_[c];
  cell_items_.resize(cell_begin_[cells]);
  std::vector<std::uint32_t> fill(cell_begin_.begin(), cell_begin_.end() - 1);
  for (std::size_t k = 0; k < fat_.size(); ++k) {
    int x0, y0, x1, y1;
    range(fat_[k], x0, y0, x1, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        cell_items_[fill[static_cast<std::size_t>(y) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(x)]++] =
            static_cast<std::uint32_t>(k);
  }
  return true;
}

void ObstacleIndex::queryTree(const b2AABB& box, std::vector<const ObstacleChild*>& out) const {
  Collector collector(tree_, out);
  tree_.Query(&collector, box);
}

void ObstacleIndex::query(const b2AABB& box, std::vector<const ObstacleChild*>& out) const {
  out.clear();
  if (children_.empty()) return;
  const double cx = 0.5 * (static_cast<double>(box.lowerBound.x) + static_cast<double>(box.upperBound.x));
  const double cy = 0.5 * (static_cast<double>(box.lowerBound.y) + static_cast<double>(box.upperBound.y));
  const double hx = 0.5 * (static_cast<double>(box.upperBound.x) - static_cast<double>(box.lowerBound.x));
  const double hy = 0.5 * (static_cast<double>(box.upperBound.y) - static_cast<double>(box.lowerBound.y));
  // A NaN box (a diverged robot) meets nothing; b2TestOverlap alone would say it meets all.
  if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(hx) || !std::isfinite(hy)) return;
  if (!(hx <= reach_ && hy <= reach_)) {  // larger than any sensor's box, or no grid
    queryTree(box, out);
    return;
  }
  // Any fat box that overlaps the query box contains its centre once grown by the half-size
  // (<= reach), so it is listed in the centre's cell; off the grid nothing is that near.
  const double fx = std::floor((cx - lo_x_) / cell_), fy = std::floor((cy - lo_y_) / cell_);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < w_ && fy < h_)) return;
  const std::size_t c = static_cast<std::size_t>(fy) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(fx);
  for (std::uint32_t k = cell_begin_[c]; k < cell_begin_[c + 1]; ++k) {
    const std::uint32_t i = cell_items_[k];
    const FatBox& f = fat_[i];
    if (overlaps(f.lx, f.ly, f.ux, f.uy, box)) out.push_back(&children_[i]);
  }
}

}  // namespace formsim::detail
