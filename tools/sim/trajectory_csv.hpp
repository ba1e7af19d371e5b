#pragma once
// trajectory.csv (docs/outputs.md): one row per robot and recorded step, written the same way
// by `formsim run` and by `formsim bench` (whose record phase must cost what a run's does).

#include <span>
#include <string>
#include <vector>

#include "sim/csv_writer.hpp"
#include "sim/simulation.hpp"

namespace formsim {

/// The header of trajectory.csv: t, robot, x, y, theta, v, omega, hx, hy, F, T.
const std::vector<std::string>& trajectoryColumns();

/// Appends the rows of time t [s]: robot index, axle position [m], heading [rad], speed
/// [m/s], turn rate [rad/s], handle point [m], wheel force [N] and torque [N m].
void writeTrajectoryRows(CsvWriter& out, double t, std::span<const RobotSnapshot> snapshot);

}  // namespace formsim
