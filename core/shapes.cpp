#include "core/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace formsim {

namespace {

constexpr double kPi = std::numbers::pi;

const char* kindName(ShapeKind k) {
  switch (k) {
    case ShapeKind::Diamond: return "diamond";
    case ShapeKind::Line: return "line";
    case ShapeKind::Triangle: return "triangle";
    case ShapeKind::Circle: return "circle";
    case ShapeKind::V: return "V";
    case ShapeKind::Square: return "square";
    case ShapeKind::Grid: return "grid";
  }
  return "?";
}

[[noreturn]] void badCount(ShapeKind k, int count, const std::string& allowed) {
  throw std::invalid_argument(std::string(kindName(k)) + " formation cannot have " + std::to_string(count) +
                              " robots: " + allowed);
}

// Robots of one row across the travel direction: m sites s apart, centred on y = 0,
// listed from +y (left) to −y (right).
void addRow(std::vector<Vec2>& out, double x, int m, double s) {
  for (int k = 0; k < m; ++k) out.emplace_back(x, (0.5 * (m - 1) - k) * s);
}

// Lattice row of `sites` positions of which `m` (contiguous, centred) are filled.
void addPartialRow(std::vector<Vec2>& out, double x, int sites, int m, double s) {
  const int start = (sites - m) / 2;
  for (int k = start; k < start + m; ++k) out.emplace_back(x, (0.5 * (sites - 1) - k) * s);
}

void centre(std::vector<Vec2>& pts) {
  if (pts.empty()) return;
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  for (Vec2& p : pts) p -= c;
}

Vec2 centroidOf(const std::vector<Vec2>& pts) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : pts) c += p;
  return c / static_cast<double>(pts.size());
}

std::vector<Vec2> diamond(int n, double s) {
  // n = k² (rows 1..k..1) or n = k(k+1) (rows 1..k,k..1), k >= 2.
  const int k_sq = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
  const int k_el = static_cast<int>(std::floor(std::sqrt(static_cast<double>(n))));
  std::vector<int> rows;
  bool elongated = false;
  if (k_sq >= 2 && k_sq * k_sq == n) {
    for (int r = 1; r <= k_sq; ++r) rows.push_back(r);
    for (int r = k_sq - 1; r >= 1; --r) rows.push_back(r);
  } else if (k_el >= 2 && k_el * (k_el + 1) == n) {
    elongated = true;
    for (int r = 1; r <= k_el; ++r) rows.push_back(r);
    for (int r = k_el; r >= 1; --r) rows.push_back(r);
  } else {
    badCount(ShapeKind::Diamond, n,
             "a diamond has rows 1..k..1 (k² robots) or 1..k,k..1 (k(k+1) robots), k >= 2: 4, 6, 9, 12, 16, 20, 25, "
             "30, ...");
  }
  std::vector<Vec2> out;
  double x = 0.0;
  const double tri = s * std::sqrt(3.0) / 2.0;  // row step of a triangular lattice
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (r > 0) x -= (elongated && rows[r] == rows[r - 1]) ? s : tri;
    addRow(out, x, rows[r], s);
  }
  return out;
}

std::vector<Vec2> line(int n, double s, bool column) {
  if (n < 2) badCount(ShapeKind::Line, n, "a line needs at least 2 robots");
  std::vector<Vec2> out;
  for (int k = 0; k < n; ++k) {
    const double c = (0.5 * (n - 1) - k) * s;  // robot 0 at the left (+y) or front (+x) end
    out.push_back(column ? Vec2(c, 0.0) : Vec2(0.0, c));
  }
  return out;
}

std::vector<Vec2> triangle(int n, double s) {
  if (n < 3) badCount(ShapeKind::Triangle, n, "a triangle needs at least 3 robots");
  std::vector<Vec2> out;
  const double tri = s * std::sqrt(3.0) / 2.0;
  int left = n;
  for (int r = 1; left > 0; ++r) {
    const int m = std::min(r, left);
    addPartialRow(out, -(r - 1) * tri, r, m, s);
    left -= m;
  }
  return out;
}

std::vector<Vec2> circle(int n, double s, double radius) {
  if (n < 3) badCount(ShapeKind::Circle, n, "a circle needs at least 3 robots");
  const double R = radius > 0.0 ? radius : s / (2.0 * std::sin(kPi / n));  // chord = s
  std::vector<Vec2> out;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * kPi * k / n;
    out.emplace_back(R * std::cos(a), R * std::sin(a));
  }
  return out;
}

std::vector<Vec2> vee(int n, double s, double half_angle) {
  if (n < 3) badCount(ShapeKind::V, n, "a V needs at least 3 robots (apex and two arms)");
  std::vector<Vec2> out{Vec2::Zero()};
  const double c = std::cos(half_angle), sn = std::sin(half_angle);
  for (int k = 1; k < n; ++k) {
    const int along = (k + 1) / 2;            // 1, 1, 2, 2, 3, ...
    const double side = (k % 2 == 1) ? 1.0 : -1.0;  // odd: left arm (+y), even: right
    out.emplace_back(-along * s * c, side * along * s * sn);
  }
  return out;
}

std::vector<Vec2> square(int n, double s) {
  if (n < 4 || n % 4 != 0) badCount(ShapeKind::Square, n, "a square perimeter needs a multiple of 4 robots, >= 4");
  const int per_side = n / 4;
  const double L = per_side * s, h = 0.5 * L;
  // Counter-clockwise from the front-right corner: up the front side, then along the left,
  // down the rear, back along the right.
  const Vec2 corners[4] = {Vec2(h, -h), Vec2(h, h), Vec2(-h, h), Vec2(-h, -h)};
  std::vector<Vec2> out;
  for (int side = 0; side < 4; ++side) {
    const Vec2& a = corners[side];
    const Vec2& b = corners[(side + 1) % 4];
    for (int k = 0; k < per_side; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / per_side));
  }
  return out;
}

std::vector<Vec2> grid(int n, double s, int columns) {
  if (n < 1) badCount(ShapeKind::Grid, n, "a grid needs at least 1 robot");
  const int c = columns > 0 ? columns : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  std::vector<Vec2> out;
  int left = n;
  for (int r = 0; left > 0; ++r) {
    const int m = std::min(c, left);
    addPartialRow(out, -r * s, c, m, s);
    left -= m;
  }
  return out;
}

std::vector<std::vector<int>> emptyLists(std::size_t n) { return std::vector<std::vector<int>>(n); }

void link(std::vector<std::vector<int>>& nb, int a, int b) {
  auto add = [&](int from, int to) {
    auto& l = nb[static_cast<std::size_t>(from)];
    if (from != to && std::find(l.begin(), l.end(), to) == l.end()) l.push_back(to);
  };
  add(a, b);
  add(b, a);
}

// Indices sorted by key (ties by index): deterministic.
std::vector<int> sortedBy(const std::vector<double>& key) {
  std::vector<int> idx(key.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return key[a] < key[b]; });
  return idx;
}

std::vector<std::vector<int>> chainNeighbors(const std::vector<Vec2>& pts) {
  // Principal axis of the points (largest eigenvector of the 2×2 scatter matrix).
  const Vec2 c = centroidOf(pts);
  double sxx = 0, sxy = 0, syy = 0;
  for (const Vec2& p : pts) {
    const Vec2 d = p - c;
    sxx += d.x() * d.x();
    sxy += d.x() * d.y();
    syy += d.y() * d.y();
  }
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const Vec2 axis(std::cos(angle), std::sin(angle));
  std::vector<double> key;
  for (const Vec2& p : pts) key.push_back(-(p - c).dot(axis));
  const auto order = sortedBy(key);
  auto nb = emptyLists(pts.size());
  for (std::size_t k = 1; k < order.size(); ++k) link(nb, order[k - 1], order[k]);
  return nb;
}

std::vector<std::vector<int>> ringNeighbors(const std::vector<Vec2>& pts) {
  const Vec2 c = centroidOf(pts);
  std::vector<double> key;
  for (const Vec2& p : pts) key.push_back(std::atan2(p.y() - c.y(), p.x() - c.x()));
  const auto order = sortedBy(key);
  auto nb = emptyLists(pts.size());
  for (std::size_t k = 0; k < order.size(); ++k) link(nb, order[k], order[(k + 1) % order.size()]);
  return nb;
}

std::vector<std::vector<int>> veeNeighbors(const std::vector<Vec2>& pts) {
  int apex = 0;
  for (int k = 1; k < static_cast<int>(pts.size()); ++k) {
    const Vec2& p = pts[static_cast<std::size_t>(k)];
    const Vec2& a = pts[static_cast<std::size_t>(apex)];
    if (p.x() > a.x() || (p.x() == a.x() && std::abs(p.y()) < std::abs(a.y()))) apex = k;
  }
  const Vec2 a = pts[static_cast<std::size_t>(apex)];
  std::vector<int> arm[2];
  std::vector<double> dist(pts.size(), 0.0);
  for (int k = 0; k < static_cast<int>(pts.size()); ++k) {
    if (k == apex) continue;
    const Vec2& p = pts[static_cast<std::size_t>(k)];
    dist[static_cast<std::size_t>(k)] = (p - a).norm();
    arm[p.y() >= a.y() ? 0 : 1].push_back(k);  // points level with the apex join the left arm
  }
  auto nb = emptyLists(pts.size());
  for (auto& side : arm) {
    std::stable_sort(side.begin(), side.end(), [&](int x, int y) { return dist[x] < dist[y]; });
    int prev = apex;
    for (int k : side) {
      link(nb, prev, k);
      prev = k;
    }
  }
  return nb;
}

std::vector<std::vector<int>> latticeNeighbors(const std::vector<Vec2>& pts) {
  const std::size_t n = pts.size();
  double dmin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double d = (pts[i] - pts[j]).norm();
      if (d > 0.0) dmin = std::min(dmin, d);
    }
  auto nb = emptyLists(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double d = (pts[i] - pts[j]).norm();
      if (d > 0.0 && d <= dmin * (1.0 + 1e-6)) link(nb, static_cast<int>(i), static_cast<int>(j));
    }
  return nb;
}

}  // namespace

Formation makeShape(const ShapeParams& p) {
  if (p.count < 1) throw std::invalid_argument("formation: count must be >= 1, got " + std::to_string(p.count));
  if (!(p.spacing > 0.0) || std::isinf(p.spacing))
    throw std::invalid_argument("formation: spacing must be finite and > 0 m, got " + std::to_string(p.spacing));
  if (!(p.radius >= 0.0) || std::isinf(p.radius))
    throw std::invalid_argument("formation: radius must be finite and >= 0 m, got " + std::to_string(p.radius));
  if (!(p.v_angle > 0.0 && p.v_angle < 0.5 * kPi))
    throw std::invalid_argument("formation: V half-angle must be in (0, pi/2) rad, got " + std::to_string(p.v_angle));
  if (p.columns < 0)
    throw std::invalid_argument("formation: grid columns must be >= 0, got " + std::to_string(p.columns));

  Formation f;
  switch (p.kind) {
    case ShapeKind::Diamond: f.offsets = diamond(p.count, p.spacing); break;
    case ShapeKind::Line: f.offsets = line(p.count, p.spacing, p.column); break;
    case ShapeKind::Triangle: f.offsets = triangle(p.count, p.spacing); break;
    case ShapeKind::Circle: f.offsets = circle(p.count, p.spacing, p.radius); break;
    case ShapeKind::V: f.offsets = vee(p.count, p.spacing, p.v_angle); break;
    case ShapeKind::Square: f.offsets = square(p.count, p.spacing); break;
    case ShapeKind::Grid: f.offsets = grid(p.count, p.spacing, p.columns); break;
  }
  centre(f.offsets);  // the leader sits at the formation's centroid
  f.neighbors = defaultNeighbors(f.offsets, p.kind);
  return f;
}

std::vector<std::vector<int>> defaultNeighbors(const std::vector<Vec2>& offsets, ShapeKind kind) {
  if (offsets.size() <= 1) return emptyLists(offsets.size());
  switch (kind) {
    case ShapeKind::Line: return chainNeighbors(offsets);
    case ShapeKind::Circle:
    case ShapeKind::Square: return ringNeighbors(offsets);
    case ShapeKind::V: return veeNeighbors(offsets);
    case ShapeKind::Diamond:
    case ShapeKind::Triangle:
    case ShapeKind::Grid: return latticeNeighbors(offsets);
  }
  return emptyLists(offsets.size());
}

std::vector<std::vector<int>> rigidNeighbors(const std::vector<Vec2>& offsets) {
  const int n = static_cast<int>(offsets.size());
  if (n > kMaxRigidNeighborsRobots)
    throw std::invalid_argument("rigidNeighbors: at most " + std::to_string(kMaxRigidNeighborsRobots) + " offsets, found " +
                                std::to_string(n));
  auto nb = emptyLists(offsets.size());
  if (n < 2) return nb;
  struct Pair {
    double d;
    int i, j;
  };
  std::vector<Pair> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      pairs.push_back({(offsets[static_cast<std::size_t>(i)] - offsets[static_cast<std::size_t>(j)]).norm(), i, j});
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });

  // Greedy: keep a pair when its rigidity-matrix row is independent of the rows kept so
  // far (orthonormal basis by Gram–Schmidt, applied twice for stability).
  const int required = 2 * n - 3;
  std::vector<Eigen::VectorXd> basis;
  for (const Pair& pr : pairs) {
    if (static_cast<int>(basis.size()) >= required) break;
    if (pr.d == 0.0) continue;
    Eigen::VectorXd row = Eigen::VectorXd::Zero(2 * n);
    const Vec2 diff = offsets[static_cast<std::size_t>(pr.i)] - offsets[static_cast<std::size_t>(pr.j)];
    row.segment<2>(2 * pr.i) = diff;
    row.segment<2>(2 * pr.j) = -diff;
    const double norm0 = row.norm();
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& b : basis) row -= b.dot(row) * b;
    const double rn = row.norm();
    if (rn > 1e-9 * norm0) {
      basis.push_back(row / rn);
      link(nb, pr.i, pr.j);
    }
  }
  return nb;
}

}  // namespace formsim
