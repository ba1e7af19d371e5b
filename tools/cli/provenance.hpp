#pragma once
// A run folder's provenance (docs/outputs.md, "Provenance"): what makes it re-runnable exactly.
//   input.yaml     the scenario file's bytes, as the loader read them
//   run.json       the command line, formsim's and Box2D's versions, the seed, the overrides
//   resolved.yaml  the spec as a scenario file (scenario/resolved_writer.hpp); `formsim run
//                  DIR/resolved.yaml` and `formsim rerun DIR` give the same bytes
// Internal to the CLI (not installed): it knows the command line and the versions.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenario/spec.hpp"

namespace formsim::cli {

/// The process's argv, recorded by runCli before parsing (run.json's "command").
void setCommandLine(int argc, char** argv);
const std::vector<std::string>& commandLine();

/// What the run was made from, besides the spec.
struct RunInput {
  std::string path;                         ///< the scenario file, as given
  std::optional<std::string> bytes;         ///< its bytes, when they were read
  std::vector<std::string> set;             ///< --set KEY=VALUE, in order
  std::vector<std::string> flag_overrides;  ///< the overrides the output flags made (--frames: output.frames=true)
  std::optional<std::uint64_t> seed;        ///< --seed, when given
};

/// Box2D's version formsim was built with ("2.4.1").
std::string box2dVersion();

/// The (name, content) files for RunOptions::files: input.yaml (when bytes are known),
/// run.json, and resolved.yaml (when the format can hold the spec; run.json says why not
/// otherwise).
std::vector<std::pair<std::string, std::string>> provenanceFiles(const ScenarioSpec& spec, const RunInput& input);

}  // namespace formsim::cli
