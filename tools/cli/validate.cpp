// `formsim validate SCENARIO...`: load and check scenario files, print what each is or what is
// wrong with it. Every file is checked (a bad one does not hide the next); `-` reads the
// scenario from standard input. Exit 0 when all are valid, 2 when any is not.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/subcommands.hpp"
#include "os/printable.hpp"
#include "scenario/loader.hpp"
#include "sim/run.hpp"

namespace formsim::cli {

namespace {

/// Standard input is read up to this many bytes; a scenario is a few kB.
constexpr std::size_t kStdinLimit = 16u << 20;  // 16 MiB

struct ValidateArgs {
  std::vector<std::string> paths;
  std::vector<std::string> overrides;
  std::optional<std::string> seed;  ///< --seed as given; parseSeed reads it
};

/// Reads all of standard input into `text`; false (with `error` set) when it is larger than
/// kStdinLimit or cannot be read.
bool readStdin(std::string& text, std::string& error) {
  char buf[65536];
  for (;;) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, stdin);
    if (text.size() + n > kStdinLimit) {
      error = "standard input: larger than 16 MiB; not a scenario file";
      return false;
    }
    text.append(buf, n);
    if (n < sizeof buf) break;
  }
  if (std::ferror(stdin)) {
    error = "standard input: cannot be read";
    return false;
  }
  return true;
}

int validate(const ValidateArgs& a) {
  LoadOptions options;
  options.overrides = a.overrides;
  if (a.seed) options.seed = parseSeed(*a.seed);
  bool all_valid = true, stdin_used = false;
  for (const std::string& path : a.paths) {
    try {
      ScenarioSpec spec;
      if (path == "-") {
        if (stdin_used) {
          std::fprintf(stderr, "formsim: validate: '-' (standard input) can be given once\n");
          all_valid = false;
          continue;
        }
        stdin_used = true;
        std::string text, error;
        if (!readStdin(text, error)) {
          std::fprintf(stderr, "formsim: %s\n", error.c_str());
          all_valid = false;
          continue;
        }
        spec = loadScenarioString(text, "<stdin>", options);
      } else {
        spec = loadScenarioFile(path, options);
      }
      printWarnings(spec);
      std::printf("%s: valid (%d robots, %s controller, %.6g s)\n", printable(spec.source).c_str(), spec.count,
                  spec.controller.type.c_str(), spec.sim.duration);
    } catch (const ScenarioError& e) {
      std::fprintf(stderr, "formsim: %s\n", terminalSafe(e.what()).c_str());
      all_valid = false;
    }
  }
  std::fflush(stdout);
  return all_valid ? kExitOk : kExitBadInput;
}

}  // namespace

Subcommand addValidateCommand(CLI::App& app) {
  auto a = std::make_shared<ValidateArgs>();
  CLI::App* validate_cmd = app.add_subcommand("validate", "check scenario files; print what each is, or what is wrong");
  validate_cmd->add_option("scenarios", a->paths, "scenario files (YAML, see docs/scenario-format.md); - reads standard input")
      ->required();
  validate_cmd->add_option("--set", a->overrides, "override a scenario key in every file: KEY=VALUE (dotted path, YAML value); repeatable")
      ->type_name("KEY=VALUE");
  // Read as text and parsed by parseSeed: CLI11 would clamp or wrap values beyond 2^64 − 1.
  validate_cmd->add_option("--seed", a->seed, "replace the scenarios' seed (integer in 0..18446744073709551615)")
      ->type_name("SEED");
  return {validate_cmd, [a] { return validate(*a); }, "formsim validate my_scenario.yaml scenarios/fig5_6_passage.yaml"};
}

}  // namespace formsim::cli
