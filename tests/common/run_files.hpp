#pragma once
// Helpers shared by the tests that run whole scenarios and read their output folders
// (readFile and freshDir: tests/common/files.hpp).

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/run.hpp"
#include "tests/common/files.hpp"

namespace formsim::test {

/// runScenario into `dir`, quietly (with force: replacing a run already there, as --force);
/// returns the exit code.
inline int runQuiet(const ScenarioSpec& spec, const std::filesystem::path& dir, bool force = false) {
  RunOptions options;
  options.out_dir = dir.string();
  options.quiet = true;
  options.force = force;
  return runScenario(spec, options);
}

}  // namespace formsim::test
