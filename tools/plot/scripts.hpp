#pragma once
// The gnuplot data (.dat) and scripts (.gp) of `formsim plot`, as text: pure functions of
// the run's data, so the same run folder always gives the same bytes.
//
// Files (all in DIR/plots/, numbers written by std::to_chars, missing values as NaN, which
// gnuplot skips, breaking the line there):
//   paths.dat        block i (gnuplot `index i`) = robot i+1: t [s], hx [m], hy [m]
//   offsets.dat      block i = robot i+1: t [s], hx − x_VL [m], hy − y_VL [m]
//   starts.dat       first recorded handle positions: x [m], y [m], robot (1-based)
//   final.dat        last recorded handle positions:  x [m], y [m], robot (1-based)
//   links.dat        neighbour links of the final formation, one two-point segment each
//   leader_path.dat  the leader's waypoints (scenario.json leader.path)
//   leader_final.dat the leader's last recorded position (leader.csv)
//   obstacles.dat    solid obstacles as closed outlines (circles as 96-gons, the first vertex
//                    repeated at the end), one block each
//   walls.dat        walls as polylines, one block each
//   series.dat       t [s], formation error [m], shape error [m], min robot distance [m],
//                    min obstacle clearance [m]
//   trajectory.gp, offsets.gp, series.gp: each writes the PNG of its name; run in DIR/plots
//   as `gnuplot NAME.gp`, or with -e "outfile='other.png'" to write elsewhere.

#include <string>
#include <vector>

#include "plot/options.hpp"
#include "plot/run_reader.hpp"

namespace formsim {

struct PlotFile {
  std::string name;     ///< file name inside DIR/plots
  std::string content;
};

/// The scripts in the order they are run, each writing <stem>.png.
inline const std::vector<std::string>& plotScriptStems() {
  static const std::vector<std::string> stems = {"trajectory", "offsets", "series"};
  return stems;
}

/// Every .dat and .gp file for the three plots, in a fixed order.
std::vector<PlotFile> plotFiles(const RunData& data, const PlotOptions& options);

/// Outline of a solid obstacle (box, circle, polygon) as a closed polygon, CCW, first
/// vertex not repeated; circles become regular `circle_segments`-gons. Empty for walls.
std::vector<Vec2> obstacleOutline(const Obstacle& obstacle, int circle_segments = 96);

}  // namespace formsim
