// The scenario arguments of run and validate: SCENARIO, --set KEY=VALUE, --seed.
#include <cstdio>

#include "cli/subcommands.hpp"
#include "scenario/loader.hpp"

namespace formsim::cli {

void addScenarioArgs(CLI::App& cmd, ScenarioArgs& args) {
  cmd.add_option("scenario", args.path, "scenario file (YAML, see docs/scenario-format.md)")->required();
  cmd.add_option("--set", args.overrides, "override a scenario key: KEY=VALUE (dotted path, YAML value); repeatable")
      ->type_name("KEY=VALUE");
  cmd.add_option("--seed", args.seed, "replace the scenario's seed (integer >= 0)")->check(CLI::NonNegativeNumber);
}

ScenarioSpec load(const ScenarioArgs& args) {
  LoadOptions options;
  options.overrides = args.overrides;
  if (args.seed) options.seed = static_cast<std::uint64_t>(*args.seed);
  return loadScenarioFile(args.path, options);
}

void printWarnings(const ScenarioSpec& spec) {
  for (const std::string& w : spec.warnings) std::fprintf(stderr, "formsim: warning: %s: %s\n", spec.source.c_str(), w.c_str());
}

}  // namespace formsim::cli
