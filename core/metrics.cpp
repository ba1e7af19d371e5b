#include "core/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace formsim {

namespace {
void requireSameSize(std::size_t a, std::size_t b, const char* what) {
  if (a != b)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(a) + " positions but " +
                                std::to_string(b) + " offsets");
}

void requireEdgeInRange(const Edge& e, std::size_t n, const char* what) {
  if (e.i < 0 || e.j < 0 || static_cast<std::size_t>(e.i) >= n || static_cast<std::size_t>(e.j) >= n)
    throw std::invalid_argument(std::string(what) + ": edge (" + std::to_string(e.i) + ", " +
                                std::to_string(e.j) + ") out of range for " + std::to_string(n) + " robots");
}

Vec2 centroid(std::span<const Vec2> pts) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : pts) c += p;
  return pts.empty() ? c : Vec2(c / static_cast<double>(pts.size()));
}
}  // namespace

double formationError(std::span<const Vec2> p_WH, const Vec2& p_WVL, std::span<const Vec2> offset_W) {
  requireSameSize(p_WH.size(), offset_W.size(), "formationError");
  if (p_WH.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < p_WH.size(); ++i) sum += (p_WH[i] - (p_WVL + offset_W[i])).squaredNorm();
  return std::sqrt(sum / static_cast<double>(p_WH.size()));
}

double shapeError(std::span<const Vec2> p_WH, std::span<const Vec2> offset_W) {
  requireSameSize(p_WH.size(), offset_W.size(), "shapeError");
  if (p_WH.empty()) return 0.0;
  const Vec2 hc = centroid(p_WH), oc = centroid(offset_W);
  double sum = 0.0;
  for (std::size_t i = 0; i < p_WH.size(); ++i) sum += ((p_WH[i] - hc) - (offset_W[i] - oc)).squaredNorm();
  return std::sqrt(sum / static_cast<double>(p_WH.size()));
}

double edgeDistanceError(std::span<const Vec2> p_WH, const std::vector<Edge>& edges) {
  if (edges.empty()) return 0.0;
  double sum = 0.0;
  for (const Edge& e : edges) {
    requireEdgeInRange(e, p_WH.size(), "edgeDistanceError");
    const double err = (p_WH[e.i] - p_WH[e.j]).norm() - e.distance;
    sum += err * err;
  }
  return std::sqrt(sum / static_cast<double>(edges.size()));
}

double maxRelativeEdgeError(std::span<const Vec2> p_WH, const std::vector<Edge>& edges) {
  double worst = 0.0;
  for (const Edge& e : edges) {
    requireEdgeInRange(e, p_WH.size(), "maxRelativeEdgeError");
    if (!(e.distance > 0.0)) throw std::invalid_argument("maxRelativeEdgeError: edge distance must be > 0");
    worst = std::max(worst, std::abs((p_WH[e.i] - p_WH[e.j]).norm() - e.distance) / e.distance);
  }
  return worst;
}

PlacementFit fitPlacement(std::span<const Vec2> p_WH, std::span<const Vec2> offsets) {
  requireSameSize(p_WH.size(), offsets.size(), "fitPlacement");
  PlacementFit fit;
  if (p_WH.empty()) return fit;
  fit.centroid = centroid(p_WH);
  const Vec2 oc = centroid(offsets);
  // 2-D Procrustes: the rotation R(φ) minimising Σ‖R o'_i − h'_i‖² has
  // tan φ = Σ (o' × h') / Σ (o' · h').
  double s = 0.0, c = 0.0;
  for (std::size_t i = 0; i < p_WH.size(); ++i) {
    const Vec2 o = offsets[i] - oc, h = p_WH[i] - fit.centroid;
    c += o.dot(h);
    s += o.x() * h.y() - o.y() * h.x();
  }
  fit.orientation = wrapAngle(std::atan2(s, c));
  return fit;
}

Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

double wrapAngle(double angle) {
  constexpr double kPi = std::numbers::pi;
  double a = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace formsim
