#pragma once
// A growing list of coloured triangles in pixel coordinates, drawn later with one
// glDrawElements call. Indexed: shapes share their vertices (a disk of n segments is n + 1
// vertices, a polyline two per point), since llvmpipe's per-vertex work is a large part
// of a dense frame's cost. Triangles are rasterized in the order they were added, so adding
// layers bottom to top gives painter's-algorithm compositing with alpha blending.
// All shapes are tessellated on the CPU here (disks, rings, thick polylines with miter
// joins), so the GL side needs no state changes between shapes.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "render/palette.hpp"

namespace formsim::render {

/// A point in the (supersampled) framebuffer's pixel coordinates: x to the right, y down.
struct PixelPoint {
  float x = 0;
  float y = 0;
};

/// Interleaved vertex as glVertexPointer(2, GL_FLOAT, 12) / glColorPointer(4, GL_UNSIGNED_BYTE, 12) read it.
struct BatchVertex {
  float x, y;
  std::uint8_t rgba[4];
};
static_assert(sizeof(BatchVertex) == 12, "BatchVertex must be tightly packed");

class TriangleBatch {
 public:
  /// Removes all triangles (keeps the memory and the circle tables).
  void clear() {
    vertices_.clear();
    indices_.clear();
  }

  const std::vector<BatchVertex>& vertices() const { return vertices_; }
  /// Three per triangle, into vertices(), in drawing order.
  const std::vector<std::uint32_t>& indices() const { return indices_; }

  void triangle(PixelPoint a, PixelPoint b, PixelPoint c, palette::Rgba8 color);

  /// Quad a-b-c-d (in order around its boundary), as two triangles.
  void quad(PixelPoint a, PixelPoint b, PixelPoint c, PixelPoint d, palette::Rgba8 color);

  /// Axis-aligned rectangle [x0, x1] × [y0, y1].
  void rect(float x0, float y0, float x1, float y1, palette::Rgba8 color);

  /// Filled disk of radius r [px] as a fan of `segments` triangles (>= 3).
  void disk(PixelPoint center, float r, int segments, palette::Rgba8 color);

  /// Annulus between radii r_in < r_out [px].
  void ring(PixelPoint center, float r_in, float r_out, int segments, palette::Rgba8 color);

  /// Thick polyline of full width `width` [px] centred on the points, with miter joins
  /// (a miter longer than 2 half-widths is clipped to that length) and butt ends. closed:
  /// the last point joins the first. Points closer than min_step [px] to the previous
  /// kept point are skipped (the last point is always kept), which bounds the triangle
  /// count of long, densely sampled trails by their length on screen. Colour per point:
  /// alpha goes linearly from alpha_first (first point) to alpha_last (last point) by the
  /// point's index in `points`, each multiplying the colour's own alpha; use 1, 1 for a
  /// uniform line.
  void polyline(const std::vector<PixelPoint>& points, float width, palette::Rgba8 color,
                bool closed, float alpha_first = 1.0f, float alpha_last = 1.0f,
                float min_step = 1e-3f);

  /// Number of segments for a circle of radius r [px] whose polygon deviates from the
  /// true circle by at most `tolerance` [px] (sagitta r (1 − cos(π/n)) ≤ tolerance),
  /// clamped to [8, 256].
  static int segmentsFor(float r, float tolerance = 0.25f);

 private:
  // cos/sin of k·2π/n, k = 0..n-1, per n.
  const std::vector<PixelPoint>& unitCircle(int segments);
  // Appends a vertex, returns its index.
  std::uint32_t push(PixelPoint p, palette::Rgba8 c) {
    vertices_.push_back({p.x, p.y, {c[0], c[1], c[2], c[3]}});
    return static_cast<std::uint32_t>(vertices_.size() - 1);
  }
  void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    indices_.push_back(a);
    indices_.push_back(b);
    indices_.push_back(c);
  }

  std::vector<BatchVertex> vertices_;
  std::vector<std::uint32_t> indices_;
  std::unordered_map<int, std::vector<PixelPoint>> circles_;
  std::vector<PixelPoint> scratch_points_, scratch_offsets_;  // polyline's, reused
  std::vector<float> scratch_t_;
};

}  // namespace formsim::render
