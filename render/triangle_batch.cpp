#include "render/triangle_batch.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace formsim::render {

namespace {

palette::Rgba8 scaleAlpha(palette::Rgba8 c, float f) {
  c[3] = static_cast<std::uint8_t>(std::lround(std::clamp(f, 0.0f, 1.0f) * c[3]));
  return c;
}

}  // namespace

int TriangleBatch::segmentsFor(float r, float tolerance) {
  if (!(r > tolerance)) return 8;
  const double n = std::numbers::pi / std::acos(1.0 - static_cast<double>(tolerance) / r);
  return std::clamp(static_cast<int>(std::ceil(n)), 8, 256);
}

const std::vector<PixelPoint>& TriangleBatch::unitCircle(int segments) {
  auto it = circles_.find(segments);
  if (it != circles_.end()) return it->second;
  std::vector<PixelPoint> table(static_cast<std::size_t>(segments));
  for (int k = 0; k < segments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / segments;
    table[static_cast<std::size_t>(k)] = {static_cast<float>(std::cos(a)),
                                          static_cast<float>(std::sin(a))};
  }
  return circles_.emplace(segments, std::move(table)).first->second;
}

void TriangleBatch::triangle(PixelPoint a, PixelPoint b, PixelPoint c, palette::Rgba8 color) {
  const std::uint32_t i = push(a, color);
  push(b, color);
  push(c, color);
  tri(i, i + 1, i + 2);
}

void TriangleBatch::quad(PixelPoint a, PixelPoint b, PixelPoint c, PixelPoint d,
                         palette::Rgba8 color) {
  const std::uint32_t i = push(a, color);
  push(b, color);
  push(c, color);
  push(d, color);
  tri(i, i + 1, i + 2);
  tri(i, i + 2, i + 3);
}

void TriangleBatch::rect(float x0, float y0, float x1, float y1, palette::Rgba8 color) {
  quad({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, color);
}

void TriangleBatch::disk(PixelPoint center, float r, int segments, palette::Rgba8 color) {
  assert(segments >= 3);
  const auto& u = unitCircle(segments);
  const std::uint32_t c = push(center, color);
  for (int k = 0; k < segments; ++k) push({center.x + r * u[k].x, center.y + r * u[k].y}, color);
  const auto n = static_cast<std::uint32_t>(segments);
  for (std::uint32_t k = 0; k < n; ++k) tri(c, c + 1 + k, c + 1 + (k + 1) % n);
}

void TriangleBatch::ring(PixelPoint center, float r_in, float r_out, int segments,
                         palette::Rgba8 color) {
  assert(segments >= 3);
  const auto& u = unitCircle(segments);
  const auto base = static_cast<std::uint32_t>(vertices_.size());
  for (int k = 0; k < segments; ++k) {
    push({center.x + r_in * u[k].x, center.y + r_in * u[k].y}, color);    // 2k: inner
    push({center.x + r_out * u[k].x, center.y + r_out * u[k].y}, color);  // 2k+1: outer
  }
  const auto n = static_cast<std::uint32_t>(segments);
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t i0 = base + 2 * k, o0 = i0 + 1;
    const std::uint32_t i1 = base + 2 * ((k + 1) % n), o1 = i1 + 1;
    tri(i0, o0, o1);
    tri(i0, o1, i1);
  }
}

void TriangleBatch::polyline(const std::vector<PixelPoint>& points, float width,
                             palette::Rgba8 color, bool closed, float alpha_first,
                             float alpha_last, float min_step) {
  // Distinct consecutive points, keeping each point's original index for the alpha ramp.
  // (Scratch kept between calls: a frame has a polyline per trail.)
  std::vector<PixelPoint>& p = scratch_points_;
  std::vector<float>& t = scratch_t_;  // position along the original list, 0..1
  p.clear();
  t.clear();
  const float denom = points.size() > 1 ? static_cast<float>(points.size() - 1) : 1.0f;
  min_step = std::max(min_step, 1e-3f);
  // Squared distances: the same test as hypot(dx, dy) < limit without its cost.
  const float min_step2 = min_step * min_step, eps2 = 1e-3f * 1e-3f;
  std::size_t last_finite = points.size();
  for (std::size_t i = points.size(); i-- > 0;) {
    if (std::isfinite(points[i].x) && std::isfinite(points[i].y)) { last_finite = i; break; }
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PixelPoint q = points[i];
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) continue;
    if (!p.empty()) {
      const float dx = q.x - p.back().x, dy = q.y - p.back().y;
      const float step2 = dx * dx + dy * dy;
      if (step2 < eps2) continue;
      if (step2 < min_step2 && i != last_finite) continue;
      if (step2 < min_step2 && p.size() > 1) {  // the last point replaces a too-close one
        p.back() = q;
        t.back() = static_cast<float>(i) / denom;
        continue;
      }
    }
    p.push_back(q);
    t.push_back(static_cast<float>(i) / denom);
  }
  if (closed && p.size() > 2 &&
      std::hypot(p.front().x - p.back().x, p.front().y - p.back().y) < 1e-3f) {
    p.pop_back();
    t.pop_back();
  }
  const std::size_t n = p.size();
  if (n < 2) return;
  closed = closed && n > 2;
  const float hw = 0.5f * width;

  // Unit left normal of segment i -> i+1 (wrapping when closed).
  auto normal = [&](std::size_t i) {
    const PixelPoint a = p[i], b = p[(i + 1) % n];
    const float dx = b.x - a.x, dy = b.y - a.y;
    const float len = std::hypot(dx, dy);
    return PixelPoint{-dy / len, dx / len};
  };
  // Offset vector at point i: the miter of its two segments (or the segment normal at
  // an open end), scaled so the line keeps its width along both segments.
  std::vector<PixelPoint>& off = scratch_offsets_;
  off.resize(n);
  const std::size_t segs = closed ? n : n - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const bool has_in = closed || i > 0;
    const bool has_out = closed || i + 1 < n;
    const PixelPoint nin = has_in ? normal((i + n - 1) % n) : normal(i);
    const PixelPoint nout = has_out ? normal(i) : nin;
    PixelPoint m{nin.x + nout.x, nin.y + nout.y};
    const float mlen = std::hypot(m.x, m.y);
    if (mlen < 1e-4f) {
      off[i] = {nout.x * hw, nout.y * hw};  // a full reversal: no miter exists
      continue;
    }
    m = {m.x / mlen, m.y / mlen};
    const float cos_half = m.x * nout.x + m.y * nout.y;
    const float len = std::min(hw / std::max(cos_half, 1e-4f), 2.0f * hw);
    off[i] = {m.x * len, m.y * len};
  }
  // Two vertices per point (left, right of the line), shared by adjacent segments.
  const auto base = static_cast<std::uint32_t>(vertices_.size());
  for (std::size_t i = 0; i < n; ++i) {
    const palette::Rgba8 c = scaleAlpha(color, alpha_first + (alpha_last - alpha_first) * t[i]);
    push({p[i].x + off[i].x, p[i].y + off[i].y}, c);
    push({p[i].x - off[i].x, p[i].y - off[i].y}, c);
  }
  for (std::size_t s = 0; s < segs; ++s) {
    const auto i = base + 2 * static_cast<std::uint32_t>(s);
    const auto j = base + 2 * static_cast<std::uint32_t>((s + 1) % n);
    tri(i, i + 1, j + 1);  // left_i, right_i, right_j
    tri(i, j + 1, j);      // left_i, right_j, left_j
  }
}

}  // namespace formsim::render
