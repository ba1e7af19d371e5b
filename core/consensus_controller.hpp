#pragma once
// Displacement-based consensus with leader tracking (`controller.type: consensus`; Ren & Beard,
// "Distributed Consensus in Multi-vehicle Cooperative Control", 2008, ch. 4; Oh, Park & Ahn,
// "A survey of multi-agent formation control", Automatica 2015, §4: displacement-based).
//
// On the handle points (double integrators, eq. 2.5), robot i drives its displacements to its
// neighbours toward the desired ones, h_i − h_j → o_i − o_j, and its relative velocities to
// zero, and tracks its place around the virtual leader:
//
//   u_i = −k_p Σ_{j∈J_i} ((h_i − h_j) − (o_i − o_j)) − k_v Σ_{j∈J_i} (ḣ_i − ḣ_j)
//         − k_l (h_i − (q_VL + o_i)) − k_d (ḣ_i − v_VL) + a_VL
//   (+ the avoid_robots repulsion k_rr (1/d − 1/R) (h − h_k)/d of the potential law), then
//   ‖u_i‖ ≤ saturation.
//
// With k_l > 0 and k_d > 0 every robot converges to its place for any neighbour graph
// (the leader terms alone make each error a damped oscillator ë = −k_l e − k_d ė, and the
// consensus terms add a positive semidefinite Laplacian coupling: L ⊗ I for undirected J).

#include <limits>

#include "core/controller.hpp"
#include "core/controller_registry.hpp"

namespace formsim {

struct ConsensusGains {
  double k_p = 0.5;  ///< displacement gain [1/s²], >= 0
  double k_v = 1.0;  ///< relative-velocity gain [1/s], >= 0
  double k_l = 0.5;  ///< leader (place) tracking [1/s²], >= 0
  double k_d = 1.0;  ///< velocity tracking of the leader [1/s], >= 0
  bool feedforward = true;  ///< add a_VL
  double saturation = std::numeric_limits<double>::infinity();  ///< bound on ‖u‖ [m/s²], > 0; inf = none
  double k_rr = 0.0, robot_avoid_radius = 0.0;  ///< avoid_robots (as PotentialGains)
};

class ConsensusController final : public Controller {
 public:
  explicit ConsensusController(const ConsensusGains& gains);
  Command control(const Observation& obs) const override;
  double nearbyRadius() const override { return gains_.robot_avoid_radius; }
  const ConsensusGains& gains() const { return gains_; }

 private:
  ConsensusGains gains_;
};

ControllerInfo consensusControllerInfo();

}  // namespace formsim
