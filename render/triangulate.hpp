#pragma once
// Triangulation of a simple polygon by ear clipping, for filling obstacle outlines
// (which may be concave) with one batch of triangles.

#include <array>
#include <vector>

#include "render/scene.hpp"

namespace formsim::render {

/// Triangles (indices into `polygon`) covering a simple polygon given in either
/// orientation; the polygon is implicitly closed. Repeated consecutive vertices and
/// collinear vertices are allowed. Every returned triangle is counter-clockwise in world
/// coordinates. Fewer than 3 distinct vertices give no triangles. For a self-intersecting
/// input (invalid, but it must not hang or crash) the remaining vertices are fanned.
/// O(n²) per ear, meant for obstacle outlines of tens of vertices.
std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<Point>& polygon);

}  // namespace formsim::render
