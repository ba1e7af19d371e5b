#pragma once
// A robot near robot i, as the safety layer and its crossing rule see it (core/safety_filter.hpp,
// core/crossing_rule.hpp).

#include "core/types.hpp"

namespace formsim {

/// A robot j within range, as robot i sees it (its own body's size and planned deceleration).
struct SafetyNeighbor {
  Vec2 p_WH = Vec2::Zero();  ///< h_j [m]
  Vec2 v_WH = Vec2::Zero();  ///< ḣ_j [m/s]
  double reach = 0.0;        ///< r_j + L_j [m]: its protective disk around h_j
  bool has_place = false;    ///< j steers to a place (for the passing rule's make-way, core/crossing_rule.hpp)
  Vec2 place_W = Vec2::Zero();  ///< j's own place [m], when has_place
};

}  // namespace formsim
