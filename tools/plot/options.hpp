#pragma once
// Settings of `formsim plot` (tools/plot/plots.hpp).

#include <cstddef>
#include <string>

namespace formsim {

struct PlotOptions {
  int width = 1200;   ///< PNG width [pixels], 320..8000
  int height = 800;   ///< PNG height [pixels], 240..8000
  /// Most time steps plotted per robot (and rows of series.csv), >= 2; longer runs are
  /// decimated evenly, keeping the first and the last step (tools/plot/decimator.hpp).
  std::size_t max_points = 2000;
  /// Robots up to which offsets.png has a legend (one entry per robot) and trajectory.png
  /// numbers the final positions, >= 0; above it the legend is left out and the plot says so.
  int legend_max_robots = 12;
  /// The gnuplot program: a name looked up on PATH, or a path containing '/'.
  std::string gnuplot = "gnuplot";
  bool quiet = false;  ///< plotRun: no "wrote ..." line on stderr (errors are always printed)
};

/// Throws std::invalid_argument naming the first setting out of its range.
void validatePlotOptions(const PlotOptions& options);

}  // namespace formsim
