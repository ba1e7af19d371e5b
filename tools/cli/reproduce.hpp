#pragma once
// `formsim reproduce`: runs every thesis scenario of scenarios/ (ch. 5 and Fig. 4.2), checks
// each claim of the thesis against the measured metrics, and writes DIR/REPORT.md with one
// row per claim (the thesis's sentence, what formsim measured, whether it holds), plus each
// run's folder (and plots when gnuplot is there) beside it.

#include <functional>
#include <string>

namespace formsim {

struct ReproduceOptions {
  std::string out_dir;         ///< where REPORT.md and the run folders go
  std::string scenario_dir;    ///< where the fig*.yaml files are
  int jobs = 2;                ///< runs at once (each run is single-threaded and deterministic)
  /// Makes one run's plots in RUN_DIR/plots/ and returns whether it did (the CLI passes
  /// formsim plot; empty: no plots). Called for every thesis run, from the worker threads.
  std::function<bool(const std::string& run_dir)> plot;
  bool quiet = false;
  /// The folder policy (sim/run_folder.hpp) for DIR and each run folder: false refuses one
  /// that holds an earlier reproduction or run; true replaces their files.
  bool force = false;
  int corner_starts = 100;     ///< random starts of the corner scenario, with and without rotation (>= 1)
  /// Seeds of each challenge file and configuration (cli/challenge_table.hpp) in the beyond
  /// section, from scenario_dir/challenge; 0: no challenge table.
  int challenge_seeds = 10;
};

/// Returns 0 when every claim holds, 3 when one does not, 1 when a run failed; throws
/// std::runtime_error for an unusable output directory, a folder the policy refuses (before
/// any run) or a missing scenario file.
int reproduce(const ReproduceOptions& options);

}  // namespace formsim
