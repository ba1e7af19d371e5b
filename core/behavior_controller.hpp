#pragma once
// Behaviour-based formation keeping (`controller.type: behavior`; Balch & Arkin, "Behavior-based
// formation control for multirobot teams", IEEE Trans. Robotics and Automation 14(6), 1998).
//
// Motor schemas, each a desired velocity, summed with weights into one desired velocity V of
// the handle point, which a velocity loop tracks (the handle is a double integrator, eq. 2.5):
//
//   move-to-goal        V_goal = w_goal v_VL                                 (the team's motion)
//   maintain-formation  V_form = w_form m(‖e‖) e/‖e‖,   e = (q_VL + o_i) − h,
//                       m = 0 in the dead zone ‖e‖ < r_dead, (‖e‖ − r_dead)/(r_ctrl − r_dead)
//                       in the controlled zone, 1 beyond r_ctrl (Balch & Arkin's three zones)
//   avoid-obstacle      V_obs = w_obs Σ_m g(d_m; S_obs, M_obs) (h − q_m)/d_m
//   avoid-robot         V_rob = w_rob Σ_k g(d_k; S_rob, M_rob) (h − h_k)/d_k, robots within S_rob
//     with g(d; S, M) = 0 for d > S, (S − d)/(S − M) for M < d ≤ S, and 1 for d ≤ M
//     (Balch & Arkin clamp to "infinity" inside the margin; formsim to the full weight)
//
//   V = V_goal + V_form + V_obs + V_rob, clipped to ‖V‖ ≤ v_max,
//   u = k_track (V − ḣ) + w_goal a_VL   (the leader's change of velocity, fed forward).
//
// The schemas' weights w_form, w_obs, w_rob are speeds [m/s]; w_goal is dimensionless.

#include "core/controller.hpp"
#include "core/controller_registry.hpp"

namespace formsim {

struct BehaviorGains {
  double w_goal = 1.0;        ///< move-to-goal weight [-], >= 0
  double w_form = 1.0;        ///< maintain-formation weight [m/s], >= 0
  double dead_zone = 0.05;    ///< r_dead [m], >= 0
  double control_zone = 2.0;  ///< r_ctrl [m], > r_dead
  double w_obstacle = 1.0;    ///< avoid-obstacle weight [m/s], >= 0
  double obstacle_sphere = 2.0;  ///< S_obs [m], > obstacle_margin
  double obstacle_margin = 0.5;  ///< M_obs [m], >= 0
  double w_robot = 0.8;       ///< avoid-robot weight [m/s], >= 0
  double robot_sphere = 1.2;  ///< S_rob [m], > robot_margin: robots within it are seen
  double robot_margin = 0.4;  ///< M_rob [m], >= 0
  double v_max = 2.0;         ///< bound on ‖V‖ [m/s], > 0
  double k_track = 2.0;       ///< velocity-tracking gain [1/s], > 0
};

/// g(d; S, M) of the avoid schemas (see above), in [0, 1].
double avoidMagnitude(double d, double sphere, double margin);
/// m(‖e‖) of maintain-formation, in [0, 1].
double formationMagnitude(double distance, double dead_zone, double control_zone);

class BehaviorController final : public Controller {
 public:
  explicit BehaviorController(const BehaviorGains& gains);
  Command control(const Observation& obs) const override;
  double nearbyRadius() const override { return gains_.w_robot > 0.0 ? gains_.robot_sphere : 0.0; }

 private:
  BehaviorGains gains_;
};

ControllerInfo behaviorControllerInfo();

}  // namespace formsim
