#pragma once
// A ScenarioSpec written back as a scenario file that the loader accepts and reads to the same
// spec: the run's `resolved.yaml` (docs/outputs.md). Nothing in it is left to be derived again:
// the starts drawn from the seed are written as explicit states, the shape as offsets with
// explicit neighbour sets (and edges with their distances for a graph law), every key of
// sim, robot, leader, output and expect with its value. The seed stays, because the sensor
// noise is drawn from it (physics/physics_world.hpp, counter-based, so the same seed gives
// the same noise).
//
// Two parts are written as the input gave them, for the run to be the same byte for byte:
//   - controller: the parameters the input set (with --set) are keys; the others are
//     comments with their default ("# k_ob: 0.5  (default)"). A law may read whether a key
//     was given (the graph law derives lambda1 from a given lambda2), and a group switched
//     off warns about its other keys only if they were given.
//   - leader.plan: kept as a plan, with its clearance in metres (the planned path is written
//     as a comment): the planner is deterministic, and a squeezed plan keeps its warning.
//
// Numbers are the shortest text that reads back to the same double (std::to_chars, as the
// CSV files), so loading the file gives bit-identical values.

#include <stdexcept>
#include <string>

#include "scenario/spec.hpp"

namespace formsim {

/// A spec that the scenario format cannot hold: several groups (formsim bench builds them in
/// code), a law built in code without its parameter values, a start with a speed.
struct NotWritableError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// The spec as scenario-file YAML; `header` (may be empty) is written first as comment lines.
/// Throws NotWritableError for a spec the format cannot express.
std::string resolvedScenarioYaml(const ScenarioSpec& spec, const std::string& header = "");

/// The shortest decimal text that reads back to exactly `x` (".inf", "-.inf"; "-0.0" keeps the
/// sign of a negative zero). NaN is not a value of any scenario key: NotWritableError.
std::string yamlNumber(double x);

/// `text` as a YAML double-quoted scalar (every byte kept; control characters escaped).
std::string yamlString(const std::string& text);

}  // namespace formsim
