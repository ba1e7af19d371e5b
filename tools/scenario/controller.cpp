// `controller:` — `type` names a registered law (core/controller_registry.hpp); the other keys
// are its declared parameters (docs/scenario-format.md, "controller"). Nothing here knows a
// particular law: the keys, types, ranges and defaults all come from the declarations.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/controller_registry.hpp"
#include "scenario/sections.hpp"

namespace formsim::scenario_yaml {
namespace {

std::string topKey(const std::string& name) { return name.substr(0, name.find('.')); }
std::string subKey(const std::string& name) {
  const auto dot = name.find('.');
  return dot == std::string::npos ? std::string() : name.substr(dot + 1);
}

Range toRange(const ParamRange& r) { return {r.lo, r.hi, r.lo_open, r.hi_open, r.allow_inf}; }

bool declaresTop(const ControllerInfo& info, const std::string& key) {
  return std::any_of(info.params.begin(), info.params.end(), [&](const ParamDecl& d) { return topKey(d.name) == key; });
}

void readParam(const ParamDecl& decl, const Value& value, ParamValues& out) {
  switch (decl.type) {
    case ParamType::Boolean:
      out.setBoolean(decl.name, value.boolean());
      return;
    case ParamType::Keyword:
      out.setWord(decl.name, value.keyword(decl.words));
      return;
    case ParamType::Number: {
      if (!decl.inf_word.empty() && value.isWord(decl.inf_word)) {
        out.setNumber(decl.name, std::numeric_limits<double>::infinity());
        return;
      }
      const Range range = toRange(decl.range);
      out.setNumber(decl.name, value.number(range, decl.inf_word.empty() ? "" : range.describe() + " or " + decl.inf_word));
      return;
    }
  }
}

// The Value of a declared parameter (present in the file), for blaming a combination of values.
std::optional<Value> valueOf(const ControllerInfo& info, const MapReader& map, const std::string& name) {
  auto top = map.find(topKey(name));
  if (!top || subKey(name).empty()) return top;
  std::vector<std::string> keys;
  for (const ParamDecl& d : info.params)
    if (topKey(d.name) == topKey(name)) keys.push_back(subKey(d.name));
  return top->map(keys).find(subKey(name));
}

// controller.escape: {enabled, margin, lookahead, replan_period, blocked_timeout, circle_segments,
// settle_radius, open_hold, held_speed, held_delay, open_scale_max, yield_time, reassign_period}.
EscapeConfig readEscape(const Value& section, const ControllerInfo& info, std::vector<std::string>& warnings) {
  if (!section.isMap())
    section.expected(
        "a map with enabled, margin, lookahead, replan_period, blocked_timeout, circle_segments, settle_radius, "
        "open_hold, held_speed, held_delay, open_scale_max, yield_time, reassign_period");
  const std::vector<std::string> others = {"margin", "lookahead", "replan_period", "blocked_timeout", "circle_segments",
                                           "settle_radius", "open_hold", "held_speed", "held_delay",
                                           "open_scale_max", "yield_time", "reassign_period"};
  std::vector<std::string> keys = {"enabled"};
  keys.insert(keys.end(), others.begin(), others.end());
  MapReader map = section.map(keys);
  EscapeConfig c;
  c.enabled = map.boolean("enabled", true);
  c.margin = map.number("margin", c.margin, Range::nonNegative());
  c.lookahead = map.number("lookahead", c.lookahead, Range::positive());
  c.replan_period = map.number("replan_period", c.replan_period, Range::positive());
  c.blocked_timeout = map.number("blocked_timeout", c.blocked_timeout, Range::positive());
  c.circle_segments = static_cast<int>(map.integer("circle_segments", c.circle_segments, 8, 256));
  c.settle_radius = map.number("settle_radius", c.settle_radius, Range::nonNegative());
  c.open_hold = map.number("open_hold", c.open_hold, Range::nonNegative());
  c.held_speed = map.number("held_speed", c.held_speed, Range::nonNegative());
  c.held_delay = map.number("held_delay", c.held_delay, Range::nonNegative());
  c.open_scale_max = map.number("open_scale_max", c.open_scale_max, Range::closed(1.0, std::numeric_limits<double>::infinity()));
  c.yield_time = map.number("yield_time", c.yield_time, Range::nonNegative());
  c.reassign_period = map.number("reassign_period", c.reassign_period, Range::nonNegative());
  if (c.enabled && info.formation != FormationKind::Places) {
    Value where = map.find("enabled").value_or(section);
    where.fail("the escape layer needs a law that steers each robot to a place around the leader; controller type " +
               info.name + " aligns distances between robots instead");
  }
  if (!c.enabled && std::any_of(others.begin(), others.end(), [&](const std::string& k) { return map.has(k); }))
    warnings.push_back(section.path() + ": its parameters have no effect while enabled is false");
  return c;
}

}  // namespace

ControllerSpec readController(const Value& section, const RobotBodyDef& robot, std::vector<std::string>& warnings) {
  const std::vector<const ControllerInfo*> laws = registeredControllers();
  // `safety` (tools/scenario/safety.cpp) and `escape` (core/escape.hpp) are layers every law can
  // run with, not one law's parameters.
  std::vector<std::string> allowed = {"type", "safety", "escape"}, names;
  for (const ControllerInfo* law : laws) {
    names.push_back(law->name);
    for (const ParamDecl& d : law->params)
      if (std::find(allowed.begin(), allowed.end(), topKey(d.name)) == allowed.end()) allowed.push_back(topKey(d.name));
  }
  MapReader map = section.map(allowed);

  const std::string type = map.require("type").keyword(names);
  const ControllerInfo& info = *findController(type);
  // Keys of another law are errors, not silently ignored: a k_vl under a graph controller
  // means the user expects an effect that will not happen.
  for (const std::string& key : map.keys()) {
    if (key == "type" || key == "safety" || key == "escape" || declaresTop(info, key)) continue;
    for (const ControllerInfo* other : laws)
      if (declaresTop(*other, key)) map.notUsed(key, "by controller type " + type + " (it is " + other->param_noun + ")");
  }

  ParamValues values = info.defaults();
  // Nested groups first (`avoid_robots: {enabled, radius, gain}`), then the plain keys.
  std::vector<std::string> groups;
  for (const ParamDecl& d : info.params)
    if (!subKey(d.name).empty() && std::find(groups.begin(), groups.end(), topKey(d.name)) == groups.end())
      groups.push_back(topKey(d.name));
  for (const std::string& group : groups) {
    auto value = map.find(group);
    if (!value) continue;
    std::vector<std::string> keys;
    for (const ParamDecl& d : info.params)
      if (topKey(d.name) == group) keys.push_back(subKey(d.name));
    MapReader sub = value->map(keys);
    std::vector<std::string> others;
    for (const ParamDecl& d : info.params) {
      if (topKey(d.name) != group) continue;
      if (subKey(d.name) != "enabled") others.push_back(subKey(d.name));
      if (auto v = sub.find(subKey(d.name))) readParam(d, *v, values);
    }
    const std::string enabled = group + ".enabled";
    if (info.find(enabled) && !values.boolean(enabled)) {
      const bool any = std::any_of(others.begin(), others.end(), [&](const std::string& k) { return sub.has(k); });
      if (any) {
        std::string list;
        for (std::size_t k = 0; k < others.size(); ++k)
          list += (k == 0 ? "" : k + 1 == others.size() ? " and " : ", ") + others[k];
        warnings.push_back(value->path() + ": " + list + (others.size() > 1 ? " have" : " has") +
                           " no effect while enabled is false");
      }
    }
  }
  for (const ParamDecl& d : info.params)
    if (subKey(d.name).empty())
      if (auto v = map.find(d.name)) readParam(d, *v, values);

  ControllerSpec spec;
  if (auto safety = map.find("safety")) spec.safety = readSafety(*safety, robot, warnings);
  spec.type = type;
  spec.formation = info.formation;
  spec.params = values;
  if (auto escape = map.find("escape")) spec.escape = readEscape(*escape, info, warnings);
  try {
    spec.law = info.build(values);
  } catch (const ParamError& e) {
    if (auto v = valueOf(info, map, e.param)) v->fail(e.what());
    section.fail(e.what());
  } catch (const std::invalid_argument& e) {
    // Every key was range-checked above; this catches a rule only the law knows.
    section.fail(e.what());
  }
  return spec;
}

}  // namespace formsim::scenario_yaml
