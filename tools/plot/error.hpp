#pragma once
// The errors of `formsim plot`, one type per exit code the command line gives them
// (tools/plot/plots.hpp maps them: plotRun() returns 2 for the first two, 1 for the last).

#include <stdexcept>
#include <string>

namespace formsim {

/// The run folder cannot be read: a missing folder or file, a malformed CSV or JSON file.
/// The message names the file and, for CSV files, the line ("DIR/trajectory.csv:17: ...").
/// Thrown before anything is written. Exit code 2 (bad input).
class RunReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The gnuplot program is not on PATH. Thrown before anything is read or written.
/// Exit code 2 (the command cannot work on this machine as set up).
class GnuplotNotFoundError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A stop was requested (SIGINT or SIGTERM, os::stopSignal()) while a run folder was read or
/// drawn: the readers check the flag every few thousand rows, so a huge folder is left
/// promptly. Nothing of this call is left under a final name. The command ends by the signal.
class ReadStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Plotting failed after the input was read: DIR/plots cannot be written, or gnuplot failed
/// (the message carries gnuplot's error output). No PNG of this call is left in place.
/// Exit code 1.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace formsim
