#pragma once
// Formation-graph controller (docs/model.md §3, eq. 4.9–4.11; Olfati-Saber & Murray 2002).
//
//   u_i = (ū/|J_i|) Σ_{j∈J_i} λ1 σ(‖h_i − h_j‖ − d_ij) u_ij − ū λ2 σ(p_i)        (4.9)
//   u_ij = (h_j − h_i)/‖h_j − h_i‖,  σ(y) = y/√(1 + ‖y‖²),  λ1 + λ2 = 1          (4.10–4.11)
//
// ‖u_i‖ ≤ ū by construction. Only distances are controlled: the final position and
// orientation of the formation depend on the initial conditions.

#include <span>

#include "core/controller.hpp"
#include "core/controller_registry.hpp"
#include "core/types.hpp"

namespace formsim {

struct GraphGains {
  double u_max = 1.0;    ///< ū [m/s²], > 0: bound on ‖u‖
  double lambda1 = 0.5;  ///< λ1, in (0, 1): weight of the structural term; λ2 = 1 − λ1 weights damping
  /// Robot–robot avoidance weight [m], >= 0 (beyond the thesis). The avoidance vector
  /// a = Σ_k k_rr (1/d_k − 1/R) (h − h_k)/d_k over nearby robots with d_k < R is
  /// dimensionless like σ and is added to the mean structural vector
  /// s = (1/|J_i|) Σ σ(·) u_ij; the sum w = s + a is then clipped to ‖w‖ ≤ 1 and scaled by
  /// ū λ1. So ‖u‖ ≤ ū λ1 + ū λ2 = ū still holds, and with k_rr = 0 the law is exactly 4.9
  /// (‖s‖ < 1 always, the clip never acts).
  double k_rr = 0.0;
  double robot_avoid_radius = 0.0;  ///< R [m], >= 0; 0 = avoidance off
};

/// Throws std::invalid_argument naming the first gain out of its documented range.
void validateGraphGains(const GraphGains& gains);

struct GraphObservation {
  Vec2 p_WH = Vec2::Zero(), v_WH = Vec2::Zero();  ///< own handle position [m], velocity [m/s]
  std::span<const Vec2> neighbor_p_WH;       ///< h_j for j in J_i [m]
  std::span<const double> desired_distance;  ///< d_ij [m] > 0, same order and size as neighbor_p_WH
  std::span<const Vec2> nearby_robot_p_WH;   ///< handles of robots within robot_avoid_radius (may be empty) [m]
};

/// All [m/s²]; structural + damping + f_rr = u exactly.
struct GraphTerms {
  Vec2 structural = Vec2::Zero();  ///< ū λ1 × (clipped share of) the mean structural vector
  Vec2 damping = Vec2::Zero();     ///< −ū λ2 σ(p)
  Vec2 f_rr = Vec2::Zero();        ///< ū λ1 × (clipped share of) the avoidance vector
  Vec2 u = Vec2::Zero();           ///< the commanded handle acceleration, ‖u‖ ≤ ū
};

/// Eq. 4.9 for one robot. A neighbour coinciding with h (‖h_j − h_i‖ = 0) has no defined
/// direction u_ij: it contributes zero (but still counts in |J_i|). A robot with no
/// neighbours gets only damping (and avoidance). Likewise a nearby robot at distance 0
/// contributes no avoidance.
GraphTerms graphControl(const GraphObservation& obs, const GraphGains& gains);

/// σ(y) = y / √(1 + ‖y‖²)  (4.11): ‖σ(y)‖ < 1 (rounds to 1 for huge y), σ(y) ≈ y near 0.
Vec2 sigma(const Vec2& y);
double sigma(double y);

/// The formation-graph law as a Controller (`controller.type: graph`): graphControl on the
/// Observation (neighbours = the edges i -> j, d_ij = neighbor_distance), commanding u.
class FormationGraphController final : public Controller {
 public:
  /// Throws std::invalid_argument for gains out of range (validateGraphGains).
  explicit FormationGraphController(const GraphGains& gains);
  Command control(const Observation& obs) const override;
  double nearbyRadius() const override { return gains_.robot_avoid_radius; }
  const GraphGains& gains() const { return gains_; }

 private:
  GraphGains gains_;
};

/// Its registry entry. lambda1 + lambda2 = 1 (4.9): giving one derives the other; giving both
/// that do not sum to 1 (within 1e-9) is refused at lambda2.
ControllerInfo graphControllerInfo();

}  // namespace formsim
