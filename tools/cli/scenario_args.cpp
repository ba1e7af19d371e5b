// The scenario arguments of run and validate: SCENARIO, --set KEY=VALUE, --seed.
#include <charconv>
#include <cstdio>

#include "cli/subcommands.hpp"
#include "os/printable.hpp"
#include "scenario/loader.hpp"

namespace formsim::cli {

void addScenarioArgs(CLI::App& cmd, ScenarioArgs& args) {
  cmd.add_option("scenario", args.path, "scenario file (YAML, see docs/scenario-format.md)")->required();
  cmd.add_option("--set", args.overrides, "override a scenario key: KEY=VALUE (dotted path, YAML value); repeatable")
      ->type_name("KEY=VALUE");
  // Read as text and parsed here: CLI11 would clamp or wrap values beyond 2^64 − 1.
  cmd.add_option("--seed", args.seed, "replace the scenario's seed (integer in 0..18446744073709551615)")
      ->type_name("SEED");
}

std::uint64_t parseSeed(const std::string& text) {
  std::uint64_t seed = 0;
  const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(begin, end, seed);
  if (begin == end || !(*begin >= '0' && *begin <= '9') || error != std::errc() || stop != end)
    throw ScenarioError("expected an integer in 0..18446744073709551615, found '" + text + "'", "--seed", 0, 0, "");
  return seed;
}

ScenarioSpec load(const ScenarioArgs& args) {
  std::string text;
  return load(args, text);
}

ScenarioSpec load(const ScenarioArgs& args, std::string& text) {
  LoadOptions options;
  options.overrides = args.overrides;
  if (args.seed) options.seed = parseSeed(*args.seed);
  // Read once: the run keeps these very bytes as its input.yaml.
  text = readScenarioFile(args.path);
  return loadScenarioString(text, args.path, options);
}

void printWarnings(const ScenarioSpec& spec) {
  for (const std::string& w : spec.warnings)
    std::fprintf(stderr, "formsim: warning: %s: %s\n", printable(spec.source).c_str(), printable(w).c_str());
}

}  // namespace formsim::cli
