#pragma once
// Basic types shared by every formsim module.
//
// Notation (after Drake's monogram notation): p_WA is the position of point A
// measured in the world frame W. Points used here:
//   A  the robot's axle centre (the unicycle's reference point q),
//   H  the handle point, a distance L ahead of the axle (docs/model.md §1),
//   VL the virtual leader.
// All quantities are SI: metres, seconds, radians, kilograms, newtons, N·m.

#include <Eigen/Core>

namespace formsim {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

/// Physical parameters of one differential-drive robot.
struct RobotParams {
  double mass = 1.0;           ///< m [kg], > 0
  double inertia = 0.08;       ///< J about the axle centre [kg·m²], > 0
  double handle_length = 0.2;  ///< L [m], > 0: distance of the handle point ahead of the axle
  double radius = 0.4;         ///< chassis radius [m], > 0
};

/// State of one unicycle robot (docs/model.md §1).
struct UnicycleState {
  Vec2 p_WA = Vec2::Zero();  ///< axle-centre position q in the world [m]
  double theta = 0.0;        ///< heading [rad], measured from world +x, counter-clockwise
  double v = 0.0;            ///< forward speed along the heading [m/s]
  double omega = 0.0;        ///< turn rate [rad/s]
};

/// Input of one robot: forward force along the heading at the axle, torque about the axle.
struct WheelInput {
  double force = 0.0;   ///< F [N]
  double torque = 0.0;  ///< T [N·m]
};

/// Handle-point kinematic state: the double integrator every controller works on.
struct HandleState {
  Vec2 p_WH = Vec2::Zero();  ///< handle position h [m]
  Vec2 v_WH = Vec2::Zero();  ///< handle velocity p = ḣ [m/s]
};

/// One range ray's hit (physics' PhysicsWorld::sense fills them, the safety layer reads them).
struct RayHitPoint {
  int ray = 0;               ///< ray index k in [0, K): ray k points at θ + 2πk/K
  int obstacle = 0;          ///< index of the obstacle it hit
  Vec2 p_W = Vec2::Zero();   ///< the hit in the world [m], at the (possibly noisy) range
};

}  // namespace formsim
