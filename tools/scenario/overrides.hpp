#pragma once
// --set KEY=VALUE overrides, applied to the parsed YAML tree before validation (internal to
// the loader; the format is in docs/scenario-format.md, "Overrides").

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "scenario/yaml.hpp"

namespace formsim::scenario_yaml {

/// Applies each "KEY=VALUE" in order to `root` (a map). KEY is a dotted path whose segments
/// are map keys or list indices (0-based; the index one past the end appends); under
/// `expect` the rest of the path is one metric name. VALUE is parsed as YAML. Missing
/// intermediate maps (and null values on the way) become maps. Every path an override sets
/// or creates is recorded in `source`, so later errors there name the override. Throws
/// ScenarioError located at "--set KEY=VALUE" for a missing '=', an empty KEY segment, a
/// VALUE that is not valid YAML, an index out of range, or a path through a scalar.
void applyOverrides(YAML::Node& root, const std::vector<std::string>& overrides, Source& source);

}  // namespace formsim::scenario_yaml
