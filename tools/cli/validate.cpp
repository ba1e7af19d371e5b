// `formsim validate SCENARIO`: load and check a scenario file, print what it is (exit 0) or
// what is wrong (exit 2, from app.cpp).
#include <cstdio>
#include <memory>

#include "cli/subcommands.hpp"

namespace formsim::cli {

Subcommand addValidateCommand(CLI::App& app) {
  auto a = std::make_shared<ScenarioArgs>();
  CLI::App* validate = app.add_subcommand("validate", "check a scenario file; print what is wrong");
  addScenarioArgs(*validate, *a);
  return {validate, [a] {
            const ScenarioSpec spec = load(*a);
            printWarnings(spec);
            std::printf("%s: valid (%d robots, %s controller, %.6g s)\n", spec.source.c_str(), spec.count,
                        spec.controller.type.c_str(), spec.sim.duration);
            return 0;
          }};
}

}  // namespace formsim::cli
