// `robots.start` — explicit initial states, or random ones drawn from the seed
// (docs/scenario-format.md, "robots"). Every start keeps the chassis clear of every
// obstacle and of the other robots.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>

#include "core/rng.hpp"
#include "scenario/sections.hpp"

namespace formsim::scenario_yaml {
namespace {

// Rejection sampling gives up after this many draws for one robot: enough to fill a region
// to a density far beyond what a formation start needs, small enough to fail in
// milliseconds when the region (minus obstacles) cannot hold the robots.
constexpr int kTriesPerRobot = 1000;

// Uniform grid of cell size `cell` over robot positions: the neighbours within `cell` of a
// point are in its own and the 8 surrounding cells, so each check is O(1) on average.
class PointGrid {
 public:
  explicit PointGrid(double cell) : cell_(cell) {}

  void insert(int index, const Vec2& p) { cells_[key(cellOf(p.x()), cellOf(p.y()))].push_back(index); }

  /// The first stored point nearer than `distance` (<= cell) to p, or −1.
  int nearerThan(const std::vector<Vec2>& points, const Vec2& p, double distance) const {
    const long long cx = cellOf(p.x()), cy = cellOf(p.y());
    int found = -1;
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (int j : it->second)
          if ((points[j] - p).norm() < distance && (found < 0 || j < found)) found = j;
      }
    }
    return found;
  }

 private:
  long long cellOf(double x) const { return static_cast<long long>(std::floor(x / cell_)); }
  static std::uint64_t key(long long cx, long long cy) {
    return mix64(static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint64_t>(cy));
  }

  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

// The first obstacle the chassis circle (radius r around p) overlaps, or −1; `clearance`
// receives that obstacle's signed distance to p [m].
int overlappedObstacle(const std::vector<Obstacle>& obstacles, const Vec2& p, double r, double* clearance) {
  for (std::size_t m = 0; m < obstacles.size(); ++m) {
    double d = signedDistance(obstacles[m], p);
    if (d < r) {
      if (clearance) *clearance = d;
      return static_cast<int>(m);
    }
  }
  return -1;
}

UnicycleState readState(const Value& value) {
  UnicycleState state;
  if (value.isList()) {
    if (value.node().size() != 3) value.expected("a start [x, y, theta] (theta in radians) or {x, y, theta_deg}");
    auto parts = value.list(3, 3);
    state.p_WA = Vec2(parts[0].number(coordinateRange()), parts[1].number(coordinateRange()));
    state.theta = parts[2].number(headingRange());
    return state;
  }
  if (!value.isMap()) value.expected("a start [x, y, theta] (theta in radians) or {x, y, theta_deg}");
  MapReader map = value.map({"x", "y", "theta", "theta_deg"});
  state.p_WA = Vec2(map.require("x").number(coordinateRange()), map.require("y").number(coordinateRange()));
  state.theta = map.angle("theta", "theta_deg", headingRange()).value_or(0.0);
  return state;
}

StartSpec explicitStarts(const Value& start, int count, double r, const std::vector<Obstacle>& obstacles) {
  if (static_cast<int>(start.node().size()) != count)
    start.expected("a list of " + std::to_string(count) + " starts (one per robot, robots.count)");
  StartSpec spec;
  std::vector<Value> items = start.list();
  std::vector<Vec2> points;
  PointGrid grid(2.0 * r);
  for (int i = 0; i < count; ++i) {
    UnicycleState state = readState(items[i]);
    double clearance = 0.0;
    int m = overlappedObstacle(obstacles, state.p_WA, r, &clearance);
    if (m >= 0)
      items[i].fail("robot " + std::to_string(i) + " starts overlapping " + obstacleLabel(obstacles, m) +
                    ": its axle is " + numberText(clearance) + " m from it, the chassis needs " + numberText(r) +
                    " m");
    int j = grid.nearerThan(points, state.p_WA, 2.0 * r);
    if (j >= 0)
      items[i].fail("robot " + std::to_string(i) + " starts overlapping robot " + std::to_string(j) +
                    ": their axles are " + numberText((points[j] - state.p_WA).norm()) + " m apart, the chassis need " +
                    numberText(2.0 * r) + " m");
    points.push_back(state.p_WA);
    grid.insert(i, state.p_WA);
    spec.states.push_back(state);
  }
  return spec;
}

StartSpec randomStarts(const Value& random, int count, double r, const std::vector<Obstacle>& obstacles,
                       std::uint64_t seed) {
  MapReader map = random.map({"region", "min_separation", "heading", "heading_deg"});
  StartSpec spec;
  spec.random = true;
  Value region = map.require("region");
  if (!region.isList() || region.node().size() != 2) region.expected("a region [[x_min, y_min], [x_max, y_max]]");
  auto corners = region.list(2, 2);
  spec.region_min = corners[0].point();
  spec.region_max = corners[1].point();
  if (!(spec.region_max.x() > spec.region_min.x()) || !(spec.region_max.y() > spec.region_min.y()))
    region.fail("expected a region [[x_min, y_min], [x_max, y_max]] with x_max > x_min and y_max > y_min");

  // Chassis must not overlap: starts at least one chassis diameter apart. Default: 1.5
  // diameters, which leaves room to turn in place.
  Range separation{2.0 * r, std::numeric_limits<double>::infinity(), false, false, false};
  spec.min_separation = 3.0 * r;
  if (auto value = map.find("min_separation"))
    spec.min_separation = value->number(
        separation, separation.describe() + " (twice the chassis radius [m], so that chassis do not overlap)");

  map.exclusive("heading", "heading_deg");
  if (auto value = map.find("heading")) {
    if (!value->isWord("random")) spec.heading = value->number(headingRange(), "random or a heading in radians");
  }
  if (auto value = map.find("heading_deg"))
    spec.heading = value->number(Range::closed(-kMaxHeading * 180.0 / std::numbers::pi, kMaxHeading * 180.0 / std::numbers::pi)) *
                   std::numbers::pi / 180.0;

  // Quick necessary condition (Oler 1961): at most (2/√3)·A/d² + P/(2d) + 1 points with
  // mutual distances >= d fit in a convex region of area A and perimeter P.
  const double d = spec.min_separation;
  const Vec2 extent = spec.region_max - spec.region_min;
  const double area = extent.x() * extent.y(), perimeter = 2.0 * (extent.x() + extent.y());
  const double most = 2.0 / std::sqrt(3.0) * area / (d * d) + perimeter / (2.0 * d) + 1.0;
  if (static_cast<double>(count) > most)
    region.fail("the region cannot hold " + std::to_string(count) + " robots at min_separation " + numberText(d) +
                " m: at most " + std::to_string(static_cast<long long>(most)) +
                " points that far apart fit in it; enlarge the region or lower min_separation");

  // One generator for the run, drawn in a fixed order: for robot 0, 1, ...: (x, y) pairs
  // until one is accepted, then the heading when it is random.
  Rng rng(seed);
  PointGrid grid(d);
  std::vector<Vec2> points;
  for (int i = 0; i < count; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < kTriesPerRobot && !placed; ++attempt) {
      const double x = rng.uniform(spec.region_min.x(), spec.region_max.x());
      const double y = rng.uniform(spec.region_min.y(), spec.region_max.y());
      const Vec2 p(x, y);
      if (overlappedObstacle(obstacles, p, r, nullptr) >= 0) continue;
      if (grid.nearerThan(points, p, d) >= 0) continue;
      points.push_back(p);
      grid.insert(i, p);
      placed = true;
    }
    if (!placed)
      region.fail("the region cannot hold " + std::to_string(count) + " robots at min_separation " + numberText(d) +
                  " m clear of the obstacles: robot " + std::to_string(i) + " found no free place in " +
                  std::to_string(kTriesPerRobot) + " random tries; enlarge the region or lower min_separation");
    UnicycleState state;
    state.p_WA = points.back();
    state.theta = spec.heading ? *spec.heading : rng.uniform(-std::numbers::pi, std::numbers::pi);
    spec.states.push_back(state);
  }
  return spec;
}

}  // namespace

StartSpec readStart(const Value& start, int count, const RobotBodyDef& robot, const std::vector<Obstacle>& obstacles,
                    std::uint64_t seed) {
  const double r = chassisBoundingRadius(robot);
  if (start.isList()) return explicitStarts(start, count, r, obstacles);
  if (!start.isMap()) start.expected("a list of starts [x, y, theta], or random: {region: ...}");
  MapReader map = start.map({"random", "drawn"});
  StartSpec spec = randomStarts(map.require("random"), count, r, obstacles, seed);
  // `drawn`: the starts a run's seed drew, written out by formsim in a run's resolved.yaml so
  // that the file says them while the starts stay random ones (the seed keeps its meaning,
  // and its warnings are the input's). They replace the draws, checked as explicit starts.
  if (auto drawn = map.find("drawn")) spec.states = explicitStarts(*drawn, count, r, obstacles).states;
  return spec;
}

}  // namespace formsim::scenario_yaml
