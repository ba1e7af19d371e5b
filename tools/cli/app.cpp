// The `formsim` application: every subcommand added from its own file, argv parsed once,
// the given subcommand run. Errors of a scenario file that reach here are bad input (exit 2).
#include "cli/app.hpp"

#include <cstdio>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/subcommands.hpp"
#include "scenario/error.hpp"
#include "sim/run.hpp"

namespace formsim {

int runCli(int argc, char** argv) {
  CLI::App app{"formsim: formation control of differential-drive robot swarms (Box2D)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "formsim 0.1.0");

  const std::vector<cli::Subcommand> subcommands{
      cli::addRunCommand(app),       cli::addPlotCommand(app),  cli::addValidateCommand(app),
      cli::addReproduceCommand(app), cli::addSweepCommand(app), cli::addBenchCommand(app),
      cli::addControllersCommand(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    for (const cli::Subcommand& s : subcommands)
      if (*s.app) return s.run();
    return kExitBadInput;  // unreachable: require_subcommand(1)
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "formsim: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace formsim
