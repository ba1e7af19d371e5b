// `controller.safety:` — the safety layer of any law (core/safety_filter.hpp, docs/safety.md).
// It is not a parameter of one law, so it is read here, next to the law's declared keys.

#include <algorithm>
#include <numbers>
#include <numeric>

#include "core/geometry.hpp"
#include "core/robot_model.hpp"
#include "core/safety_filter.hpp"
#include "scenario/sections.hpp"

namespace formsim::scenario_yaml {

SafetyConfig readSafety(const Value& section, const RobotBodyDef& robot, std::vector<std::string>& warnings) {
  SafetyConfig config;
  if (!section.isNull() && !section.isMap()) section.expected("a map like {enabled: true, margin: 0.1}");
  const MapReader map =
      section.map({"enabled", "margin", "range", "decel", "horizon", "memory", "pass_side", "pass_turn", "pass_turn_deg", "pass_lookahead"});
  config.enabled = map.boolean("enabled", config.enabled);
  config.margin = map.number("margin", config.margin, Range::nonNegative());
  config.range = map.number("range", config.range, Range::positive());
  config.decel = map.number("decel", config.decel, Range::positive());
  config.horizon = map.boolean("horizon", config.horizon);
  config.memory = map.number("memory", config.memory, Range::closed(0.0, 3600.0));
  // Passing where paths cross (core/crossing_rule.hpp).
  if (auto side = map.find("pass_side")) {
    const std::string word = side->keyword({"right", "left", "off"});
    config.pass.side = word == "right" ? PassSide::Right : word == "left" ? PassSide::Left : PassSide::Off;
  }
  if (auto turn = map.angle("pass_turn", "pass_turn_deg", Range::closed(0.0, std::numbers::pi))) config.pass.max_turn = *turn;
  config.pass.lookahead = map.number("pass_lookahead", config.pass.lookahead, Range::positive());
  if (!config.enabled) {
    const auto keys = map.keys();
    if (std::any_of(keys.begin(), keys.end(), [](const std::string& k) { return k != "enabled"; }))
      warnings.push_back(section.path() + ": the safety parameters have no effect while enabled is false");
    return config;
  }

  const RobotParams& p = robot.params;
  const double reach = p.radius + p.handle_length;
  // Two robots are in contact when their handle points are 2 (r + L) apart at most: a range
  // at or below the distance to keep would not even see the robots it must keep away from.
  const double keep = 2.0 * reach + config.margin;
  if (!(config.range > keep)) {
    const Value& at = map.has("range") ? *map.find("range") : section;
    at.fail("expected range > 2 (radius + handle_length) + margin = " + numberText(keep) + " m, found " +
            numberText(config.range) + " m");
  }
  if (config.horizon && !(safetyHorizonGap(config, p, robot.sensor.range) > 0.0)) {
    const double need = 2.0 * p.handle_length + p.radius + config.margin;
    const Value& at = map.has("horizon") ? *map.find("horizon") : section;
    at.fail("horizon: true needs robot.sensor.range > 2 handle_length + radius + margin = " + numberText(need) +
            " m, found " + numberText(robot.sensor.range) + " m (or set horizon: false)");
  }
  // Braking at `decel` in any direction needs that much from both motors (docs/safety.md).
  const double motors = std::min(robot.max_force / p.mass, p.handle_length * robot.max_torque / p.inertia);
  if (config.decel > motors) {
    warnings.push_back((map.has("decel") ? map.find("decel")->path() : section.path()) + ": decel " +
                       numberText(config.decel) + " m/s^2 exceeds what the motors give in every direction (" +
                       numberText(motors) +
                       " m/s^2, the least of max_force/mass and handle_length*max_torque/inertia): braking as "
                       "planned is not guaranteed");
  }
  return config;
}

void warnStartsInsideClearance(const ScenarioSpec& spec, std::vector<std::string>& warnings) {
  const SafetyConfig& config = spec.controller.safety;
  if (!config.enabled) return;
  const RobotParams& p = spec.robot.params;
  const double reach = p.radius + p.handle_length;
  const double keep = 2.0 * reach + config.margin;
  const auto n = spec.start.states.size();
  std::vector<Vec2> h(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = handleState(spec.start.states[i], p.handle_length).p_WH;
  // A sweep along x: only pairs within `keep` in x are compared.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return h[a].x() < h[b].x(); });
  std::size_t pairs = 0, first_i = 0, first_j = 0;
  double first_d = 0.0;
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n && h[order[b]].x() - h[order[a]].x() < keep; ++b) {
      const double d = (h[order[a]] - h[order[b]]).norm();
      if (!(d < keep)) continue;
      if (pairs++ == 0) {
        first_i = std::min(order[a], order[b]);
        first_j = std::max(order[a], order[b]);
        first_d = d;
      }
    }
  }
  if (pairs > 0)
    warnings.push_back("controller.safety: " + std::to_string(pairs) + " pair" + (pairs == 1 ? "" : "s") +
                       " of robots start inside the clearance the layer keeps (handle points " + numberText(keep) +
                       " m apart: 2 (radius + handle_length) + margin), e.g. robots " + std::to_string(first_i) + " and " +
                       std::to_string(first_j) + " at " + numberText(first_d) +
                       " m; the layer keeps such a pair from closing but does not push it apart (docs/safety.md §3)");
  // Robots × obstacles distance tests: left out above 10⁷ (a scene that large takes seconds here).
  if (static_cast<double>(n) * static_cast<double>(spec.obstacles.size()) > 1e7) return;
  std::size_t near_obstacles = 0, first_robot = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (const Obstacle& o : spec.obstacles) {
      if (signedDistance(o, h[i]) < reach + config.margin) {
        if (near_obstacles++ == 0) first_robot = i;
        break;
      }
    }
  }
  if (near_obstacles > 0)
    warnings.push_back("controller.safety: " + std::to_string(near_obstacles) + " robot" + (near_obstacles == 1 ? "" : "s") +
                       " start with the handle point nearer than radius + handle_length + margin = " +
                       numberText(reach + config.margin) + " m to an obstacle, e.g. robot " + std::to_string(first_robot) +
                       "; the layer's guarantee starts only once it is clear (docs/safety.md §4)");
}

}  // namespace formsim::scenario_yaml
