// formsim: the command line. Subcommands:
//   run SCENARIO --out DIR   simulate a scenario file and write its outputs
//   validate SCENARIO        check a scenario file only (exit 0 valid, 2 invalid)
// Exit codes: 0 success, 1 failure while running, 2 bad input, 3 an `expect:` check failed.

#include <cstdio>
#include <exception>
#include <regex>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tools/bench_command.hpp"
#include "tools/plot_command.hpp"
#include "tools/plot_gnuplot.hpp"
#include "tools/reproduce_command.hpp"
#include "tools/run_command.hpp"
#include "tools/scenario_loader.hpp"
#include "tools/sweep_command.hpp"

namespace {

using formsim::kExitBadInput;

struct ScenarioArgs {
  std::string path;
  std::vector<std::string> overrides;
  std::optional<long long> seed;
};

void addScenarioArgs(CLI::App& cmd, ScenarioArgs& args) {
  cmd.add_option("scenario", args.path, "scenario file (YAML, see docs/scenario-format.md)")->required();
  cmd.add_option("--set", args.overrides, "override a scenario key: KEY=VALUE (dotted path, YAML value); repeatable")
      ->type_name("KEY=VALUE");
  cmd.add_option("--seed", args.seed, "replace the scenario's seed (integer >= 0)")->check(CLI::NonNegativeNumber);
}

formsim::ScenarioSpec load(const ScenarioArgs& args) {
  formsim::LoadOptions options;
  options.overrides = args.overrides;
  if (args.seed) options.seed = static_cast<std::uint64_t>(*args.seed);
  return formsim::loadScenarioFile(args.path, options);
}

void printWarnings(const formsim::ScenarioSpec& spec) {
  for (const std::string& w : spec.warnings) std::fprintf(stderr, "formsim: warning: %s: %s\n", spec.source.c_str(), w.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"formsim: formation control of differential-drive robot swarms (Box2D)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "formsim 0.1.0");

  ScenarioArgs run_args;
  std::string out_dir;
  bool quiet = false, frames = false, video = false, follow = false, rays = false;
  std::optional<double> fps, speedup;
  std::string size;
  CLI::App* run = app.add_subcommand("run", "simulate a scenario and write trajectory.csv, leader.csv, series.csv, metrics.json");
  addScenarioArgs(*run, run_args);
  run->add_option("--out", out_dir, "output directory (created if missing)")->required();
  run->add_flag("--quiet", quiet, "no progress or summary on stderr");
  run->add_flag("--frames", frames, "write DIR/frames/frame_NNNNNN.png (same as --set output.frames=true)");
  run->add_flag("--video", video, "write DIR/video.mp4 through ffmpeg (H.264, yuv420p)");
  run->add_flag("--follow", follow, "camera follows the leader instead of fitting the scenario");
  run->add_flag("--rays", rays, "draw the sensor rays");
  run->add_option("--fps", fps, "frames per second of video time (0 < fps <= 240)");
  run->add_option("--speedup", speedup, "simulated seconds per video second (> 0)");
  run->add_option("--size", size, "frame size WIDTHxHEIGHT in pixels, even numbers, e.g. 1280x720");
  bool plots = false;
  run->add_flag("--plots", plots, "make DIR/plots/*.png at the end (gnuplot), as formsim plot DIR");
  std::optional<int> threads;
  run->add_option("--threads", threads, "threads for sensing, control and metrics (1..64; outputs do not depend on it)")
      ->check(CLI::Range(1, 64));

  std::string plot_dir;
  formsim::PlotOptions plot_options;
  CLI::App* plot = app.add_subcommand("plot", "make the plots of a finished run: DIR/plots/{trajectory,offsets,series}.png");
  plot->add_option("dir", plot_dir, "a run's output directory")->required();
  plot->add_option("--width", plot_options.width, "plot width in pixels")->capture_default_str();
  plot->add_option("--height", plot_options.height, "plot height in pixels")->capture_default_str();

  ScenarioArgs validate_args;
  CLI::App* validate = app.add_subcommand("validate", "check a scenario file; print what is wrong");
  addScenarioArgs(*validate, validate_args);

  formsim::ReproduceOptions repro;
  repro.scenario_dir = FORMSIM_SCENARIO_DIR;
  CLI::App* reproduce = app.add_subcommand("reproduce", "run every thesis scenario, check each claim, write DIR/REPORT.md");
  reproduce->add_option("--out", repro.out_dir, "output directory (created if missing)")->required();
  reproduce->add_option("--scenarios", repro.scenario_dir, "folder of the fig*.yaml scenario files")->capture_default_str();
  reproduce->add_option("--jobs", repro.jobs, "runs at once (1..64)")->check(CLI::Range(1, 64))->capture_default_str();
  reproduce->add_flag("--quiet", repro.quiet, "no progress on stderr");
  reproduce->add_option("--corner-starts", repro.corner_starts, "random starts of the Fig. 5.5 corner, with and without rotation (1..10000)")
      ->check(CLI::Range(1, 10000))->capture_default_str();

  // ---- sweep (owner: beyond, issue 8) ----
  formsim::SweepOptions sweep_opts;
  std::vector<std::string> sweep_vary;
  std::string sweep_collect;
  CLI::App* sweep = app.add_subcommand("sweep", "run a scenario over seeds and parameter values; write DIR/summary.csv");
  sweep->add_option("scenario", sweep_opts.scenario, "scenario file (not with --collect)");
  sweep->add_option("--seeds", sweep_opts.seeds, "seeds 1..N for every combination")->check(CLI::Range(1, 1000000))->capture_default_str();
  sweep->add_option("--vary", sweep_vary, "KEY=A:B:STEPS (STEPS numbers from A to B) or KEY=V1,V2,...; repeatable")->type_name("KEY=VALUES");
  sweep->add_option("--jobs", sweep_opts.jobs, "worker processes at once (1..256)")->check(CLI::Range(1, 256))->capture_default_str();
  sweep->add_option("--out", sweep_opts.out_dir, "output directory: DIR/runs/*, DIR/summary.csv");
  sweep->add_option("--emit-jobs", sweep_opts.emit_jobs, "write one formsim run command line per run to FILE; run nothing");
  sweep->add_option("--program", sweep_opts.emit_program, "with --emit-jobs: the formsim command in the lines (default: this binary's path)");
  sweep->add_option("--collect", sweep_collect, "rebuild DIR/summary.csv from the finished runs of a sweep folder");
  sweep->add_flag("--quiet", sweep_opts.quiet, "no progress on stderr");
  // ---- end of sweep ----

  // ---- bench (owner: performance, issue 6) ----
  formsim::BenchOptions bench_opts;
  CLI::App* bench = app.add_subcommand("bench", "time the full pipeline against the bare Box2D floor (docs/performance.md)");
  bench->add_option("--robots", bench_opts.robots, "robot counts, comma-separated (1..100000)")->delimiter(',')->capture_default_str();
  bench->add_option("--threads", bench_opts.threads, "thread counts, comma-separated (1..64)")->delimiter(',')->capture_default_str();
  bench->add_option("--steps", bench_opts.steps, "timed steps per repeat")->check(CLI::PositiveNumber)->capture_default_str();
  bench->add_option("--warmup", bench_opts.warmup, "untimed steps before timing")->check(CLI::NonNegativeNumber)->capture_default_str();
  bench->add_option("--repeats", bench_opts.repeats, "repeats per configuration (median reported)")->check(CLI::PositiveNumber)->capture_default_str();
  bench->add_option("--render-frames", bench_opts.render_frames, "frames of the render benchmark")->check(CLI::PositiveNumber)->capture_default_str();
  bench->add_option("--json", bench_opts.json_path, "also write the results to FILE as JSON");
  bool bench_no_render = false, bench_no_memory = false;
  bench->add_flag("--no-render", bench_no_render, "skip the render benchmark");
  bench->add_flag("--no-memory", bench_no_memory, "skip the peak-memory child processes");
  // ---- end of bench ----

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }

  try {
    if (*bench) {  // bench (owner: performance)
      bench_opts.render = !bench_no_render;
      bench_opts.memory = !bench_no_memory;
      try {
        return formsim::runBench(bench_opts);
      } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "formsim: %s\n", e.what());
        return kExitBadInput;
      }
    }
    if (*sweep) {
      if (!sweep_collect.empty()) {
        if (!sweep_opts.scenario.empty() || !sweep_opts.out_dir.empty() || !sweep_opts.emit_jobs.empty()) {
          std::fprintf(stderr, "formsim sweep: --collect DIR takes no scenario, --out or --emit-jobs\n");
          return kExitBadInput;
        }
        return formsim::collectSweep(sweep_collect, sweep_opts.quiet);
      }
      if (sweep_opts.scenario.empty() || sweep_opts.out_dir.empty()) {
        std::fprintf(stderr, "formsim sweep: SCENARIO and --out DIR are required (or --collect DIR)\n");
        return kExitBadInput;
      }
      for (const std::string& v : sweep_vary) {
        try {
          sweep_opts.axes.push_back(formsim::parseVary(v));
        } catch (const formsim::SweepSyntaxError& e) {
          std::fprintf(stderr, "formsim sweep: %s\n", e.what());
          return kExitBadInput;
        }
      }
      sweep_opts.validate = [&](const std::vector<std::string>& overrides) -> std::string {
        try {
          load(ScenarioArgs{sweep_opts.scenario, overrides, 1});
          return {};
        } catch (const formsim::ScenarioError& e) {
          return e.what();
        }
      };
      return formsim::runSweep(sweep_opts);
    }
    if (*plot) return formsim::plotRun(plot_dir, plot_options);
    if (*reproduce) {
      // Each thesis run's plots beside its outputs, when gnuplot is there (else the report says so).
      if (!formsim::findGnuplot(formsim::PlotOptions{}.gnuplot).empty()) {
        repro.plot = [](const std::string& run_dir) {
          formsim::PlotOptions po;
          po.quiet = true;
          return formsim::plotRun(run_dir, po) == 0;
        };
      } else if (!repro.quiet) {
        std::fprintf(stderr, "formsim reproduce: gnuplot (Debian package gnuplot-nox) not found: no plots\n");
      }
      try {
        return formsim::reproduce(repro);
      } catch (const formsim::ScenarioError&) {
        throw;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "formsim: %s\n", e.what());
        return kExitBadInput;
      }
    }
    if (*validate) {
      const formsim::ScenarioSpec spec = load(validate_args);
      printWarnings(spec);
      std::printf("%s: valid (%d robots, %s controller, %.6g s)\n", spec.source.c_str(), spec.count,
                  spec.controller.type == formsim::ControllerType::Potential ? "potential" : "graph",
                  spec.sim.duration);
      return 0;
    }
    // Command-line output flags are overrides too, applied after --set, so they pass the
    // same validation as the file.
    ScenarioArgs args = run_args;
    if (frames) args.overrides.push_back("output.frames=true");
    if (video) args.overrides.push_back("output.video=true");
    if (follow) args.overrides.push_back("output.follow=true");
    if (rays) args.overrides.push_back("output.rays=true");
    if (plots) args.overrides.push_back("output.plots=true");
    if (threads) args.overrides.push_back("sim.threads=" + std::to_string(*threads));
    if (fps) args.overrides.push_back("output.fps=" + std::to_string(*fps));
    if (speedup) args.overrides.push_back("output.speedup=" + std::to_string(*speedup));
    if (!size.empty()) {
      static const std::regex kSize("([0-9]{1,5})x([0-9]{1,5})");
      std::smatch m;
      if (!std::regex_match(size, m, kSize)) {
        std::fprintf(stderr, "formsim: --size: expected WIDTHxHEIGHT in pixels (e.g. 1280x720), found '%s'\n", size.c_str());
        return kExitBadInput;
      }
      args.overrides.push_back("output.size=[" + m[1].str() + ", " + m[2].str() + "]");
    }
    const formsim::ScenarioSpec spec = load(args);
    printWarnings(spec);
    formsim::RunOptions options;
    options.out_dir = out_dir;
    options.quiet = quiet;
    try {
      // --plots needs gnuplot: say so before the run, not after it.
      if (spec.output.plots && formsim::findGnuplot(formsim::PlotOptions{}.gnuplot).empty()) {
        std::fprintf(stderr, "formsim: --plots / output.plots needs the gnuplot program (Debian package gnuplot-nox); nothing was run\n");
        return kExitBadInput;
      }
      const int code = formsim::runScenario(spec, options);
      if (spec.output.plots && (code == formsim::kExitOk || code == formsim::kExitExpectationFailed)) {
        formsim::PlotOptions po;
        po.quiet = quiet;
        const int plot_code = formsim::plotRun(out_dir, po);
        if (plot_code != 0) return formsim::kExitRunFailed;
      }
      return code;
    } catch (const std::exception& e) {
      // Unusable output directory, missing ffmpeg: nothing was simulated.
      std::fprintf(stderr, "formsim: %s\n", e.what());
      return kExitBadInput;
    }
  } catch (const formsim::ScenarioError& e) {
    std::fprintf(stderr, "formsim: %s\n", e.what());
    return kExitBadInput;
  }
}
