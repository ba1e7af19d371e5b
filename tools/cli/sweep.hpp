#pragma once
// `formsim sweep`: many `formsim run`s of one scenario over seeds and parameter values
// (tools/cli/sweep_plan.hpp gives the order and the folder names).
//
//   formsim sweep SCENARIO --seeds N [--vary KEY=A:B:STEPS | KEY=V1,V2,...]... --jobs J --out DIR
//       runs every combination on J worker processes (fork/exec of this very binary), each in
//       DIR/runs/<index>_<KEY=VALUE...>_seed<k> (its formsim.log and exit_code beside the run's
//       outputs), then writes DIR/summary.csv, DIR/summary_by_value.csv and DIR/summary.png.
//   ... --emit-jobs FILE   writes one `formsim run ...` command line per run to FILE instead
//       (and DIR/sweep.json), for GNU parallel or a Slurm array; nothing is run.
//   formsim sweep --collect DIR   rebuilds the summaries from the finished run folders.
//
// DIR/summary.csv, one row per run in sweep order (not completion order):
//   index, <each varied key>, seed, exit_code, status, collisions_rr, collisions_ro,
//   formation_error_final, formation_error_max, converged_time, wall_seconds, success, run
// exit_code: the run's exit code as recorded by the sweep (DIR/runs/X/exit_code); for a run
// made elsewhere without that file, 0 for a complete run and 1 for a failed or interrupted
// one; empty when the run has no metrics.json (not run). success: 1 when the run completed
// with no collision of either kind and converged_time is not null (the formation recovered).
// summary_by_value.csv: per combination of the varied values, runs, successes, success_rate,
// mean and max of formation_error_max, mean collisions.

#include <functional>
#include <string>
#include <vector>

#include "cli/sweep_plan.hpp"

namespace formsim {

struct SweepOptions {
  std::string scenario;               ///< scenario file
  int seeds = 1;                      ///< seeds 1..seeds, >= 1
  std::vector<SweepAxis> axes;        ///< --vary, in order
  int jobs = 1;                       ///< worker processes at once, 1..256
  std::string out_dir;                ///< DIR
  std::string emit_jobs;              ///< non-empty: write command lines there, run nothing
  std::string program = "/proc/self/exe";  ///< the formsim binary the workers exec
  std::string emit_program;           ///< program name in emitted lines; empty: program's real path
  bool quiet = false;                 ///< no progress on stderr
  /// The folder policy (sim/run_folder.hpp): false refuses a DIR that holds an earlier sweep
  /// (sweep.json) or run folders with runs in them; true replaces them (each run with --force).
  bool force = false;
  /// Checks one combination's overrides before anything runs (the scenario loader, supplied by
  /// main so that this library needs no YAML); returns "" when valid, else the message.
  std::function<std::string(const std::vector<std::string>& overrides)> validate;
};

/// Runs (or emits) the sweep; returns 0 when every run completed (exit 0, or 3 for a failed
/// `expect:` check, which is a result), 1 when a run failed or could not start, 2 for bad
/// options or a combination the loader rejects (nothing run).
int runSweep(const SweepOptions& options);

/// Rebuilds DIR/summary.csv (and the per-value summary and plot) from DIR/sweep.json and the
/// run folders; returns 0, or 2 when DIR has no readable sweep.json.
int collectSweep(const std::string& dir, bool quiet);

}  // namespace formsim
