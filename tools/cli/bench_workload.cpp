#include "cli/bench_workload.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <variant>

#include "core/rng.hpp"
#include "core/shapes.hpp"

namespace formsim {
namespace {

// Streams of the counter-based generator (hashUniform(seed, stream, a, b)).
constexpr std::uint64_t kObstacleStream = 1, kPathStream = 2;

double uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t a, std::uint64_t b, double lo, double hi) {
  return lo + (hi - lo) * hashUniform(seed, stream, a, b);
}

double area(const Obstacle& o) {
  if (const auto* b = std::get_if<BoxObstacle>(&o.shape)) return b->size.x() * b->size.y();
  if (const auto* c = std::get_if<CircleObstacle>(&o.shape)) return std::numbers::pi * c->radius * c->radius;
  return 0.0;
}

}  // namespace

ScenarioSpec benchScenario(const BenchWorkloadDef& def) {
  if (def.robots < 1 || def.robots > ScenarioSpec::kMaxRobots) throw std::invalid_argument("bench: robots out of range");
  if (def.group_size < 3) throw std::invalid_argument("bench: group_size must be >= 3");
  if (!(def.obstacle_fraction >= 0.0 && def.obstacle_fraction <= 0.3))
    throw std::invalid_argument("bench: obstacle_fraction must be in [0, 0.3]");
  if (!(def.leader_speed >= 0.0) || !(def.duration > 0.0)) throw std::invalid_argument("bench: bad speed or duration");

  ScenarioSpec spec;
  spec.name = "bench";
  spec.source = "formsim bench";
  spec.seed = def.seed;
  spec.sim.duration = def.duration;
  spec.sim.threads = def.threads;
  spec.count = def.robots;

  // The robot: the defaults (0.4 m disk, 1 kg, 16 rays × 3 m), with motor limits so contacts
  // and obstacles cannot ask for arbitrary forces.
  spec.robot.max_force = 20.0;
  spec.robot.max_torque = 5.0;
  spec.robot.sensor.rays = 16;
  spec.robot.sensor.range = 3.0;
  spec.robot.sensor.noise_stddev = 0.01;

  // Gains that make the groups move at the leader's pace within a few seconds (the
  // thesis's gains are for millimetres per second), with the rotation of F_OB on.
  PotentialGains g;
  g.k_vl = 0.5;
  g.k_iv = 0.2;
  g.k_ob = 0.5;
  g.k_f = 1.0;
  g.damping = DampingMode::RelativeToLeader;
  g.saturation = 2.0;
  g.rotate_obstacle_force = true;
  g.k_rr = 0.5;
  g.robot_avoid_radius = 1.2;
  spec.controller = makeControllerSpec("potential", FormationKind::Places, std::make_shared<const PotentialFieldController>(g));
  if (def.controller != "potential") {
    spec.controller = makeControllerSpec(def.controller);
    if (spec.controller.formation != FormationKind::Places)
      throw std::invalid_argument("bench: controller " + def.controller + " is not a law of offsets around a leader");
  }

  const int groups = (def.robots + def.group_size - 1) / def.group_size;
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(groups))));
  ShapeParams shape;
  shape.kind = ShapeKind::Circle;
  shape.count = def.group_size;
  shape.spacing = 2.0;
  const Formation ring = makeShape(shape);
  double ring_radius = 0;
  for (const Vec2& o : ring.offsets) ring_radius = std::max(ring_radius, o.norm());
  if (def.cell < 2 * ring_radius + 4.0) throw std::invalid_argument("bench: cell too small for the formation");
  const double keep_out = ring_radius + spec.robot.params.radius + 1.5;  // obstacle-free disk around the start [m]

  spec.formation.shape = "circle";
  spec.formation.frame = OffsetFrame::World;
  spec.formation.formation.offsets.reserve(static_cast<std::size_t>(def.robots));
  spec.formation.formation.neighbors.reserve(static_cast<std::size_t>(def.robots));
  spec.robot_group.reserve(static_cast<std::size_t>(def.robots));
  spec.start.states.reserve(static_cast<std::size_t>(def.robots));

  for (int grp = 0; grp < groups; ++grp) {
    const auto ug = static_cast<std::uint64_t>(grp);
    const Vec2 center((grp % side + 0.5) * def.cell, (grp / side + 0.5) * def.cell);
    const int first = grp * def.group_size;
    const int members = std::min(def.group_size, def.robots - first);

    // The leader: from the cell's centre, in a seeded direction, far enough for the run.
    const double heading = uniform(def.seed, kPathStream, ug, 0, -std::numbers::pi, std::numbers::pi);
    const double length = def.leader_speed * def.duration;
    LeaderPath path;
    path.speed = def.leader_speed;
    path.waypoints.push_back(center);
    const Vec2 dir(std::cos(heading), std::sin(heading));
    if (grp % 2 == 0) {
      path.waypoints.push_back(center + length * dir);
    } else {
      const double turn = uniform(def.seed, kPathStream, ug, 1, -0.8, 0.8);
      path.waypoints.push_back(center + 0.5 * length * dir);
      path.waypoints.push_back(path.waypoints.back() + 0.5 * length * Vec2(std::cos(heading + turn), std::sin(heading + turn)));
    }
    spec.group_leaders.push_back(path);

    // The group's ring; a partial last group keeps a ring of its own size (>= 3) or, when
    // smaller, the first robots of the full ring with their ring neighbours among them.
    Formation f = ring;
    if (members < def.group_size && members >= 3) {
      ShapeParams small = shape;
      small.count = members;
      f = makeShape(small);
    }
    for (int m = 0; m < members; ++m) {
      const auto km = static_cast<std::size_t>(m);
      spec.formation.formation.offsets.push_back(f.offsets[km]);
      std::vector<int> nbrs;
      for (int j : f.neighbors[km])
        if (j < members) nbrs.push_back(first + j);
      spec.formation.formation.neighbors.push_back(std::move(nbrs));
      spec.robot_group.push_back(grp);
      UnicycleState s;
      s.p_WA = center + f.offsets[km] - spec.robot.params.handle_length * dir;  // handle on its place
      s.theta = heading;
      spec.start.states.push_back(s);
    }

    // Obstacles of the cell until they cover the fraction of its area: boxes 0.6–2.4 m a
    // side and circles 0.3–1.2 m in radius, uniform in the cell outside the keep-out disk.
    double covered = 0;
    const double target = def.obstacle_fraction * def.cell * def.cell;
    for (std::uint64_t k = 0; covered < target && k < 10000; ++k) {
      const std::uint64_t id = ug * 10000 + k;
      const Vec2 c(center.x() + uniform(def.seed, kObstacleStream, id, 0, -0.5, 0.5) * def.cell,
                   center.y() + uniform(def.seed, kObstacleStream, id, 1, -0.5, 0.5) * def.cell);
      Obstacle o;
      double reach = 0;
      if (hashUniform(def.seed, kObstacleStream, id, 2) < 0.5) {
        BoxObstacle b;
        b.center = c;
        b.size = Vec2(uniform(def.seed, kObstacleStream, id, 3, 0.6, 2.4), uniform(def.seed, kObstacleStream, id, 4, 0.6, 2.4));
        b.angle = uniform(def.seed, kObstacleStream, id, 5, 0.0, std::numbers::pi);
        reach = 0.5 * b.size.norm();
        o.shape = b;
      } else {
        CircleObstacle ci;
        ci.center = c;
        ci.radius = uniform(def.seed, kObstacleStream, id, 3, 0.3, 1.2);
        reach = ci.radius;
        o.shape = ci;
      }
      if ((c - center).norm() < keep_out + reach) continue;
      covered += area(o);
      spec.obstacles.push_back(std::move(o));
    }
  }
  // Group 0's path doubles as the spec's single leader (what the renderer's camera and
  // final_leader show); the groups use group_leaders.
  spec.leader = spec.group_leaders.front();
  spec.output.trajectory_every = 10;
  return spec;
}

double obstacleCoverage(const ScenarioSpec& spec, const BenchWorkloadDef& def) {
  const int groups = (def.robots + def.group_size - 1) / def.group_size;
  double sum = 0;
  for (const Obstacle& o : spec.obstacles) sum += area(o);
  return sum / (static_cast<double>(groups) * def.cell * def.cell);
}

}  // namespace formsim
