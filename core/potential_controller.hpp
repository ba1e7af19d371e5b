#pragma once
// Potential-field formation controller with a virtual leader (docs/model.md §2, thesis ch. 3).
//
// Everything is per unit mass: the terms are handle accelerations [m/s²], and the output u
// is fed to feedbackLinearize (eq. 2.5). Positions are handle points h, velocities ḣ = p.

#include <limits>
#include <span>

#include "core/controller.hpp"
#include "core/controller_registry.hpp"
#include "core/saturation.hpp"
#include "core/types.hpp"

namespace formsim {

/// Absolute: F_D = −k_f p / √(1 + ‖p‖), the thesis's law (3.18); with a moving leader it
/// leaves a steady lag e = k_f s / (k_VL √(1 + s)) behind the places (docs/model.md §2).
/// RelativeToLeader: the same law on the velocity relative to the leader, p − v_VL; no lag.
enum class DampingMode { Absolute /* thesis 3.18 */, RelativeToLeader };

struct PotentialGains {
  double k_vl = 0.01;   ///< leader attraction [1/s²], >= 0                     (3.1–3.3)
  double k_iv = 0.005;  ///< neighbour spring [1/s²], >= 0                      (3.4–3.7)
  double k_ob = 1.0;    ///< obstacle repulsion [m²/s²], >= 0: magnitude k_ob/d (3.8–3.9)
  /// Damping (3.18), >= 0. Unit [1/s] for slow motion: F_D ≈ −k_f p when ‖p‖ ≪ 1 m/s.
  /// (The law's √(1 + ‖p‖) takes ‖p‖ as a number in m/s, so it is not dimensionally
  /// homogeneous; formsim keeps it as printed, with SI numbers.)
  double k_f = 0.2;
  double saturation = std::numeric_limits<double>::infinity();  ///< λ [m/s²], > 0; inf = none (3.21)
  SaturationMode saturation_mode = SaturationMode::Norm;         ///< see saturation.hpp for why Norm
  bool rotate_obstacle_force = true;  ///< rotate the summed F_OB toward the leader (3.10–3.14)
  DampingMode damping = DampingMode::Absolute;
  bool leader_feedforward = false;  ///< add the leader's acceleration a_VL to u (f_ff)
  /// Repulsion from nearby robots (beyond the thesis, its open item §5), >= 0 [m²/s²]:
  /// f_rr = Σ_k k_rr (1/d_k − 1/R) (h − h_k)/d_k for d_k < R, so its magnitude falls
  /// continuously to zero at the radius R (no jump when a robot enters the radius).
  double k_rr = 0.0;
  double robot_avoid_radius = 0.0;  ///< R [m], >= 0: robots nearer than this repel; 0 = off
};

/// Throws std::invalid_argument naming the first gain out of its documented range.
void validatePotentialGains(const PotentialGains& gains);

/// Everything robot i knows this step, world frame.
struct PotentialObservation {
  Vec2 p_WH = Vec2::Zero(), v_WH = Vec2::Zero();                      ///< own handle position [m], velocity [m/s]
  Vec2 p_WVL = Vec2::Zero(), v_WVL = Vec2::Zero(), a_WVL = Vec2::Zero();  ///< virtual leader [m], [m/s], [m/s²]
  Vec2 offset_W = Vec2::Zero();              ///< o_i [m] in the world frame (the runner rotates leader-frame offsets)
  std::span<const Vec2> neighbor_p_WH;       ///< h_j for j in J_i [m]
  std::span<const Vec2> neighbor_offset_W;   ///< o_j for j in J_i, same order and size [m]
  std::span<const Vec2> obstacle_points_W;   ///< q_OB,m: closest sensed point per obstacle [m]
  std::span<const Vec2> nearby_robot_p_WH;   ///< handles of other robots within robot_avoid_radius (may be empty) [m]
};

/// Each term inspectable, all [m/s²] (per unit mass).
struct PotentialTerms {
  Vec2 f_vl = Vec2::Zero();      ///< leader attraction (3.3)
  Vec2 f_iv = Vec2::Zero();      ///< neighbour springs (3.7)
  Vec2 f_ob_raw = Vec2::Zero();  ///< obstacle repulsion before rotation (3.9)
  Vec2 f_ob = Vec2::Zero();      ///< obstacle repulsion after rotation (3.14); = f_ob_raw when off
  Vec2 f_rr = Vec2::Zero();      ///< robot–robot repulsion (beyond the thesis)
  Vec2 f_d = Vec2::Zero();       ///< damping (3.18), already signed to oppose velocity
  Vec2 f_ff = Vec2::Zero();      ///< leader feedforward a_VL (or zero)
  Vec2 net = Vec2::Zero();       ///< f_vl + f_iv + f_ob + f_rr + f_d + f_ff, before saturation (3.19–3.20)
  Vec2 u = Vec2::Zero();         ///< after saturation (3.21): the commanded handle acceleration
};

/// The control law (3.1–3.21) for one robot. Points coinciding with h (distance exactly
/// 0) contribute nothing to f_ob_raw / f_rr rather than NaN: their direction is undefined.
/// The rotation uses the direction from h to the virtual leader p_WVL (the thesis's θ_VL).
/// Span sizes of neighbor_p_WH and neighbor_offset_W must match (asserted).
PotentialTerms potentialControl(const PotentialObservation& obs, const PotentialGains& gains);

/// (3.10–3.14): a vector of the same length as f_ob along the bisector of the directions of
/// f_ob and direction_to_leader (need not be unit), i.e. along
/// atan2(sin θ_OB + sin θ_VL, cos θ_OB + cos θ_VL). If f_ob or the leader direction is zero,
/// f_ob is returned unchanged. If the two are exactly opposite (the unit vectors sum to
/// less than 1e-12 in norm), the bisector is undefined and formsim picks the side obtained
/// by rotating f_ob by +90° (counter-clockwise): deterministic, and the result is still
/// perpendicular to the leader direction, i.e. a slide along the obstacle's surface.
Vec2 rotateTowardLeader(const Vec2& f_ob, const Vec2& direction_to_leader);

/// Potential of the leader attraction (3.1): U = k_vl/2 ‖h − place‖², so −∇U = F_VL with
/// place = q_VL + o_i [m]. Unit [m²/s²].
double leaderPotential(const Vec2& p_WH, const Vec2& place_W, double k_vl);

/// Potential of the neighbour springs (3.4) as seen by robot i with the neighbours held
/// fixed: U = k_iv/2 Σ_j ‖h_j − h − (o_j − o_i)‖², so −∇_h U = F_IV. Unit [m²/s²].
double neighborPotential(const Vec2& p_WH, std::span<const Vec2> neighbor_p_WH,
                         std::span<const Vec2> neighbor_offset_W, const Vec2& offset_W, double k_iv);

/// Potential of the obstacle repulsion: U = −k_ob Σ_m ln ‖h − q_m‖, so −∇U = F_OB (3.9).
/// Unit [m²/s²] (up to an additive constant). Points at distance 0 are skipped.
double obstaclePotential(const Vec2& p_WH, std::span<const Vec2> obstacle_points_W, double k_ob);

/// The potential-field law as a Controller (`controller.type: potential`): potentialControl
/// on the Observation, commanding the handle acceleration u (fed through eq. 2.5).
class PotentialFieldController final : public Controller {
 public:
  /// Throws std::invalid_argument for gains out of range (validatePotentialGains).
  explicit PotentialFieldController(const PotentialGains& gains);
  Command control(const Observation& obs) const override;
  /// Every term of robot obs's law (what control() commands is terms(obs).u).
  PotentialTerms terms(const Observation& obs) const;
  double nearbyRadius() const override { return gains_.robot_avoid_radius; }
  const PotentialGains& gains() const { return gains_; }

 private:
  PotentialGains gains_;
};

/// Its registry entry: the parameters of `controller:` for type potential.
ControllerInfo potentialControllerInfo();

}  // namespace formsim
