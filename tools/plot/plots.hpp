#pragma once
// `formsim plot DIR`: PNG plots of a finished run folder (written by `formsim run`), drawn by
// gnuplot (Debian package gnuplot-nox; terminal pngcairo), in DIR/plots/:
//   trajectory.png  obstacles, the leader's path, each robot's handle path, start positions
//                   (open circles), the final formation (dots and neighbour links), the leader's
//                   final position (star); equal axis scales
//   offsets.png     hx − x_VL and hy − y_VL of each robot over time (thesis Figs. 5.2, 5.3)
//   series.png      formation error (with the convergence tolerance), minimum robot distance
//                   and minimum obstacle clearance over time
// beside the data (.dat) and scripts (.gp) that made them (tools/plot/scripts.hpp), so a user
// can edit a script and run `gnuplot NAME.gp` in DIR/plots again.

#include <cstdint>
#include <string>
#include <vector>

#include "plot/error.hpp"
#include "plot/options.hpp"

namespace formsim {

struct PlotResult {
  std::vector<std::string> pngs;   ///< paths of the PNG files written, in the order above
  std::int64_t trajectory_steps = 0;  ///< recorded time steps in trajectory.csv
  std::size_t plotted_steps = 0;      ///< of them plotted per robot (after decimation)
};

/// Writes the plots. Order: the options are checked (std::invalid_argument), gnuplot is
/// looked up (GnuplotNotFoundError, nothing read or written), the whole run folder is read
/// and checked (RunReadError, nothing written), then DIR/plots is created and filled. Each
/// PNG is drawn under an unpredictable temporary name (os::Dir::createTemp) and the three are renamed into place
/// only when all three succeeded; on a PlotError no PNG of this call is left behind
/// (PNGs of an earlier call stay as they were).
PlotResult writePlots(const std::string& run_dir, const PlotOptions& options = {});

/// The command: writePlots, reporting on stderr ("formsim: ..."). Returns 0 on success,
/// 2 for bad input (RunReadError, GnuplotNotFoundError, std::invalid_argument), 1 when
/// plotting failed (PlotError or another std::exception). Never throws std::exception.
int plotRun(const std::string& run_dir, const PlotOptions& options = {});

}  // namespace formsim
