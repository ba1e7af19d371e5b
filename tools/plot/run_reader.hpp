#pragma once
// Reading a finished run folder (written by `formsim run`, tools/sim/run.hpp) for
// `formsim plot`: scenario.json (tools/sim/run_spec_json.hpp), metrics.json
// (tools/sim/run_metrics.hpp), and the per-step CSV files, streamed and decimated so that a
// trajectory of millions of rows is never held in memory.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.hpp"
#include "core/types.hpp"

namespace formsim {

/// What the plots need from scenario.json and metrics.json.
struct RunInfo {
  std::string name;                  ///< scenario name
  std::string controller;            ///< the law's registered name ("potential", "graph", ...)
  bool places = true;                ///< offsets around the leader (else a distance graph: edges)
  int count = 0;                     ///< robots, >= 1
  double robot_radius = 0;           ///< chassis radius r [m], > 0
  std::vector<Obstacle> obstacles;   ///< world frame [m]
  std::vector<Vec2> leader_path;     ///< the virtual leader's waypoints [m], >= 1
  /// Links drawn between robots of the final formation (0-based indices, a < b, sorted,
  /// each unordered pair once): formation.neighbors for the potential controller (one-way
  /// sets, drawn as undirected segments), formation.edges for the graph controller.
  std::vector<std::pair<int, int>> links;

  std::string status = "complete";   ///< metrics.json status: "complete", "failed", "interrupted"
  std::string message;               ///< metrics.json message (why a run failed), may be empty
  double convergence_tolerance = 0;  ///< [m], >= 0
  std::optional<double> converged_time;           ///< [s]
  std::optional<double> min_robot_distance;       ///< [m], with its time [s]
  double min_robot_distance_time = 0;
  std::optional<double> min_obstacle_clearance;   ///< [m], with its time [s]
  double min_obstacle_clearance_time = 0;
  std::optional<double> robot_distance_horizon;   ///< [m]
};

/// One recorded time step of trajectory.csv with the leader.csv row of the same time.
struct TrajectorySample {
  double t = 0;              ///< [s]
  Vec2 p_WVL = Vec2::Zero(); ///< virtual leader position [m]
  std::vector<Vec2> p_WH;    ///< handle point of each robot (hx, hy) [m], index = robot
};

/// One row of series.csv; the last two are empty fields in the file when they have no value.
struct SeriesSample {
  double t = 0;                  ///< [s]
  double formation_error = 0;    ///< [m]
  double shape_error = 0;        ///< [m]
  std::optional<double> min_robot_distance;      ///< [m]
  std::optional<double> min_obstacle_clearance;  ///< [m]
};

struct RunData {
  std::string dir;
  RunInfo info;
  /// Decimated time steps: at most max_samples, the first and the last always among them.
  std::vector<TrajectorySample> trajectory;
  std::int64_t trajectory_steps = 0;  ///< time steps in trajectory.csv before decimation
  std::vector<SeriesSample> series;   ///< decimated like trajectory
  std::int64_t series_rows = 0;       ///< rows in series.csv before decimation
};

/// One robot's row of trajectory.csv (every column but t and robot).
struct TrajectoryRow {
  Vec2 p_WA = Vec2::Zero();  ///< axle centre (x, y) [m]
  double theta = 0;          ///< heading [rad], not wrapped
  double v = 0;              ///< forward speed [m/s]
  double omega = 0;          ///< turn rate [rad/s]
  Vec2 p_WH = Vec2::Zero();  ///< handle point (hx, hy) [m]
  double F = 0, T = 0;       ///< commanded force [N] and torque [N·m]
};

/// One complete time step of trajectory.csv (rows of robots 0..count−1) with leader.csv's row.
struct TrajectoryStep {
  double t = 0;                  ///< [s]
  Vec2 p_WVL = Vec2::Zero();     ///< virtual leader position [m]
  Vec2 v_WVL = Vec2::Zero();     ///< virtual leader velocity [m/s]
  std::vector<TrajectoryRow> robots;  ///< index = robot
};

/// scenario.json and metrics.json of the run folder `dir`, checked as readRun checks them.
/// Throws RunReadError.
RunInfo readRunInfo(const std::string& dir);

/// Streams trajectory.csv and leader.csv of `dir` (robots 0..count−1 per time step), with
/// readRun's checks, calling `step` once per complete time step in order; the step passed
/// may be moved from. Returns the number of time steps. Throws RunReadError.
std::int64_t forEachTrajectoryStep(const std::string& dir, int count, const std::function<void(TrajectoryStep&)>& step);

/// series.csv of `dir`, decimated to at most max_samples rows (>= 2), with readRun's checks;
/// `rows` gets the row count before decimation. Throws RunReadError.
std::vector<SeriesSample> readSeries(const std::string& dir, std::size_t max_samples, std::int64_t& rows);

/// Reads and checks the run folder `dir`. max_samples >= 2: the most time steps kept of
/// trajectory.csv (so points per robot) and rows of series.csv.
/// Checks: the folder and its five files exist; JSON files parse and have the keys used;
/// CSV headers are exact; every row has the header's field count and finite numbers
/// (empty allowed only where series.csv has no value); trajectory.csv's rows of one time
/// are robots 0..count−1 in order with strictly increasing times; leader.csv has one row
/// per time step of trajectory.csv at the same time.
/// Throws RunReadError naming the file (and line) on any failure; std::invalid_argument
/// for max_samples < 2.
RunData readRun(const std::string& dir, std::size_t max_samples);

}  // namespace formsim
