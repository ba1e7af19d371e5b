#pragma once
// A run folder (written by `formsim run`, docs/outputs.md) as the source of frames: the
// FrameSetup from scenario.json, the contacts from metrics.json, and the recorded steps of
// trajectory.csv, leader.csv, sensed.csv and rays.csv (places.csv, small, read whole), streamed one time step at a time (a
// run of millions of rows is never held in memory).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/leader_path.hpp"
#include "plot/csv_reader.hpp"
#include "plot/place_changes.hpp"
#include "sim/frame_recorder.hpp"

namespace formsim {

/// What the folder's JSON files say, and which optional files it has.
struct RecordedRun {
  std::string dir;
  FrameSetup setup;           ///< from scenario.json; setup.output holds the run's own settings
  double handle_length = 0;   ///< L [m] (handle points of interpolated poses)
  bool leader_frame = false;  ///< formation.frame: leader (offsets turn with the leader's heading)
  LeaderPath leader;          ///< the leader's path, speed and start time (its heading)
  /// metrics.json's leader_pacing; nothing when the run was killed before writing it.
  std::optional<bool> pacing;
  int trajectory_every = 1;   ///< output.trajectory_every of the run, >= 1
  std::string status;         ///< metrics.json status: complete, failed, interrupted or running
  /// metrics.json's collisions.events, in order, with time = k·dt of the step after the one in
  /// which each began; nothing when metrics.json has none (a run that was killed).
  std::optional<std::vector<ContactEvent>> contacts;
  bool has_sensed = false;    ///< sensed.csv is there (output.sensing)
  bool has_rays = false;      ///< rays.csv is there (output.sensing)
  /// places.csv's rows (the escape layer gave the places anew), in file order. Empty without
  /// the file: robot i holds place i.
  std::vector<PlaceChange> place_changes;
};

/// Reads and checks DIR/scenario.json and DIR/metrics.json, and that trajectory.csv and
/// leader.csv exist. Throws RunReadError (plot/error.hpp) naming the file and key.
RecordedRun openRecordedRun(const std::string& dir);

/// One recorded time step of trajectory.csv with leader.csv's row of the same time.
struct RecordedStep {
  double t = 0;                     ///< [s]
  Vec2 leader = Vec2::Zero();       ///< q_VL [m]
  Vec2 leader_v = Vec2::Zero();     ///< its velocity [m/s]
  std::vector<FrameState::Robot> robots;  ///< p_WA, theta, p_WH (place_W left zero)
};

/// The pose a fraction alpha in [0, 1] of the way from a to b: axle position and heading
/// linear (the heading is the body's unwrapped angle, so no turn is taken the long way), the
/// handle point h = q + L (cos θ, sin θ) of that pose (docs/model.md §1); place_W is left zero.
FrameState::Robot interpolatePose(const FrameState::Robot& a, const FrameState::Robot& b, double alpha,
                                  double handle_length);

/// trajectory.csv and leader.csv in lock step.
class StepReader {
 public:
  /// Opens both files of `run`; throws RunReadError.
  explicit StepReader(const RecordedRun& run);
  /// The next whole time step into `step`; false at the end. Throws RunReadError for rows
  /// that are not robots 0..count−1 of one time, times that do not increase, a leader.csv
  /// that does not match. A time step cut short at the end of the file (a run killed during
  /// a write) ends the steps with the one before it.
  bool next(RecordedStep& step);

 private:
  int count_;
  PlotCsvReader trajectory_, leader_;
  bool any_ = false;
  double last_t_ = 0;
};

/// sensed.csv or rays.csv (t, robot, x, y), read forward by time.
class PointReader {
 public:
  /// Opens DIR/name; throws RunReadError.
  PointReader(const std::string& dir, const std::string& name, int count);
  /// The rows of time t [s] (robot, point), robots in order: rows before t are skipped, rows
  /// after it stay for a later call. Times must be asked in increasing order.
  void at(double t, std::vector<std::pair<int, Vec2>>& out);
  /// Reads (and checks) every row left; returns how many.
  std::int64_t skipAll();

 private:
  bool read();  ///< the next row into pending_ (has_pending_); false at the end
  int count_;
  PlotCsvReader csv_;
  bool has_pending_ = false, ended_ = false, any_ = false;
  double pending_t_ = 0;
  std::pair<int, Vec2> pending_;
};

}  // namespace formsim
