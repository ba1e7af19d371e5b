#pragma once
// sensed.csv and rays.csv (docs/outputs.md), written by `formsim run` when output.sensing is
// true, at the times of trajectory.csv: what each robot's range sensor saw, so that
// `formsim render` and `formsim view` can draw it without simulating.
//   sensed.csv  t, robot, x, y: each sensed obstacle point q_OB (the nearest hit of each
//               obstacle, with the sensor's noise: what the controller was given)
//   rays.csv    t, robot, x, y: the end point of each of the robot's K rays (its first hit, or
//               the full range), without noise: what the frames draw as rays

#include <string>
#include <vector>

#include "sim/csv_writer.hpp"
#include "sim/simulation.hpp"

namespace formsim {

/// The header of sensed.csv and of rays.csv: t, robot, x, y.
const std::vector<std::string>& sensingColumns();

/// Appends the sensed points of every robot at the simulation's current step (time t [s]),
/// robots in index order, each robot's points in obstacle-index order. Call after
/// senseAndControl.
void writeSensedRows(CsvWriter& out, double t, const Simulation& sim);

/// Appends the K ray end points of every robot at the current step (time t [s]), robots in
/// index order, rays in sensor order (ray 0 along the heading). `scratch` is reused.
void writeRayRows(CsvWriter& out, double t, const Simulation& sim, std::vector<Vec2>& scratch);

}  // namespace formsim
