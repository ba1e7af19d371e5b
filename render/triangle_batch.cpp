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
  std::vector<PixelPoint> table(static_cast<std::size_t>(segments) + 1);
  for (int k = 0; k <= segments; ++k) {
    const double a = 2.0 * std::numbers::pi * (k % segments) / segments;
    table[static_cast<std::size_t>(k)] = {static_cast<float>(std::cos(a)),
                                          static_cast<float>(std::sin(a))};
  }
  return circles_.emplace(segments, std::move(table)).first->second;
}

void TriangleBatch::triangle(PixelPoint a, PixelPoint b, PixelPoint c, palette::Rgba8 color) {
  push(a, color);
  push(b, color);
  push(c, color);
}

void TriangleBatch::quad(PixelPoint a, PixelPoint b, PixelPoint c, PixelPoint d,
                         palette::Rgba8 color) {
  triangle(a, b, c, color);
  triangle(a, c, d, color);
}

void TriangleBatch::rect(float x0, float y0, float x1, float y1, palette::Rgba8 color) {
  quad({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, color);
}

void TriangleBatch::disk(PixelPoint center, float r, int segments, palette::Rgba8 color) {
  assert(segments >= 3);
  const auto& u = unitCircle(segments);
  for (int k = 0; k < segments; ++k) {
    const PixelPoint p0{center.x + r * u[k].x, center.y + r * u[k].y};
    const PixelPoint p1{center.x + r * u[k + 1].x, center.y + r * u[k + 1].y};
    triangle(center, p0, p1, color);
  }
}

void TriangleBatch::ring(PixelPoint center, float r_in, float r_out, int segments,
                         palette::Rgba8 color) {
  assert(segments >= 3);
  const auto& u = unitCircle(segments);
  for (int k = 0; k < segments; ++k) {
    const PixelPoint o0{center.x + r_out * u[k].x, center.y + r_out * u[k].y};
    const PixelPoint o1{center.x + r_out * u[k + 1].x, center.y + r_out * u[k + 1].y};
    const PixelPoint i0{center.x + r_in * u[k].x, center.y + r_in * u[k].y};
    const PixelPoint i1{center.x + r_in * u[k + 1].x, center.y + r_in * u[k + 1].y};
    quad(i0, o0, o1, i1, color);
  }
}

void TriangleBatch::polyline(const std::vector<PixelPoint>& points, float width,
                             palette::Rgba8 color, bool closed, float alpha_first,
                             float alpha_last) {
  // Distinct consecutive points, keeping each point's original index for the alpha ramp.
  std::vector<PixelPoint> p;
  std::vector<float> t;  // position along the original list, 0..1
  p.reserve(points.size());
  t.reserve(points.size());
  const float denom = points.size() > 1 ? static_cast<float>(points.size() - 1) : 1.0f;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PixelPoint q = points[i];
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) continue;
    if (!p.empty() && std::hypot(q.x - p.back().x, q.y - p.back().y) < 1e-3f) continue;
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
  std::vector<PixelPoint> off(n);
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
  for (std::size_t s = 0; s < segs; ++s) {
    const std::size_t i = s, j = (s + 1) % n;
    const palette::Rgba8 ci =
        scaleAlpha(color, alpha_first + (alpha_last - alpha_first) * t[i]);
    const palette::Rgba8 cj =
        scaleAlpha(color, alpha_first + (alpha_last - alpha_first) * t[j]);
    const PixelPoint li{p[i].x + off[i].x, p[i].y + off[i].y};
    const PixelPoint ri{p[i].x - off[i].x, p[i].y - off[i].y};
    const PixelPoint lj{p[j].x + off[j].x, p[j].y + off[j].y};
    const PixelPoint rj{p[j].x - off[j].x, p[j].y - off[j].y};
    push(li, ci);
    push(ri, ci);
    push(rj, cj);
    push(li, ci);
    push(rj, cj);
    push(lj, cj);
  }
}

}  // namespace formsim::render
