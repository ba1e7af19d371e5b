// `controller:` — the potential-field (thesis ch. 3) or formation-graph (ch. 4) law and its
// gains (docs/scenario-format.md, "controller").

#include <cmath>
#include <limits>
#include <stdexcept>

#include "scenario/sections.hpp"

namespace formsim::scenario_yaml {
namespace {

const std::vector<std::string> kPotentialKeys = {"k_vl",     "k_iv",       "k_ob",
                                                 "k_f",      "rotate_obstacle_force",
                                                 "saturation", "saturation_mode", "damping",
                                                 "leader_feedforward"};
const std::vector<std::string> kGraphKeys = {"u_max", "lambda1", "lambda2"};

// Tolerance of λ1 + λ2 = 1 (4.9): decimal inputs like 0.3 + 0.7 are not exact in binary.
constexpr double kLambdaSumTolerance = 1e-9;

struct Avoidance {
  double gain = 0.0;    // k_rr: [m²/s²] for potential, [m] for graph
  double radius = 0.0;  // R [m]; 0 = off
};

Avoidance readAvoidance(const MapReader& controller, std::vector<std::string>& warnings) {
  Avoidance out;
  auto value = controller.find("avoid_robots");
  if (!value) return out;
  MapReader map = value->map({"enabled", "radius", "gain"});
  bool enabled = map.boolean("enabled", false);
  double radius = map.number("radius", 1.5, Range::positive());
  double gain = map.number("gain", 0.5, Range::nonNegative());
  if (!enabled) {
    if (map.has("radius") || map.has("gain"))
      warnings.push_back(value->path() + ": radius and gain have no effect while enabled is false");
    return out;
  }
  out.gain = gain;
  out.radius = radius;
  return out;
}

PotentialGains readPotential(const MapReader& map, const Avoidance& avoidance) {
  PotentialGains gains;  // defaults: the thesis's flocking gains (THESIS-NOTES §2)
  gains.k_vl = map.number("k_vl", gains.k_vl, Range::nonNegative());
  gains.k_iv = map.number("k_iv", gains.k_iv, Range::nonNegative());
  gains.k_ob = map.number("k_ob", gains.k_ob, Range::nonNegative());
  gains.k_f = map.number("k_f", gains.k_f, Range::nonNegative());
  gains.rotate_obstacle_force = map.boolean("rotate_obstacle_force", gains.rotate_obstacle_force);
  if (auto value = map.find("saturation")) {
    if (value->isWord("none")) {
      gains.saturation = std::numeric_limits<double>::infinity();
    } else {
      Range range = Range::positive();
      range.allow_inf = true;
      gains.saturation = value->number(range, range.describe() + " or none");
    }
  }
  if (auto value = map.find("saturation_mode")) {
    std::string mode = value->keyword({"norm", "componentwise", "none"});
    gains.saturation_mode = mode == "norm"            ? SaturationMode::Norm
                            : mode == "componentwise" ? SaturationMode::ComponentWise
                                                      : SaturationMode::None;
  }
  if (auto value = map.find("damping"))
    gains.damping = value->keyword({"absolute", "relative"}) == "relative" ? DampingMode::RelativeToLeader
                                                                           : DampingMode::Absolute;
  gains.leader_feedforward = map.boolean("leader_feedforward", gains.leader_feedforward);
  gains.k_rr = avoidance.gain;
  gains.robot_avoid_radius = avoidance.radius;
  return gains;
}

GraphGains readGraph(const MapReader& map, const Avoidance& avoidance) {
  GraphGains gains;
  gains.u_max = map.number("u_max", gains.u_max, Range::positive());
  const Range unit_open = Range::open(0.0, 1.0);
  auto lambda1 = map.find("lambda1");
  auto lambda2 = map.find("lambda2");
  double l1 = lambda1 ? lambda1->number(unit_open) : gains.lambda1;
  if (lambda2) {
    double l2 = lambda2->number(unit_open);
    if (!lambda1) {
      l1 = 1.0 - l2;  // giving one derives the other
    } else if (std::abs(l1 + l2 - 1.0) > kLambdaSumTolerance) {
      lambda2->fail("expected lambda1 + lambda2 = 1 (eq. 4.9), found " + numberText(l1) + " + " + numberText(l2) +
                    " = " + numberText(l1 + l2));
    }
  }
  gains.lambda1 = l1;
  gains.k_rr = avoidance.gain;
  gains.robot_avoid_radius = avoidance.radius;
  return gains;
}

}  // namespace

ControllerSpec readController(const Value& section, std::vector<std::string>& warnings) {
  std::vector<std::string> allowed = {"type", "avoid_robots"};
  allowed.insert(allowed.end(), kPotentialKeys.begin(), kPotentialKeys.end());
  allowed.insert(allowed.end(), kGraphKeys.begin(), kGraphKeys.end());
  MapReader map = section.map(allowed);

  ControllerSpec spec;
  spec.type = map.require("type").keyword({"potential", "graph"}) == "graph" ? ControllerType::Graph
                                                                            : ControllerType::Potential;
  // Keys of the other law are errors, not silently ignored: a k_vl under a graph
  // controller means the user expects an effect that will not happen.
  const auto& foreign = spec.type == ControllerType::Graph ? kPotentialKeys : kGraphKeys;
  for (const std::string& key : foreign)
    if (map.has(key))
      map.notUsed(key, spec.type == ControllerType::Graph ? "by controller type graph (it is a potential-field gain)"
                                                          : "by controller type potential (it is a graph-controller gain)");

  Avoidance avoidance = readAvoidance(map, warnings);
  try {
    if (spec.type == ControllerType::Potential) {
      spec.potential = readPotential(map, avoidance);
      validatePotentialGains(spec.potential);
    } else {
      spec.graph = readGraph(map, avoidance);
      validateGraphGains(spec.graph);
    }
  } catch (const std::invalid_argument& e) {
    // Every key was range-checked above; this catches a rule only core knows.
    section.fail(e.what());
  }
  return spec;
}

}  // namespace formsim::scenario_yaml
