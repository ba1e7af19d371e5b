#include "render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace formsim::render {

namespace {

// Axis-aligned bounding box accumulated over finite points only (a NaN from the
// simulation must not make the whole view NaN).
struct Bounds {
  double lo_x = std::numeric_limits<double>::infinity();
  double lo_y = std::numeric_limits<double>::infinity();
  double hi_x = -std::numeric_limits<double>::infinity();
  double hi_y = -std::numeric_limits<double>::infinity();

  void add(const Point& p, double r = 0.0) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(r)) return;
    r = std::max(r, 0.0);
    lo_x = std::min(lo_x, p.x - r);
    lo_y = std::min(lo_y, p.y - r);
    hi_x = std::max(hi_x, p.x + r);
    hi_y = std::max(hi_y, p.y + r);
  }
  bool empty() const { return !(lo_x <= hi_x); }
};

}  // namespace

CameraView fitCamera(const Scene& s, int width, int height, double margin_fraction) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("fitCamera: width and height must be > 0 pixels (got " +
                                std::to_string(width) + "x" + std::to_string(height) + ")");
  }
  if (!(margin_fraction >= 0.0 && margin_fraction <= 0.45)) {
    throw std::invalid_argument("fitCamera: margin_fraction must be in [0, 0.45] (got " +
                                std::to_string(margin_fraction) + ")");
  }
  Bounds b;
  for (const auto& o : s.polygons)
    for (const auto& p : o.outline) b.add(p);
  for (const auto& c : s.circles) b.add(c.center, c.radius);
  for (const auto& r : s.robots) {
    b.add(r.p_WA, r.radius);
    b.add(r.p_WH);
  }
  if (s.has_leader) b.add(s.leader);
  for (const auto& p : s.leader_path) b.add(p);
  for (const auto& t : s.trails)
    for (const auto& p : t) b.add(p);
  for (const auto& p : s.formation_places) b.add(p);
  for (const auto& p : s.collision_marks) b.add(p);

  CameraView view;
  if (b.empty()) {
    view.center = {0.0, 0.0};
    view.meters_per_pixel = 10.0 / width;
    return view;
  }
  // A degenerate box (one point, or all points on a line) still gets a finite zoom.
  const double min_extent = 2.0;  // [m]
  double ex = b.hi_x - b.lo_x;
  double ey = b.hi_y - b.lo_y;
  if (ex < min_extent && ey < min_extent) ex = ey = min_extent;
  view.center = {0.5 * (b.lo_x + b.hi_x), 0.5 * (b.lo_y + b.hi_y)};
  const double usable_w = width * (1.0 - 2.0 * margin_fraction);
  const double usable_h = height * (1.0 - 2.0 * margin_fraction);
  view.meters_per_pixel = std::max(ex / usable_w, ey / usable_h);
  return view;
}

}  // namespace formsim::render
