#pragma once
// Leader–follower l–ψ control (`controller.type: leader_follower`; Desai, Ostrowski & Kumar,
// "Modeling and control of formations of nonholonomic mobile robots", IEEE Trans. Robotics and
// Automation 17(6), 2001, §III-A). It commands the unicycle velocity (v, ω) directly: no handle
// point, no feedback linearization.
//
// Follower F keeps a distance l and bearing ψ to its leader robot L. With the follower's
// off-axis point p_F = q_F + d (cos θ_F, sin θ_F) (Desai's d > 0; formsim takes d = L, the
// robot's handle length, so that the formation error is measured at the controlled point),
// and r = p_F − q_L from the leader's axle,
//   l = ‖r‖,  φ = atan2(r),  ψ = φ − θ_L,  γ = φ − θ_F,
// the kinematics are
//   l̇   =  v_F cos γ + d ω_F sin γ − v_L cos ψ
//   l φ̇ = −v_F sin γ + d ω_F cos γ + v_L sin ψ,   ψ̇ = φ̇ − ω_L.
// Asking l̇ = α1 (l_d − l) and ψ̇ = α2 (ψ_d − ψ) (wrapped to (−π, π]) and solving the rotation
// above (always invertible for d > 0):
//   A = α1 (l_d − l) + v_L cos ψ,   B = l (ω_L + α2 (ψ_d − ψ)) − v_L sin ψ
//   v_F = A cos γ − B sin γ,   ω_F = (A sin γ + B cos γ) / d,
// then both scaled by one factor σ = min(1, v_max/|v_F|, omega_max/|ω_F|) so that |v_F| ≤ v_max
// and |ω_F| ≤ omega_max. (v_F, d ω_F) is the off-axis point's velocity in the follower's frame,
// so σ keeps its direction, the one toward the target, and only shortens it (docs/model.md §3a;
// each speed clipped alone turned it toward the heading whenever ω saturated first). The speeds
// are tracked by the velocity loop of core/controller.hpp (wheelInputFor).
//
// The desired (l_d, ψ_d) come from the formation's offsets: the follower's point belongs at its
// place, the leader's handle at its own, so from the leader's axle r_d = o_F − o_L + L e(θ_L)
// (world frame, e(θ) = (cos θ, sin θ)), and l_d = ‖r_d‖, ψ_d = atan2(r_d) − θ_L.
// o_F and o_L are the offsets the robot is told (its own and its neighbour span's), so a layer
// that rewrites them (the escape layer's opening) moves the target consistently.
// Beyond Desai: the leader robot's error from its own place, e_L = h_L − (q_VL + o_L), is passed
// on at most ρ (`follow_radius`): the axle q_L used above is moved by e_L − sat_ρ(e_L),
// sat_ρ(e) = e min(1, ρ/‖e‖), so the target q_L + r_d is q_VL + o_F + sat_ρ(e_L). With
// ‖e_L‖ ≤ ρ this is the law above; a leader robot held far off no longer holds its subtree
// (docs/model.md §3a).
// Leader robot of F: the first j ∈ J_i with j < i (so the leader graph is a tree, no cycle);
// a robot without one follows the virtual leader (q_VL, heading of v_VL, speed ‖v_VL‖, turn
// rate (v × a)/‖v‖²) with r_d = o_F.

#include "core/controller.hpp"
#include "core/controller_registry.hpp"

namespace formsim {

struct LeaderFollowerGains {
  double alpha1 = 1.0;     ///< distance gain [1/s], > 0
  double alpha2 = 1.0;     ///< bearing gain [1/s], > 0
  double v_max = 2.0;      ///< |v| bound [m/s], > 0
  double omega_max = 3.0;  ///< |ω| bound [rad/s], > 0
  /// ρ [m], > 0: how much of its leader robot's error e_j = h_j − (q_VL + o_j) a follower
  /// inherits (at most ρ, along e_j). A large ρ is Desai's law unchanged (docs/model.md §3a).
  double follow_radius = 1.0;
};

/// The leader robot of robot obs.id: an index into obs.swarm, or −1 for the virtual leader.
int leaderRobotOf(const Observation& obs);

/// The l–ψ law for a follower at `follower` (off-axis point d ahead, d > 0) with leader state
/// (q_L, θ_L, v_L, ω_L) and desired r_d (world frame); returns (v_F, ω_F), clipped.
Vec2 lpsiControl(const UnicycleState& follower, double d, const UnicycleState& leader, const Vec2& r_d,
                 const LeaderFollowerGains& gains);

class LeaderFollowerController final : public Controller {
 public:
  explicit LeaderFollowerController(const LeaderFollowerGains& gains);
  Command control(const Observation& obs) const override;

 private:
  LeaderFollowerGains gains_;
};

ControllerInfo leaderFollowerControllerInfo();

}  // namespace formsim
