#include "core/procrustes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/metrics.hpp"

namespace formsim {

namespace {

Vec2 centroidOf(std::span<const Vec2> pts) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : pts) c += p;
  return c / static_cast<double>(pts.size());
}

/// The best proper rotation of `o` (centred, possibly mirrored: y negated) onto `h` (centred):
/// its angle, the RMS residual after it, and C, S of the header.
struct RotationFit {
  double angle = 0.0, rms = 0.0, c = 0.0, s = 0.0;
};

RotationFit fitRotation(std::span<const Vec2> h, std::span<const Vec2> o, bool mirror) {
  RotationFit f;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Vec2 oi(o[i].x(), mirror ? -o[i].y() : o[i].y());
    f.c += oi.dot(h[i]);
    f.s += oi.x() * h[i].y() - oi.y() * h[i].x();
  }
  f.angle = wrapAngle(std::atan2(f.s, f.c));
  const double cs = std::cos(f.angle), sn = std::sin(f.angle);
  double sum = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Vec2 oi(o[i].x(), mirror ? -o[i].y() : o[i].y());
    const Vec2 fitted(cs * oi.x() - sn * oi.y(), sn * oi.x() + cs * oi.y());
    sum += (h[i] - fitted).squaredNorm();
  }
  f.rms = std::sqrt(sum / static_cast<double>(h.size()));
  return f;
}

}  // namespace

ProcrustesFit procrustesFit(std::span<const Vec2> points, std::span<const Vec2> offsets) {
  if (points.size() != offsets.size())
    throw std::invalid_argument("procrustesFit: " + std::to_string(points.size()) + " points but " +
                                std::to_string(offsets.size()) + " offsets");
  ProcrustesFit fit;
  if (points.empty()) return fit;
  const Vec2 hc = centroidOf(points), oc = centroidOf(offsets);
  std::vector<Vec2> h(points.size()), o(points.size());
  double o_sq = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    h[i] = points[i] - hc;
    o[i] = offsets[i] - oc;
    o_sq += o[i].squaredNorm();
  }
  fit.points_centroid = hc;
  fit.offsets_centroid = oc;
  const RotationFit proper = fitRotation(h, o, false);
  const RotationFit mirrored = fitRotation(h, o, true);
  fit.error = proper.rms;
  fit.rotation = proper.angle;
  fit.mirrored = mirrored.rms < proper.rms;
  fit.error_mirrored = std::min(proper.rms, mirrored.rms);
  // The better similarity fit of the two (header): a mirror image keeps its size.
  fit.scale = o_sq > 0.0 ? std::max(std::hypot(proper.c, proper.s), std::hypot(mirrored.c, mirrored.s)) / o_sq : 1.0;
  return fit;
}

Vec2 fittedPlace(const ProcrustesFit& fit, const Vec2& offset) {
  return fit.points_centroid + rotate(offset - fit.offsets_centroid, fit.rotation);
}

}  // namespace formsim
