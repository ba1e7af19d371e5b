#pragma once
// What `formsim view` packs into its page: a run folder (docs/outputs.md) read once, through
// plot/run_reader.hpp, and reduced to compact arrays that the page decodes once.
//
// Packing (all little-endian; the page reads them as typed arrays):
//   times      float64 per kept time step [s]
//   poses      int16 per kept step, per robot: x, y, theta, v, omega, quantized linearly
//              (value = offset + q · scale, |q| <= 32767): positions over the world's box
//              (resolution = box size / 65534, e.g. 1.5 mm for a 100 m world), theta
//              wrapped to (−π, π], v and omega over their largest magnitude in the run
//   leader     float32 per kept step: x, y [m], heading [rad] (the formation frame's angle)
//   series     float32 per kept row of series.csv: t, formation_error, shape_error,
//              min_robot_distance, min_obstacle_clearance (NaN where the file has no value)
//   sensed,    (when the run wrote sensed.csv / rays.csv) uint32 start index per kept step
//   rays       (count + 1 entries) into int16 x, y points (quantized as poses) and uint16 robots
// Time steps are decimated uniformly (plot/decimator.hpp: first and last kept) so that
// kept steps × robots <= max_poses; the page interpolates poses between kept steps.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "plot/place_changes.hpp"
#include "plot/run_reader.hpp"

namespace formsim::view {

struct ViewLimits {
  /// Most robot poses kept (kept time steps × robots), >= 2 · robots: 10 bytes each.
  std::size_t max_poses = 200000;
  /// Most rows of series.csv kept, >= 2: 20 bytes each.
  std::size_t max_series = 5000;
  /// Most points of each of sensed.csv and rays.csv kept, >= 1: 6 bytes each.
  std::size_t max_points = 300000;
};

/// Linear quantization of one quantity to int16: value = offset + q · scale.
struct Quantizer {
  double offset = 0;
  double scale = 1;  ///< > 0
  std::int16_t encode(double value) const;
  double decode(std::int16_t q) const { return offset + q * scale; }
};

struct Contact {
  double t = 0;             ///< when it began [s]
  bool robot_robot = true;  ///< else robot–obstacle
  int a = 0, b = 0;         ///< robots a < b, or robot a and obstacle index b
};

/// Points of sensed.csv or rays.csv at the kept time steps.
struct PointLayer {
  bool recorded = false;               ///< the file exists in the run folder
  std::int64_t rows = 0;               ///< rows in the file
  int stride = 1;                      ///< kept for every stride-th kept time step (others empty)
  bool omitted = false;                ///< one kept step alone has more than the point limit: none kept
  std::vector<std::uint32_t> start;    ///< kept steps + 1 entries
  std::vector<std::int16_t> xy;        ///< 2 per point, quantized by the position quantizers
  std::vector<std::uint16_t> robot;    ///< 1 per point
};

struct ViewData {
  std::string dir;
  RunInfo info;
  double dt = 0;                     ///< [s]
  double handle_length = 0;          ///< [m]
  int trajectory_every = 1;
  double trail_seconds = 0;          ///< [s]
  bool leader_frame = false;         ///< offsets turn with the leader's heading
  std::vector<Vec2> offsets;         ///< o_i [m] (places formations), index = robot
  std::vector<Contact> contacts;     ///< metrics.json collisions.events, in order
  std::vector<PlaceChange> place_changes;  ///< places.csv (empty without it: robot i holds place i)
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();  ///< the world's box [m]: robots, leader, obstacles

  std::int64_t recorded_steps = 0;   ///< time steps in trajectory.csv
  std::vector<double> times;         ///< kept time steps [s]
  Quantizer qx, qy, qtheta, qv, qomega;
  std::vector<std::int16_t> poses;   ///< times.size() × count × 5
  std::vector<float> leader;         ///< times.size() × 3
  std::int64_t series_rows = 0;
  std::vector<float> series;         ///< kept rows × 5
  PointLayer sensed, rays;
};

/// Reads and packs the run folder `dir`. Throws RunReadError (plot/error.hpp) naming the
/// file for a missing or malformed folder; std::invalid_argument for limits out of range.
ViewData readViewData(const std::string& dir, const ViewLimits& limits = {});

}  // namespace formsim::view
