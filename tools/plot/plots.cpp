#include "plot/plots.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "os/dir.hpp"
#include "os/printable.hpp"
#include "os/signals.hpp"
#include "plot/gnuplot.hpp"
#include "plot/run_reader.hpp"
#include "plot/scripts.hpp"

namespace formsim {

namespace {

namespace fs = std::filesystem;

}  // namespace

PlotResult writePlots(const std::string& run_dir, const PlotOptions& options) {
  // SIGINT and SIGTERM stop the reading (ReadStopped from the CSV readers) and gnuplot
  // (runGnuplot ends it); no PNG of this call is then left (the temporaries are removed), and
  // the command ends by the signal. The command's session, when a command runs this.
  const os::StopSignals stop_signals;
  validatePlotOptions(options);
  const std::string gnuplot = findGnuplot(options.gnuplot);
  if (gnuplot.empty()) {
    throw GnuplotNotFoundError("formsim plot needs the gnuplot program, and '" + options.gnuplot +
                               "' is not " + (options.gnuplot.find('/') == std::string::npos ? "on PATH" : "an executable file") +
                               ": install the Debian package gnuplot-nox (apt-get install gnuplot-nox)");
  }

  // The run folder is opened once and locked before anything in it is read (a run still
  // writing it is "in use", not a baffling half-written file; no run or plot writes into it
  // meanwhile); plots/ and every file in it are made relative to it, never through a planted
  // link (os/dir.hpp). gnuplot works in plots/, so no path is written into a script.
  os::Dir run;
  try {
    run = os::Dir::open(run_dir, /*create=*/false);
    run.lock("formsim run or plot");
  } catch (const os::InUseError& e) {
    throw RunReadError(e.what());
  } catch (const os::FileError& e) {
    throw RunReadError(e.what());
  }
  const RunData data = readRun(run_dir, options.max_points);
  if (os::stopSignal() != 0) throw ReadStopped(run_dir + ": stopped before the plots were written");

  os::Dir plots;
  try {
    plots = run.subdir("plots", /*create=*/true);
    for (const PlotFile& f : plotFiles(data, options)) plots.writeAtomically(f.name, f.content);
  } catch (const os::InUseError& e) {
    throw RunReadError(e.what());
  } catch (const os::FileError& e) {
    throw PlotError(e.what());
  }

  const std::vector<std::string>& stems = plotScriptStems();
  // Each PNG is drawn into a fresh temporary file of formsim's own (unpredictable name,
  // O_EXCL), which gnuplot then overwrites by that name, and renamed into place at the end.
  std::vector<std::string> temps(stems.size());
  auto removeTemps = [&] {
    for (const std::string& t : temps)
      if (!t.empty()) ::unlinkat(plots.fd(), t.c_str(), 0);
  };
  try {
    for (std::size_t k = 0; k < stems.size(); ++k) {
      const std::string& stem = stems[k];
      ::close(plots.createTemp(stem + ".png", temps[k]));
      runGnuplot(gnuplot, plots.fd(), plots.path(), stem + ".gp", temps[k]);
      struct stat st;
      if (::fstatat(plots.fd(), temps[k].c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode) || st.st_size == 0) {
        throw PlotError("gnuplot ran " + plots.pathOf(stem + ".gp") + " but wrote no picture");
      }
    }
    // All three or none: a stop after the last gnuplot still leaves the old PNGs.
    if (os::stopSignal() != 0) throw ReadStopped(run_dir + ": stopped before the plots were put in place");
    PlotResult result;
    for (std::size_t k = 0; k < stems.size(); ++k) {
      plots.commit(temps[k], stems[k] + ".png");
      temps[k].clear();
      result.pngs.push_back(plots.pathOf(stems[k] + ".png"));
    }
    result.trajectory_steps = data.trajectory_steps;
    result.plotted_steps = data.trajectory.size();
    return result;
  } catch (const os::FileError& e) {
    removeTemps();
    throw PlotError(e.what());
  } catch (...) {
    removeTemps();
    throw;
  }
}

int plotRun(const std::string& run_dir, const PlotOptions& options) {
  try {
    const PlotResult r = writePlots(run_dir, options);
    if (!options.quiet) {
      std::fprintf(stderr, "formsim: plots of %s (%zu of %lld recorded steps per robot) in %s\n", run_dir.c_str(),
                   r.plotted_steps, static_cast<long long>(r.trajectory_steps),
                   (fs::path(run_dir) / "plots").string().c_str());
    }
    return 0;
  } catch (const ReadStopped&) {
    std::fprintf(stderr, "formsim: plot: interrupted by %s; no plot was replaced\n",
                 os::stopSignal() == SIGTERM ? "SIGTERM" : "SIGINT");
    return 1;  // runCli then ends the process by the signal
  } catch (const RunReadError& e) {
    std::fprintf(stderr, "formsim: plot: %s\n", terminalSafe(e.what()).c_str());
    return 2;
  } catch (const GnuplotNotFoundError& e) {
    std::fprintf(stderr, "formsim: plot: %s\n", terminalSafe(e.what()).c_str());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "formsim: plot: %s\n", terminalSafe(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formsim: plot: %s\n", terminalSafe(e.what()).c_str());
    return 1;
  }
}

}  // namespace formsim
