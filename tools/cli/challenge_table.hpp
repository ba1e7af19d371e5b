#pragma once
// The challenge table (issue 14, docs/safety.md): every scenario file of a folder
// (scenarios/challenge/), each over seeds 1..N, in four configurations:
//   thesis       the file's law alone: controller.safety and controller.escape off;
//   escape_only  + the escape layer (controller.escape.enabled=true), safety off;
//   safety       + the safety layer (controller.safety.enabled=true), escape off;
//   escape       + safety + the escape layer.
// (A build without the safety layer runs "safety off" as the file is, and reports the safety
// configurations as not available.)
// Per scenario and configuration: runs with zero contacts (robot–robot and robot–obstacle),
// runs arrived (metrics.json `arrived`: every robot at its own place at the end, for the
// arrival window), runs in shape (metrics.json `reformed`: the Procrustes shape error under
// the convergence tolerance, anywhere), the mean time to get through (converged_time, over the
// runs that converged), the smallest clearance (chassis to chassis, min_robot_distance − 2 ×
// radius − the chassis' contact skin, and chassis to obstacle, min_obstacle_clearance, both to
// Box2D's contact surfaces so that a contact is a clearance <= 0) over the runs, and the runs
// the escape layer ended blocked. A configuration the build or the law
// does not support (no safety layer; escape with a law of distances) is reported as such.

#include <string>

namespace formsim {

struct ChallengeOptions {
  std::string scenario_dir;  ///< the folder of *.yaml challenge files (sorted by name)
  std::string out_dir;       ///< the runs go to out_dir/<file stem>/<config>_seed<k>/
  int seeds = 10;            ///< seeds 1..seeds per scenario and configuration, >= 1
  int jobs = 2;              ///< runs at once, >= 1
  bool quiet = false;
  bool force = false;        ///< replace the runs of an earlier challenge in out_dir (--force)
  /// A built-in or registered law that replaces each file's (with that law's default
  /// parameters; the layers as each configuration says); empty: the file's own law (--law).
  std::string law;
};

/// Runs everything and returns the table in Markdown (with its footnotes). Throws
/// std::runtime_error when the folder holds no scenario file, and RunFolderError (before any
/// run) when a run folder holds an earlier run and !force (one run per folder, docs/outputs.md).
std::string challengeTable(const ChallengeOptions& options);

}  // namespace formsim
