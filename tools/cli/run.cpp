// `formsim run SCENARIO --out DIR [...]`: one scenario with its outputs (sim/run.hpp), and
// its plots at the end when asked.
#include <cstdio>
#include <memory>
#include <regex>

#include "cli/provenance.hpp"
#include "cli/subcommands.hpp"
#include "os/printable.hpp"
#include "plot/gnuplot.hpp"
#include "plot/plots.hpp"
#include "sim/preflight.hpp"
#include "sim/run.hpp"
#include "view/view.hpp"

namespace formsim::cli {

namespace {

std::string exactNumber(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

/// Everything about the machine that would make this run fail, checked before the output
/// folder is touched (the scenario's own facts were checked by the loader): the programs
/// and paths of sim/preflight.hpp, and gnuplot with the plots/ folder for --plots.
void preflight(const ScenarioSpec& spec, const std::string& out_dir) {
  if (spec.output.plots && findGnuplot(PlotOptions{}.gnuplot).empty())
    throw std::runtime_error("--plots / output.plots needs the gnuplot program (Debian package gnuplot-nox); nothing was run");
  checkRunEnvironment(spec, out_dir);
  if (spec.output.plots) checkOutputSubfolder(out_dir, "plots");
}

}  // namespace

int runCommand(const RunArgs& a) {
  // Command-line output flags are overrides too, applied after --set, so they pass the
  // same validation as the file.
  ScenarioArgs args = a.scenario;
  if (a.frames) args.overrides.push_back("output.frames=true");
  if (a.video) args.overrides.push_back("output.video=true");
  if (a.follow) args.overrides.push_back("output.follow=true");
  if (a.rays) args.overrides.push_back("output.rays=true");
  if (a.plots) args.overrides.push_back("output.plots=true");
  if (!a.gl.empty()) args.overrides.push_back("output.gl=" + a.gl);
  if (a.threads) args.overrides.push_back("sim.threads=" + std::to_string(*a.threads));
  // The exact double ("%.17g" reads back to the same value), not std::to_string's 6 decimals.
  if (a.fps) args.overrides.push_back("output.fps=" + exactNumber(*a.fps));
  if (a.speedup) args.overrides.push_back("output.speedup=" + exactNumber(*a.speedup));
  if (!a.size.empty()) {
    static const std::regex kSize("([0-9]{1,5})x([0-9]{1,5})");
    std::smatch m;
    if (!std::regex_match(a.size, m, kSize)) {
      std::fprintf(stderr, "formsim: --size: expected WIDTHxHEIGHT in pixels (e.g. 1280x720), found '%s'\n",
                   printable(a.size).c_str());
      return kExitBadInput;
    }
    args.overrides.push_back("output.size=[" + m[1].str() + ", " + m[2].str() + "]");
  }
  RunInput input;
  input.path = a.scenario.path;
  input.set = a.scenario.overrides;
  input.flag_overrides.assign(args.overrides.begin() + static_cast<std::ptrdiff_t>(a.scenario.overrides.size()),
                              args.overrides.end());
  std::string text;
  const ScenarioSpec spec = load(args, text);
  input.bytes = text;
  if (a.scenario.seed) input.seed = spec.seed;
  printWarnings(spec);
  RunOptions options;
  options.out_dir = a.out_dir;
  options.quiet = a.quiet;
  options.force = a.force;
  options.inputs = {a.scenario.path};
  options.files = provenanceFiles(spec, input);
  try {
    preflight(spec, a.out_dir);
  } catch (const std::exception& e) {
    // Missing program, unusable output folder: nothing was simulated or written.
    std::fprintf(stderr, "formsim: %s\n", terminalSafe(e.what()).c_str());
    return kExitBadInput;
  }
  try {
    const int code = runScenario(spec, options);
    if (spec.output.plots && (code == kExitOk || code == kExitExpectationFailed)) {
      PlotOptions po;
      po.quiet = a.quiet;
      const int plot_code = plotRun(a.out_dir, po);
      if (plot_code != 0) return kExitRunFailed;
    }
    if (a.view && (code == kExitOk || code == kExitExpectationFailed)) {
      view::ViewOptions vo;
      vo.quiet = a.quiet;
      if (view::viewRun(a.out_dir, vo) != 0) return kExitRunFailed;
    }
    return code;
  } catch (const std::exception& e) {
    // Unusable output directory, a folder holding another run, missing ffmpeg: nothing was
    // simulated.
    std::fprintf(stderr, "formsim: %s\n", terminalSafe(e.what()).c_str());
    return kExitBadInput;
  }
}

Subcommand addRunCommand(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "simulate a scenario and write trajectory.csv, leader.csv, series.csv, metrics.json");
  addScenarioArgs(*run, a->scenario);
  run->add_option("--out", a->out_dir, "output directory (created if missing)")->required();
  run->add_flag("--quiet", a->quiet, "no progress or summary on stderr");
  run->add_flag("--force", a->force,
                "replace the run already in the --out folder (its files only: frames/, plots/, CSVs, ...); "
                "without it such a folder is refused");
  run->add_flag("--frames", a->frames, "write DIR/frames/frame_NNNNNN.png (same as --set output.frames=true)");
  run->add_flag("--video", a->video, "write DIR/video.mp4 through ffmpeg (H.264, yuv420p)");
  run->add_flag("--follow", a->follow, "camera follows the leader instead of fitting the scenario");
  run->add_flag("--rays", a->rays, "draw the sensor rays");
  run->add_option("--fps", a->fps, "frames per second of video time (0 < fps <= 240)");
  run->add_option("--speedup", a->speedup, "simulated seconds per video second (> 0)");
  run->add_option("--size", a->size, "frame size WIDTHxHEIGHT in pixels, even numbers, e.g. 1280x720");
  run->add_flag("--plots", a->plots, "make DIR/plots/*.png at the end (gnuplot), as formsim plot DIR");
  run->add_flag("--view", a->view, "write DIR/view.html at the end, as formsim view DIR (a replay page for a browser)");
  run->add_option("--gl", a->gl, "OpenGL back end of frames and video: osmesa (default) or egl (same as --set output.gl=...)")
      ->check(CLI::IsMember({"osmesa", "egl"}));
  run->add_option("--threads", a->threads, "threads for sensing, control and metrics (1..64; outputs do not depend on it)")
      ->check(CLI::Range(1, 64));
  return {run, [a] { return runCommand(*a); }, "formsim run scenarios/fig5_1_diamond.yaml --out out/diamond --plots"};
}

}  // namespace formsim::cli
