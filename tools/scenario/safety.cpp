// `controller.safety:` — the safety layer of any law (core/safety_filter.hpp, docs/safety.md).
// It is not a parameter of one law, so it is read here, next to the law's declared keys.

#include <algorithm>

#include "core/safety_filter.hpp"
#include "scenario/sections.hpp"

namespace formsim::scenario_yaml {

SafetyConfig readSafety(const Value& section, const RobotBodyDef& robot, std::vector<std::string>& warnings) {
  SafetyConfig config;
  if (!section.isNull() && !section.isMap()) section.expected("a map like {enabled: true, margin: 0.1}");
  const MapReader map = section.map({"enabled", "margin", "range", "decel", "horizon", "memory"});
  config.enabled = map.boolean("enabled", config.enabled);
  config.margin = map.number("margin", config.margin, Range::nonNegative());
  config.range = map.number("range", config.range, Range::positive());
  config.decel = map.number("decel", config.decel, Range::positive());
  config.horizon = map.boolean("horizon", config.horizon);
  config.memory = map.number("memory", config.memory, Range::closed(0.0, 3600.0));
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

}  // namespace formsim::scenario_yaml
