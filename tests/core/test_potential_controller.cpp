// Potential-field controller terms (docs/model.md §2, eq. 3.1–3.21).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/potential_controller.hpp"
#include "core/rng.hpp"

namespace formsim {
namespace {

constexpr double kPi = std::numbers::pi;

template <class F>
Vec2 negGradient(F f, const Vec2& x, double h = 1e-6) {
  const Vec2 ex(h, 0.0), ey(0.0, h);
  return -Vec2((f(x + ex) - f(x - ex)) / (2 * h), (f(x + ey) - f(x - ey)) / (2 * h));
}

PotentialGains onlyGains() {  // everything off; tests switch on what they need
  PotentialGains g;
  g.k_vl = g.k_iv = g.k_ob = g.k_f = 0.0;
  g.rotate_obstacle_force = false;
  return g;
}

Vec2 unit(double angle) { return Vec2(std::cos(angle), std::sin(angle)); }
double angleOf(const Vec2& v) { return std::atan2(v.y(), v.x()); }

TEST(PotentialController, LeaderTermIsNegativeGradientOfLeaderPotential) {
  Rng rng(1);
  PotentialGains g = onlyGains();
  g.k_vl = 0.37;
  for (int k = 0; k < 20; ++k) {
    PotentialObservation obs;
    obs.p_WH = Vec2(rng.uniform(-10, 10), rng.uniform(-10, 10));
    obs.p_WVL = Vec2(rng.uniform(-10, 10), rng.uniform(-10, 10));
    obs.offset_W = Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5));
    const Vec2 place = obs.p_WVL + obs.offset_W;
    const PotentialTerms t = potentialControl(obs, g);
    const Vec2 grad = negGradient([&](const Vec2& h) { return leaderPotential(h, place, g.k_vl); }, obs.p_WH);
    EXPECT_LT((t.f_vl - grad).norm(), 1e-6);
    EXPECT_LT((t.f_vl - g.k_vl * (place - obs.p_WH)).norm(), 1e-12);  // (3.3)
    EXPECT_LT((t.u - t.f_vl).norm(), 1e-15);
  }
}

TEST(PotentialController, NeighbourTermIsNegativeGradientOfNeighbourPotential) {
  Rng rng(2);
  PotentialGains g = onlyGains();
  g.k_iv = 0.21;
  for (int k = 0; k < 20; ++k) {
    std::vector<Vec2> hj, oj;
    for (int j = 0; j < 3; ++j) {
      hj.emplace_back(rng.uniform(-10, 10), rng.uniform(-10, 10));
      oj.emplace_back(rng.uniform(-5, 5), rng.uniform(-5, 5));
    }
    PotentialObservation obs;
    obs.p_WH = Vec2(rng.uniform(-10, 10), rng.uniform(-10, 10));
    obs.offset_W = Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5));
    obs.neighbor_p_WH = hj;
    obs.neighbor_offset_W = oj;
    const PotentialTerms t = potentialControl(obs, g);
    const Vec2 grad = negGradient(
        [&](const Vec2& h) { return neighborPotential(h, hj, oj, obs.offset_W, g.k_iv); }, obs.p_WH);
    EXPECT_LT((t.f_iv - grad).norm(), 1e-6);
    EXPECT_GT(t.f_iv.norm(), 1e-3);  // non-trivial sample
  }
}

TEST(PotentialController, NeighbourTermVanishesInFormation) {
  PotentialGains g = onlyGains();
  g.k_iv = 1.0;
  g.k_vl = 1.0;
  const std::vector<Vec2> oj{Vec2(2, 0), Vec2(0, 3)};
  const Vec2 leader(5, -1), oi(-1, -1);
  const std::vector<Vec2> hj{leader + oj[0], leader + oj[1]};
  PotentialObservation obs;
  obs.p_WH = leader + oi;
  obs.p_WVL = leader;
  obs.offset_W = oi;
  obs.neighbor_p_WH = hj;
  obs.neighbor_offset_W = oj;
  const PotentialTerms t = potentialControl(obs, g);
  EXPECT_LT(t.u.norm(), 1e-14);
}

TEST(PotentialController, ObstacleTermPointsAwayWithMagnitudeKobOverD) {
  PotentialGains g = onlyGains();
  g.k_ob = 2.5;
  PotentialObservation obs;
  obs.p_WH = Vec2(1, 1);
  const std::vector<Vec2> q{Vec2(4, 5)};  // d = 5
  obs.obstacle_points_W = q;
  const PotentialTerms t = potentialControl(obs, g);
  EXPECT_NEAR(t.f_ob_raw.norm(), 2.5 / 5.0, 1e-14);
  EXPECT_LT((t.f_ob_raw.normalized() - Vec2(-3, -4) / 5.0).norm(), 1e-14);
  EXPECT_EQ(t.f_ob, t.f_ob_raw);  // rotation off
  const Vec2 grad = negGradient([&](const Vec2& h) { return obstaclePotential(h, q, g.k_ob); }, obs.p_WH);
  EXPECT_LT((t.f_ob_raw - grad).norm(), 1e-6);
}

TEST(PotentialController, TwoObstaclesSum) {
  PotentialGains g = onlyGains();
  g.k_ob = 1.0;
  PotentialObservation obs;
  obs.p_WH = Vec2::Zero();
  const std::vector<Vec2> q{Vec2(2, 0), Vec2(0, -4)};
  obs.obstacle_points_W = q;
  const PotentialTerms t = potentialControl(obs, g);
  // (−1/2, 0) from the first, (0, 1/4) from the second.
  EXPECT_LT((t.f_ob_raw - Vec2(-0.5, 0.25)).norm(), 1e-15);
  // Two opposite obstacles at the same distance cancel.
  const std::vector<Vec2> sym{Vec2(3, 0), Vec2(-3, 0)};
  obs.obstacle_points_W = sym;
  EXPECT_LT(potentialControl(obs, g).f_ob_raw.norm(), 1e-15);
}

TEST(PotentialController, ObstaclePointAtHandleContributesNothing) {
  PotentialGains g = onlyGains();
  g.k_ob = 1.0;
  g.rotate_obstacle_force = true;
  PotentialObservation obs;
  obs.p_WH = Vec2(1, 2);
  obs.p_WVL = Vec2(10, 2);
  const std::vector<Vec2> q{Vec2(1, 2), Vec2(1, 0)};
  obs.obstacle_points_W = q;
  const PotentialTerms t = potentialControl(obs, g);
  EXPECT_TRUE(t.u.allFinite());
  EXPECT_NEAR(t.f_ob_raw.norm(), 0.5, 1e-15);  // only the second point
}

TEST(Rotation, KeepsLengthAndLiesOnBisector) {
  Rng rng(3);
  for (int k = 0; k < 200; ++k) {
    const double a = rng.uniform(-kPi, kPi), b = rng.uniform(-kPi, kPi);
    const double len = rng.uniform(0.1, 5.0);
    const Vec2 f = len * unit(a);
    const Vec2 r = rotateTowardLeader(f, 3.0 * unit(b));
    EXPECT_NEAR(r.norm(), len, 1e-12);
    // The bisector makes equal angles with both directions, each at most π/2.
    const double ca = r.normalized().dot(unit(a)), cb = r.normalized().dot(unit(b));
    EXPECT_NEAR(ca, cb, 1e-9);
    EXPECT_GE(ca, -1e-12);
    // Its direction is the mean angle along the short arc.
    double diff = std::remainder(b - a, 2 * kPi);
    EXPECT_NEAR(std::remainder(angleOf(r) - (a + 0.5 * diff), 2 * kPi), 0.0, 1e-9);
  }
}

TEST(Rotation, WrapAroundTakesTheShortBisector) {
  const Vec2 r = rotateTowardLeader(unit(170.0 * kPi / 180.0), unit(-170.0 * kPi / 180.0));
  EXPECT_NEAR(std::abs(angleOf(r)), kPi, 1e-12);  // ≈ 180°, not 0°
  EXPECT_NEAR(r.norm(), 1.0, 1e-12);
  const Vec2 r2 = rotateTowardLeader(unit(0.0), unit(kPi / 2));
  EXPECT_NEAR(angleOf(r2), kPi / 4, 1e-12);
}

TEST(Rotation, ExactlyOppositeTurnsCounterClockwise) {
  const Vec2 f(2.0, 0.0);
  const Vec2 r = rotateTowardLeader(f, Vec2(-5.0, 0.0));
  EXPECT_LT((r - Vec2(0.0, 2.0)).norm(), 1e-15);  // +90° from F_OB
  const Vec2 f2(0.0, -1.0);
  EXPECT_LT((rotateTowardLeader(f2, Vec2(0.0, 3.0)) - Vec2(1.0, 0.0)).norm(), 1e-15);
}

TEST(Rotation, ZeroCasesAreUnchanged) {
  EXPECT_EQ(rotateTowardLeader(Vec2::Zero(), Vec2(1, 0)), Vec2::Zero());
  EXPECT_EQ(rotateTowardLeader(Vec2(1, 2), Vec2::Zero()), Vec2(1, 2));
}

TEST(PotentialController, RotationUsesDirectionToLeader) {
  PotentialGains g = onlyGains();
  g.k_ob = 1.0;
  g.rotate_obstacle_force = true;
  PotentialObservation obs;
  obs.p_WH = Vec2(0, 0);
  obs.p_WVL = Vec2(0, 10);                   // leader straight up (+y)
  const std::vector<Vec2> q{Vec2(-1, 0)};    // obstacle pushes toward +x
  obs.obstacle_points_W = q;
  const PotentialTerms t = potentialControl(obs, g);
  EXPECT_LT((t.f_ob_raw - Vec2(1, 0)).norm(), 1e-15);
  EXPECT_LT((t.f_ob - Vec2(1, 1) / std::sqrt(2.0)).norm(), 1e-12);  // 45°, same length
  EXPECT_LT((t.u - t.f_ob).norm(), 1e-15);
}

TEST(PotentialController, DampingOpposesVelocityInBothModes) {
  Rng rng(4);
  PotentialGains g = onlyGains();
  g.k_f = 0.8;
  for (int k = 0; k < 50; ++k) {
    PotentialObservation obs;
    obs.v_WH = Vec2(rng.uniform(-3, 3), rng.uniform(-3, 3));
    obs.v_WVL = Vec2(rng.uniform(-3, 3), rng.uniform(-3, 3));
    g.damping = DampingMode::Absolute;
    const Vec2 fa = potentialControl(obs, g).f_d;
    EXPECT_LT(fa.dot(obs.v_WH), 0.0);
    EXPECT_NEAR(fa.norm(), 0.8 * obs.v_WH.norm() / std::sqrt(1 + obs.v_WH.norm()), 1e-12);  // (3.18)
    EXPECT_NEAR(std::abs(fa.normalized().dot(obs.v_WH.normalized())), 1.0, 1e-12);
    g.damping = DampingMode::RelativeToLeader;
    const Vec2 rel = obs.v_WH - obs.v_WVL;
    const Vec2 fr = potentialControl(obs, g).f_d;
    EXPECT_LT(fr.dot(rel), 0.0);
    EXPECT_NEAR(fr.norm(), 0.8 * rel.norm() / std::sqrt(1 + rel.norm()), 1e-12);
  }
  // Moving with the leader: no relative damping.
  PotentialObservation same;
  same.v_WH = same.v_WVL = Vec2(0.3, -0.2);
  g.damping = DampingMode::RelativeToLeader;
  EXPECT_LT(potentialControl(same, g).f_d.norm(), 1e-15);
}

TEST(PotentialController, FeedforwardAddsLeaderAcceleration) {
  PotentialGains g = onlyGains();
  PotentialObservation obs;
  obs.a_WVL = Vec2(0.1, -0.2);
  EXPECT_EQ(potentialControl(obs, g).u, Vec2::Zero());
  g.leader_feedforward = true;
  const PotentialTerms t = potentialControl(obs, g);
  EXPECT_EQ(t.f_ff, obs.a_WVL);
  EXPECT_EQ(t.u, obs.a_WVL);
}

TEST(PotentialController, RobotRepulsionInsideRadiusOnly) {
  PotentialGains g = onlyGains();
  g.k_rr = 2.0;
  g.robot_avoid_radius = 1.5;
  PotentialObservation obs;
  obs.p_WH = Vec2::Zero();
  const std::vector<Vec2> near{Vec2(1.0, 0.0), Vec2(0.0, 2.0), Vec2(0.0, 0.0)};  // inside, outside, coincident
  obs.nearby_robot_p_WH = near;
  const PotentialTerms t = potentialControl(obs, g);
  EXPECT_LT((t.f_rr - Vec2(-2.0 * (1.0 - 1.0 / 1.5), 0.0)).norm(), 1e-14);
  // Continuous at the radius.
  const std::vector<Vec2> edge{Vec2(1.5 - 1e-9, 0.0)};
  obs.nearby_robot_p_WH = edge;
  EXPECT_LT(potentialControl(obs, g).f_rr.norm(), 1e-8);
  g.k_rr = 0.0;
  obs.nearby_robot_p_WH = near;
  EXPECT_EQ(potentialControl(obs, g).f_rr, Vec2::Zero());
}

TEST(PotentialController, NetIsSumAndUIsSaturated) {
  PotentialGains g;
  g.k_ob = 1.0;
  g.k_rr = 1.0;
  g.robot_avoid_radius = 3.0;
  g.leader_feedforward = true;
  g.saturation = 0.05;
  PotentialObservation obs;
  obs.p_WH = Vec2(1, 1);
  obs.v_WH = Vec2(0.5, -0.1);
  obs.p_WVL = Vec2(20, 0);
  obs.a_WVL = Vec2(0.01, 0);
  const std::vector<Vec2> hj{Vec2(3, 3)}, oj{Vec2(1, 1)}, q{Vec2(0, 1)}, near{Vec2(2, 1)};
  obs.neighbor_p_WH = hj;
  obs.neighbor_offset_W = oj;
  obs.obstacle_points_W = q;
  obs.nearby_robot_p_WH = near;
  const PotentialTerms t = potentialControl(obs, g);
  EXPECT_LT((t.net - (t.f_vl + t.f_iv + t.f_ob + t.f_rr + t.f_d + t.f_ff)).norm(), 1e-15);
  ASSERT_GT(t.net.norm(), 0.05);
  EXPECT_NEAR(t.u.norm(), 0.05, 1e-15);
  EXPECT_NEAR(t.u.normalized().dot(t.net.normalized()), 1.0, 1e-12);
}

TEST(PotentialController, GainValidation) {
  PotentialGains g;
  EXPECT_NO_THROW(validatePotentialGains(g));
  g.k_vl = -1;
  EXPECT_THROW(validatePotentialGains(g), std::invalid_argument);
  g = PotentialGains{};
  g.saturation = 0.0;
  EXPECT_THROW(validatePotentialGains(g), std::invalid_argument);
  g = PotentialGains{};
  g.k_f = std::nan("");
  EXPECT_THROW(validatePotentialGains(g), std::invalid_argument);
}

}  // namespace
}  // namespace formsim
