#pragma once
// Passing on the right: the symmetry-breaking rule of the safety layer where paths cross
// (beyond the thesis; docs/safety.md §6).
//
// The braking lines of core/safety_filter.hpp only ever take speed out along the line between
// two robots. Two robots that want to go through each other's place then stop face to face,
// and a ring of robots that swap sides packs into a jam at its centre, each robot held by its
// neighbours on both sides: every robot is safe and none arrives. The rule turns the law's
// nominal handle acceleration u_nom to the robot's right (by default) while robots that do not
// move away stand in its way:
//
//   u_pass = R(−φ) u_nom,   φ = W φ_max,   W = min(1, Σ_j c_j (1 − g_j / ℓ))   (blockedAhead),
//
// over the robots j within the safety range with c_j = r̂·d > 0 (r = h_j − h, d the unit vector
// from h to the place the law was told: 1 straight ahead, 0 beside), gap g_j = max(0, ‖r‖ − D_ij) < ℓ
// (D_ij the sum of both protective disks and the margin, ℓ = `pass_lookahead`), and ḣ_j·r̂ below
// max(ḣ·d / 2, v_min) (j does not move away). The turn keeps the command's size, so the law's
// pull is sent round the robot in its way instead of into it, and the QP below still keeps every
// constraint (the guarantee of docs/safety.md §4 is about the filter's output, whatever u_nom).
// Every robot computes it from the same snapshot: two robots that meet face to face both turn
// to their own right and pass left side to left side; a ring that swaps sides circulates as a
// roundabout before it packs. It depends on no robot order, no thread count and no draw. Robots
// at their places (within their protective disk of it) are not turned: a formation that holds
// its shape, or travels together, is left as the law commands it. Refinements (turnToSide,
// blockedByFilter, makeWay): a moving robot is turned at most 90° (turned back, it circled the
// robots in its way); a robot at rest gets a small pull along d first (its law may hold it in
// a balance with nothing to turn); the caller filters a second time with the share the robots'
// lines took away when that is larger than W (a ring packs with its neighbours beside the
// way); and a robot at its place steps out of the corridor of a robot that must pass.

#include <optional>
#include <span>

#include "core/safety_neighbor.hpp"
#include "core/types.hpp"

namespace formsim {

/// Which way a robot turns where its way is blocked.
enum class PassSide { Right, Left, Off };

/// `controller.safety.pass_*` (docs/scenario-format.md).
struct CrossingConfig {
  PassSide side = PassSide::Right;  ///< right: pass left side to left side, as traffic that keeps right
  double max_turn = 2.356194490192345;  ///< φ_max [rad] in [0, π]: the turn of the law's command when fully blocked (135°)
  double lookahead = 1.5;                ///< [m] > 0: a robot nearer than this (gap between protective disks) can be in the way
};

/// [m/s]: a robot that moves away slower than this is in the way even when this one is at rest.
inline constexpr double kMinReceding = 0.05;

/// d: the unit vector from h [m] to the robot's own place [m]; none within reach [m] of it.
std::optional<Vec2> wayDirection(const Vec2& p_WH, const Vec2& place_W, double reach);

/// W_ahead in [0, 1]: how much the robots within the lookahead stand in the way d (above).
/// v_WH: robot i's handle velocity [m/s]; reach: its r + L [m]; margin [m] ≥ 0.
double blockedAhead(const CrossingConfig& config, const Vec2& p_WH, const Vec2& v_WH, double reach, const Vec2& d,
                    std::span<const SafetyNeighbor> neighbors, double margin);

/// W_filter in [0, 1]: the share of the law's progress along d, u_nom·d > 0, that the filter
/// took away (1 − u·d / u_nom·d, clamped); 0 when the law does not pull along d.
double blockedByFilter(const Vec2& d, const Vec2& u_nom, const Vec2& u_filtered);

/// The least pull along the way d that a blocked robot's command is given before it is turned,
/// as a share of the braking deceleration `decel`.
inline constexpr double kMinWayShare = 0.2;

/// R(∓W φ_max) u: the command turned to the configured side by the share W in [0, 1], where
/// u = u_nom + max(0, ρ·kMinWayShare·decel − u_nom·d) d, ρ = max(0, 1 − ‖ḣ‖/kMinReceding) (1 at
/// rest, 0 from kMinReceding on; decel [m/s²] > 0); u_nom when W = 0.
Vec2 turnToSide(const CrossingConfig& config, const Vec2& d, const Vec2& v_WH, const Vec2& u_nom, double W,
                double decel);

/// The share of `decel` with which a robot at its place steps out of another robot's way.
inline constexpr double kMakeWayShare = 0.5;

/// Δu [m/s²] for robot i at its place (within its reach of it): it steps out of the way of
/// each robot j that is farther than its reach from its own place, when i stands ahead of j on
/// the way to it (r = h_i − h_j, r·d_j > 0), within j's corridor (|d_j × r| < D_ij) and nearer
/// than the lookahead (gap between protective disks, less the margin):
///   kMakeWayShare · decel · Σ_j (1 − gap/ℓ)(1 − |d_j × r|/D_ij) s_j d_j⊥,
/// d_j⊥ the left of d_j, s_j = +1 when i is on j's left (or on its line, as j itself turns to
/// its right with pass_side right; mirrored for left), −1 on its right. Without it a place
/// inside a formed block is reached only by squeezing between robots at their places. The law's
/// own command, which holds i on its place, is faded by (1 − weight) meanwhile (a law that holds
/// its place hard, like consensus, would otherwise cancel the push).
struct MakeWay {
  Vec2 push = Vec2::Zero();  ///< Δu [m/s²] (above)
  double weight = 0.0;       ///< min(1, Σ_j (1 − gap/ℓ)(1 − |d_j × r|/D_ij)): how much i stands in a way
};
MakeWay makeWay(const CrossingConfig& config, const Vec2& p_WH, double reach, std::span<const SafetyNeighbor> neighbors,
                double margin, double decel);

}  // namespace formsim
