#pragma once
// `formsim view DIR`: DIR/view.html, one self-contained page that replays a finished (or
// interrupted) run folder in a browser: canvas replay with play, pause, step, a timeline
// with the contacts, speed, zoom and pan; layers (trails, neighbour links, places, sensed
// points, rays, contacts); a robot's id and state on click; the formation error, clearance
// and closest-robot-distance curves with a cursor at the current time. No network, no
// server: the data is packed into the page (view/view_data.hpp).
#include <cstdint>
#include <string>

#include "view/view_data.hpp"

namespace formsim::view {

struct ViewOptions {
  ViewLimits limits;
  bool quiet = false;  ///< no summary line on stderr
};

struct ViewResult {
  std::string path;                ///< the page written
  std::size_t bytes = 0;           ///< its size
  std::int64_t recorded_steps = 0; ///< time steps in trajectory.csv
  std::size_t kept_steps = 0;      ///< of them in the page
  bool sensed = false, rays = false;  ///< the run recorded sensed.csv / rays.csv
  bool sensed_omitted = false, rays_omitted = false;  ///< left out: one step has more than the point limit
};

/// Reads DIR (locked meanwhile, as `formsim plot` does) and writes DIR/view.html atomically.
/// Throws RunReadError (plot/error.hpp) for a folder that cannot be read or is in use,
/// os::FileError when the page cannot be written.
ViewResult writeView(const std::string& run_dir, const ViewOptions& options = {});

/// The command: writeView with a summary on stderr ("formsim: wrote DIR/view.html ...").
/// Returns 0, 2 for bad input (an unreadable run folder), 1 when writing failed. Never throws std::exception.
int viewRun(const std::string& run_dir, const ViewOptions& options = {});

/// What --help says about the layers: which need which output settings.
const char* layersHelp();

}  // namespace formsim::view
