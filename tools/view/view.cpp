#include "view/view.hpp"

#include <csignal>
#include <cstdio>
#include <exception>
#include <new>

#include "os/dir.hpp"
#include "os/printable.hpp"
#include "os/signals.hpp"
#include "plot/error.hpp"
#include "view/page_writer.hpp"

namespace formsim::view {

ViewResult writeView(const std::string& run_dir, const ViewOptions& options) {
  // SIGINT and SIGTERM stop the reading (the CSV readers throw ReadStopped); view.html is
  // then not replaced, and the command ends by the signal. The command's session when a
  // command runs this.
  const os::StopSignals stop_signals;
  os::Dir dir;
  try {
    dir = os::Dir::open(run_dir, /*create=*/false);
    dir.lock("formsim run, plot or view");
  } catch (const os::FileError& e) {
    throw RunReadError(e.what());
  }
  const ViewData data = readViewData(run_dir, options.limits);
  const std::string page = pageHtml(data);
  if (os::stopSignal() != 0) throw ReadStopped(run_dir + ": stopped before view.html was written");
  dir.writeAtomically("view.html", page);
  ViewResult r;
  r.path = dir.pathOf("view.html");
  r.bytes = page.size();
  r.recorded_steps = data.recorded_steps;
  r.kept_steps = data.times.size();
  r.sensed = data.sensed.recorded;
  r.rays = data.rays.recorded;
  r.sensed_omitted = data.sensed.omitted;
  r.rays_omitted = data.rays.omitted;
  return r;
}

int viewRun(const std::string& run_dir, const ViewOptions& options) {
  try {
    const ViewResult r = writeView(run_dir, options);
    if (!options.quiet) {
      std::fprintf(stderr, "formsim: wrote %s (%.1f MB; %lld of %lld recorded time steps%s%s)\n", r.path.c_str(),
                   static_cast<double>(r.bytes) / 1e6, static_cast<long long>(r.kept_steps),
                   static_cast<long long>(r.recorded_steps), r.sensed ? "" : "; no sensed points recorded",
                   r.rays ? "" : "; no rays recorded");
      for (const auto& [omitted, file] : {std::pair{r.sensed_omitted, "sensed.csv"}, std::pair{r.rays_omitted, "rays.csv"}})
        if (omitted)
          std::fprintf(stderr,
                       "formsim: view: note: the points of %s are left out of the page: one recorded time step alone "
                       "has more than its limit of %zu points\n",
                       file, options.limits.max_points);
    }
    return 0;
  } catch (const ReadStopped&) {
    std::fprintf(stderr, "formsim: view: interrupted by %s; view.html was not written\n",
                 os::stopSignal() == SIGTERM ? "SIGTERM" : "SIGINT");
    return 1;  // runCli then ends the process by the signal
  } catch (const RunReadError& e) {
    std::fprintf(stderr, "formsim: view: %s\n", terminalSafe(e.what()).c_str());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "formsim: view: %s\n", terminalSafe(e.what()).c_str());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "formsim: view: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formsim: view: %s\n", terminalSafe(e.what()).c_str());
    return 1;
  }
}

const char* layersHelp() {
  return "Layers: trails, neighbour links, places (q_VL + o_i) and contact marks come from every run folder;\n"
         "sensed points and rays only from a run with output.sensing: true (sensed.csv, rays.csv):\n"
         "the page says when a layer was not recorded.\n";
}

}  // namespace formsim::view
