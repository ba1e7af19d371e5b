#pragma once
// Reading scenario files (docs/scenario-format.md) into a validated ScenarioSpec.
//
// The loader is the one place where user values are checked: everything it returns is in
// range, random starts are drawn, shapes are expanded. Every problem is a ScenarioError
// with the position, the dotted key, what was expected and what was found.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenario/error.hpp"
#include "scenario/spec.hpp"

namespace formsim {

/// The largest scenario file (or text) the loader reads [bytes]: 16 MiB, a thousand times the
/// largest scenario of scenarios/. A larger one is a ScenarioError before it is parsed; a file
/// is read with this bound, so /dev/zero or an endless FIFO is refused too.
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{16} << 20;

struct LoadOptions {
  /// "KEY=VALUE" from --set, applied in order before validation. KEY is a dotted path
  /// (controller.k_ob, robot.sensor.rays, leader.path.1); VALUE is parsed as YAML.
  std::vector<std::string> overrides;
  /// --seed: replaces the file's `seed`.
  std::optional<std::uint64_t> seed;
};

/// Reads and validates the scenario file at `path`. Throws ScenarioError (messages start
/// with `path`, or with "--set KEY=VALUE" for a problem in an override).
ScenarioSpec loadScenarioFile(const std::string& path, const LoadOptions& options = {});

/// The bytes of the scenario file at `path`, read with the limit of kMaxScenarioBytes (what
/// loadScenarioFile reads; a run keeps them as its input.yaml). Throws ScenarioError.
std::string readScenarioFile(const std::string& path);

/// The same for YAML text; `source_name` stands for the file name in messages and in
/// ScenarioSpec::source.
ScenarioSpec loadScenarioString(const std::string& yaml_text, const std::string& source_name,
                                const LoadOptions& options = {});

}  // namespace formsim
