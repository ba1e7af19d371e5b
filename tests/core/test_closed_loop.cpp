// Closed loop on the ideal reference robot: unicycles driven through feedbackLinearize
// (eq. 2.5) and integrated with rk4Step, under the potential controller (ch. 3) and the
// formation-graph controller (ch. 4). The control is computed for all robots from one
// snapshot, then held over the step (zero-order hold, as in the runner).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

#include "core/formation_graph.hpp"
#include "core/graph_controller.hpp"
#include "core/leader_path.hpp"
#include "core/metrics.hpp"
#include "core/potential_controller.hpp"
#include "core/rigidity.hpp"
#include "core/rng.hpp"
#include "core/robot_model.hpp"
#include "core/shapes.hpp"
#include "core/unicycle_integrator.hpp"

namespace formsim {
namespace {

struct Swarm {
  RobotParams params;
  std::vector<UnicycleState> robots;

  std::vector<HandleState> handles() const {
    std::vector<HandleState> h;
    for (const auto& r : robots) h.push_back(handleState(r, params.handle_length));
    return h;
  }
  std::vector<Vec2> handlePositions() const {
    std::vector<Vec2> p;
    for (const auto& h : handles()) p.push_back(h.p_WH);
    return p;
  }
  // One zero-order-hold step with handle accelerations u.
  void step(const std::vector<Vec2>& u, double dt) {
    for (std::size_t i = 0; i < robots.size(); ++i)
      robots[i] = rk4Step(robots[i], params, feedbackLinearize(robots[i], params, u[i]), dt);
  }
};

Swarm randomSwarm(int n, std::uint64_t seed, double half_width) {
  Rng rng(seed);
  Swarm s;
  for (int i = 0; i < n; ++i) {
    UnicycleState r;
    r.p_WA = Vec2(rng.uniform(-half_width, half_width), rng.uniform(-half_width, half_width));
    r.theta = rng.uniform(-3.14159, 3.14159);
    s.robots.push_back(r);
  }
  return s;
}

// Runs for `duration` and returns the convergence time: the last time the error was at or
// above `threshold` (so it stayed below from then on), and the final error through `final_error`.
double runUntil(Swarm& swarm, double dt, double duration, double threshold,
                const std::function<std::vector<Vec2>(const std::vector<HandleState>&)>& control,
                const std::function<double(const std::vector<Vec2>&)>& error, double& final_error) {
  double last_above = 0.0;
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < steps; ++k) {
    if (error(swarm.handlePositions()) >= threshold) last_above = (k + 1) * dt;
    swarm.step(control(swarm.handles()), dt);
  }
  final_error = error(swarm.handlePositions());
  if (final_error >= threshold) last_above = duration;
  return last_above;
}

// Potential controller around a stationary leader at the origin, world-fixed offsets.
std::function<std::vector<Vec2>(const std::vector<HandleState>&)> potentialLaw(const Formation& f,
                                                                               const PotentialGains& g) {
  return [f, g](const std::vector<HandleState>& h) {
    std::vector<Vec2> u(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) {
      std::vector<Vec2> hj, oj;
      for (int j : f.neighbors[i]) {
        hj.push_back(h[static_cast<std::size_t>(j)].p_WH);
        oj.push_back(f.offsets[static_cast<std::size_t>(j)]);
      }
      PotentialObservation obs;
      obs.p_WH = h[i].p_WH;
      obs.v_WH = h[i].v_WH;
      obs.offset_W = f.offsets[i];
      obs.neighbor_p_WH = hj;
      obs.neighbor_offset_W = oj;
      u[i] = potentialControl(obs, g).u;
    }
    return u;
  };
}

double convergePotential(ShapeKind kind, int n, double spacing, const PotentialGains& g, std::uint64_t seed,
                         double start_half_width, double dt, double duration, double& final_error) {
  ShapeParams sp;
  sp.kind = kind;
  sp.count = n;
  sp.spacing = spacing;
  const Formation f = makeShape(sp);
  Swarm swarm = randomSwarm(n, seed, start_half_width);
  return runUntil(
      swarm, dt, duration, 0.01, potentialLaw(f, g),
      [&](const std::vector<Vec2>& p) { return formationError(p, Vec2::Zero(), f.offsets); }, final_error);
}

// Gains for the fast closed-loop tests: each robot alone is a critically damped
// double integrator near rest (k_f = 2√k_vl, eq. 3.18 with ‖p‖ small), the neighbour
// springs stiffen the relative modes, and a norm saturation of 1 m/s² keeps the turn
// rates of the unicycles moderate while the robots are far away.
PotentialGains fastGains() {
  PotentialGains g;
  g.k_vl = 0.25;
  g.k_iv = 0.1;
  g.k_f = 1.0;
  g.k_ob = 0.0;
  g.saturation = 1.0;
  g.saturation_mode = SaturationMode::Norm;
  return g;
}

TEST(ClosedLoop, PotentialDiamondOfSixConverges) {
  double err = 0.0;
  const double t = convergePotential(ShapeKind::Diamond, 6, 4.0, fastGains(), 31, 15.0, 0.02, 60.0, err);
  std::printf("[measure] potential diamond-6 (fast gains, dt 0.02): formation error < 1 cm after %.2f s, final %.2e m\n",
              t, err);
  RecordProperty("convergence_time_s", std::to_string(t));
  EXPECT_LT(err, 0.01);
  EXPECT_LT(t, 60.0);
}

TEST(ClosedLoop, PotentialCircleOfTwelveConverges) {
  double err = 0.0;
  const double t = convergePotential(ShapeKind::Circle, 12, 3.0, fastGains(), 32, 15.0, 0.02, 60.0, err);
  std::printf("[measure] potential circle-12 (fast gains, dt 0.02): formation error < 1 cm after %.2f s, final %.2e m\n",
              t, err);
  RecordProperty("convergence_time_s", std::to_string(t));
  EXPECT_LT(err, 0.01);
  EXPECT_LT(t, 60.0);
}

TEST(ClosedLoop, PotentialDiamondOfSixWithThesisGains) {
  // The thesis's flocking gains (k_VL 0.01, k_IV 0.005, k_f 0.2), offsets ~10 m apart,
  // starts up to ~30 m away: slow (docs/model.md §2 plans scenarios in minutes).
  PotentialGains g;  // defaults are the thesis's
  g.k_ob = 0.0;
  double err = 0.0;
  const double t = convergePotential(ShapeKind::Diamond, 6, 10.0, g, 33, 25.0, 0.05, 400.0, err);
  std::printf("[measure] potential diamond-6 (thesis gains, dt 0.05): formation error < 1 cm after %.1f s, final %.2e m\n",
              t, err);
  RecordProperty("convergence_time_s", std::to_string(t));
  EXPECT_LT(err, 0.01);
  EXPECT_GT(t, 60.0);  // these gains really are slow
}

// Moving leader, thesis gains (docs/model.md §2 "Lag behind a moving leader"): with the
// absolute damping (3.18) every robot settles e = k_f s / (k_VL √(1 + s)) behind its place
// (3.65 m at s = 0.2 m/s) with a perfect shape; with the leader-relative damping the lag
// vanishes. Robots start at their places, at rest, heading +x.
void runMovingLeader(DampingMode mode, double& formation_err, double& shape_err) {
  ShapeParams sp;
  sp.kind = ShapeKind::Diamond;
  sp.count = 6;
  sp.spacing = 10.0;
  const Formation f = makeShape(sp);
  PotentialGains g;  // thesis gains
  g.k_ob = 0.0;
  g.damping = mode;
  LeaderPath path;
  path.waypoints = {Vec2(0, 0), Vec2(1000, 0)};
  path.speed = 0.2;
  Swarm swarm;
  for (const Vec2& o : f.offsets) swarm.robots.push_back(unicycleFromHandle(o, Vec2::Zero(), 0.0, 0.2));
  const double dt = 0.05;
  LeaderSample leader;
  for (int k = 0; k < 8000; ++k) {  // 400 s
    leader = sampleLeader(path, k * dt);
    const auto h = swarm.handles();
    std::vector<Vec2> u(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) {
      std::vector<Vec2> hj, oj;
      for (int j : f.neighbors[i]) {
        hj.push_back(h[static_cast<std::size_t>(j)].p_WH);
        oj.push_back(f.offsets[static_cast<std::size_t>(j)]);
      }
      PotentialObservation obs;
      obs.p_WH = h[i].p_WH;
      obs.v_WH = h[i].v_WH;
      obs.p_WVL = leader.p_WVL;
      obs.v_WVL = leader.v_WVL;
      obs.offset_W = f.offsets[i];
      obs.neighbor_p_WH = hj;
      obs.neighbor_offset_W = oj;
      u[i] = potentialControl(obs, g).u;
    }
    swarm.step(u, dt);
  }
  leader = sampleLeader(path, 8000 * dt);
  formation_err = formationError(swarm.handlePositions(), leader.p_WVL, f.offsets);
  shape_err = shapeError(swarm.handlePositions(), f.offsets);
}

TEST(ClosedLoop, PotentialLagBehindMovingLeaderMatchesSteadyState) {
  const double s = 0.2, k_f = 0.2, k_vl = 0.01;
  const double expected = k_f * s / (k_vl * std::sqrt(1.0 + s));  // 3.651 m
  double fe = 0.0, se = 0.0;
  runMovingLeader(DampingMode::Absolute, fe, se);
  std::printf("[measure] moving leader 0.2 m/s, absolute damping: formation error %.4f m (predicted %.4f), shape %.1e m\n",
              fe, expected, se);
  EXPECT_NEAR(fe, expected, 1e-3);
  EXPECT_LT(se, 0.01);
  runMovingLeader(DampingMode::RelativeToLeader, fe, se);
  std::printf("[measure] moving leader 0.2 m/s, relative damping: formation error %.1e m, shape %.1e m\n", fe, se);
  EXPECT_LT(fe, 0.01);
  EXPECT_LT(se, 0.01);
}

// 7 robots 3 m apart from random starts in a 16 m square. The V (Fig. 5.7) gets the
// minimally rigid rigidNeighbors graph; the triangle keeps its default lattice graph,
// which is triangulated and rigid.
double convergeGraph(ShapeKind kind, std::uint64_t seed, double dt, double duration, double& final_error,
                     PlacementFit& fit) {
  ShapeParams sp;
  sp.kind = kind;
  sp.count = 7;
  sp.spacing = 3.0;
  Formation f = makeShape(sp);
  if (kind == ShapeKind::V) f.neighbors = rigidNeighbors(f.offsets);
  const std::vector<Edge> edges = edgesFromFormation(f);
  EXPECT_TRUE(checkRigidity(f.offsets, edges).rigid);
  const FormationGraph graph = makeFormationGraph(7, edges);

  GraphGains g;
  g.u_max = 1.0;
  g.lambda1 = 0.5;
  auto law = [&](const std::vector<HandleState>& h) {
    std::vector<Vec2> u(h.size());
    for (int i = 0; i < 7; ++i) {
      std::vector<Vec2> hj;
      std::vector<double> d;
      for (const Edge& e : edgesOf(graph, i)) {
        hj.push_back(h[static_cast<std::size_t>(e.j)].p_WH);
        d.push_back(e.distance);
      }
      GraphObservation obs;
      obs.p_WH = h[static_cast<std::size_t>(i)].p_WH;
      obs.v_WH = h[static_cast<std::size_t>(i)].v_WH;
      obs.neighbor_p_WH = hj;
      obs.desired_distance = d;
      u[static_cast<std::size_t>(i)] = graphControl(obs, g).u;
    }
    return u;
  };
  Swarm swarm = randomSwarm(7, seed, 8.0);
  const double t = runUntil(
      swarm, dt, duration, 0.01, law, [&](const std::vector<Vec2>& p) { return maxRelativeEdgeError(p, edges); },
      final_error);
  fit = fitPlacement(swarm.handlePositions(), f.offsets);
  return t;
}

void checkGraphConvergence(ShapeKind kind, const char* name, double duration) {
  PlacementFit fit_a, fit_b;
  double err_a = 0.0, err_b = 0.0;
  const double ta = convergeGraph(kind, 41, 0.02, duration, err_a, fit_a);
  const double tb = convergeGraph(kind, 42, 0.02, duration, err_b, fit_b);
  for (auto [seed, t, err, fit] : {std::tuple{41, ta, err_a, fit_a}, std::tuple{42, tb, err_b, fit_b}})
    std::printf("[measure] graph %s-7 seed %d (u_max 1, lambda1 0.5, dt 0.02): every edge within 1 %% after %.2f s "
                "(final max rel. %.2e), centroid (%.2f, %.2f), orientation %.2f rad\n",
                name, seed, t, err, fit.centroid.x(), fit.centroid.y(), fit.orientation);
  ::testing::Test::RecordProperty("convergence_time_seed41_s", std::to_string(ta));
  ::testing::Test::RecordProperty("convergence_time_seed42_s", std::to_string(tb));
  EXPECT_LT(err_a, 0.01);
  EXPECT_LT(err_b, 0.01);
  // Only distances are controlled: different starts end in different placements (Fig. 4.2).
  EXPECT_GT((fit_a.centroid - fit_b.centroid).norm() + std::abs(wrapAngle(fit_a.orientation - fit_b.orientation)),
            0.1);
}

TEST(ClosedLoop, GraphControllerSevenRobotTriangleReachesDesiredDistances) {
  checkGraphConvergence(ShapeKind::Triangle, "triangle", 150.0);
}

TEST(ClosedLoop, GraphControllerSevenRobotVReachesDesiredDistances) {
  // Slower: the V's minimally rigid graph has thin triangles along the arms, hence a soft,
  // overdamped mode (its decay rate does not change with u_max; a larger lambda1 helps).
  checkGraphConvergence(ShapeKind::V, "V", 250.0);
}

}  // namespace
}  // namespace formsim
