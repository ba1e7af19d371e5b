#pragma once
// The formsim command line as an object: every subcommand with its options, footers (example,
// exit codes) and `help`. runCli parses argv with it; tools/cli/completion_main.cpp writes the
// bash completion from it, so the completion lists exactly the options the program has.
// Internal to the CLI (not installed).
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/subcommands.hpp"

namespace formsim::cli {

struct Application {
  CLI::App app;
  std::vector<Subcommand> subcommands;  ///< in the order of `formsim --help`, `help` last
  std::vector<std::string> names;       ///< their names
};

/// A new application (not movable: the subcommands' callbacks refer to `app`).
std::unique_ptr<Application> makeApplication();

/// A bash completion script for `formsim` (complete -F): subcommands, and each one's options.
std::string bashCompletion(const Application& application);

}  // namespace formsim::cli
