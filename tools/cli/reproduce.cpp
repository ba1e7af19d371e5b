#include "cli/reproduce.hpp"

#include <algorithm>
#include <csignal>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/provenance.hpp"
#include "cli/text_file.hpp"
#include "os/printable.hpp"
#include "os/signals.hpp"
#include "sim/atomic_file.hpp"
#include "sim/run.hpp"
#include "sim/run_folder.hpp"
#include "scenario/loader.hpp"
#include "cli/challenge_table.hpp"
#include "cli/data_dir.hpp"
#include "cli/subcommands.hpp"
#include "plot/gnuplot.hpp"
#include "plot/plots.hpp"
#include "scenario/error.hpp"
#include <memory>

namespace formsim {
namespace {

using nlohmann::json;

/// One run of the reproduction: a scenario file of scenarios/.
struct RunEntry {
  std::string file;  ///< e.g. "fig5_6_passage.yaml", relative to the scenario folder
  std::string folder;                   ///< the run's folder under the output directory
  std::vector<std::string> overrides;   ///< --set overrides of this run
  std::optional<std::uint64_t> seed;    ///< --seed of this run
  int code = -1;     ///< formsim run's exit code
  json metrics;
  std::string expectations;  ///< the expect: report
  bool plotted = false;      ///< its plots/ were made
};

/// One claim of the thesis: the runs it needs and how the measurements decide it.
struct Claim {
  std::string figure;
  std::string thesis;  ///< the thesis's claim, in one line
  std::vector<std::string> runs;
  /// Fills `measured` (what decides it) and returns whether it holds.
  std::function<bool(const std::vector<const RunEntry*>&, std::string& measured)> check;
};

std::string num(double v, int digits = 3) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

double get(const json& m, const char* a, const char* b = nullptr) {
  const json& v = b ? m.at(a).at(b) : m.at(a);
  return v.is_null() ? NAN : v.get<double>();
}

/// Expectations of the run's own scenario file held (exit code 0), with the measured values.
bool expectationsHeld(const RunEntry& r) { return r.code == kExitOk; }

std::string formedSummary(const RunEntry& r) {
  return "formation error " + num(get(r.metrics, "formation_error", "final")) + " m at the end (converged at t = " +
         (r.metrics.at("converged_time").is_null() ? std::string("never") : num(get(r.metrics, "converged_time"), 4) + " s") +
         "), shape error " + num(get(r.metrics, "shape_error", "final")) + " m";
}

bool formsAround(const std::vector<const RunEntry*>& r, std::string& measured) {
  const RunEntry& run = *r[0];
  // Final offsets h_i − q_VL as specified: compare with the scenario's offsets.
  measured = formedSummary(run) + "; robot–robot contacts " + std::to_string(run.metrics["collisions"]["robot_robot"].get<int>());
  return expectationsHeld(run) && get(run.metrics, "formation_error", "final") < 0.1;
}

bool edgesWithinOnePercent(const RunEntry& run, std::string& measured) {
  const double e = get(run.metrics, "max_relative_edge_error");
  measured += run.file + ": largest edge error " + num(100 * e, 2) + " % (centroid (" +
              num(run.metrics["placement"]["centroid"][0].get<double>()) + ", " +
              num(run.metrics["placement"]["centroid"][1].get<double>()) + ") m, orientation " +
              num(run.metrics["placement"]["orientation"].get<double>() * 180 / M_PI, 3) + "°); ";
  return expectationsHeld(run) && e <= 0.01;
}

/// Two random starts end at different places and orientations (Fig. 4.2).
bool differentPlacements(const RunEntry& a, const RunEntry& b, std::string& measured) {
  const auto& pa = a.metrics["placement"];
  const auto& pb = b.metrics["placement"];
  const double dx = pa["centroid"][0].get<double>() - pb["centroid"][0].get<double>();
  const double dy = pa["centroid"][1].get<double>() - pb["centroid"][1].get<double>();
  double dtheta = std::remainder(pa["orientation"].get<double>() - pb["orientation"].get<double>(), 2 * M_PI);
  const double shift = std::hypot(dx, dy);
  measured += "the two ends differ by " + num(shift) + " m and " + num(std::abs(dtheta) * 180 / M_PI, 3) + "°";
  // A different place (more than a chassis) and a different orientation (more than 5°).
  return shift > 0.8 && std::abs(dtheta) > 5 * M_PI / 180;
}

std::vector<Claim> thesisClaims() {
  std::vector<Claim> claims;
  claims.push_back({"5.1–5.3", "Six vehicles from arbitrary starts flock into a diamond around the virtual leader (k_VL 0.01, k_IV 0.005, k_f 0.2).",
                    {"fig5_1_diamond.yaml"}, formsAround});
  claims.push_back({"5.4 (a)", "Vehicles from arbitrary starts form a line around the virtual leader.", {"fig5_4a_line.yaml"}, formsAround});
  claims.push_back({"5.4 (b)", "Vehicles from arbitrary starts form a triangle around the virtual leader.", {"fig5_4b_triangle.yaml"}, formsAround});
  claims.push_back({"5.5 (a)", "Without the rotation of the obstacle force the vehicles at the back cannot follow the leader around a sharp corner and hit the obstacle.",
                    {"fig5_5a_corner_no_rotation.yaml", "fig5_5b_corner_rotation.yaml"},
                    [](const std::vector<const RunEntry*>& r, std::string& measured) {
                      const json& a = r[0]->metrics;
                      const double max_a = get(a, "formation_error", "max"), max_b = get(r[1]->metrics, "formation_error", "max");
                      const int hits = a["collisions"]["robot_obstacle"].get<int>();
                      measured = "robot–obstacle contacts " + std::to_string(hits) + "; largest formation error " + num(max_a) +
                                 " m, " + num(max_a / max_b, 2) + "× the rotated run's " + num(max_b) + " m";
                      return expectationsHeld(*r[0]) && (hits > 0 || max_a > 2 * max_b);
                    }});
  claims.push_back({"5.5 (b)", "With the obstacle force rotated toward the leader all vehicles follow around the corner in the same configuration.",
                    {"fig5_5b_corner_rotation.yaml"},
                    [](const std::vector<const RunEntry*>& r, std::string& measured) {
                      const json& m = r[0]->metrics;
                      const int rr = m["collisions"]["robot_robot"].get<int>(), ro = m["collisions"]["robot_obstacle"].get<int>();
                      measured = "contacts: robot–obstacle " + std::to_string(ro) + ", robot–robot " + std::to_string(rr) +
                                 "; largest formation error " + num(get(m, "formation_error", "max")) + " m; " +
                                 formedSummary(*r[0]) + "; closest approach to the wall " +
                                 num(get(m, "min_obstacle_clearance")) + " m";
                      return expectationsHeld(*r[0]) && rr == 0 && ro == 0 && get(m, "formation_error", "final") < 0.1;
                    }});
  claims.push_back({"5.6", "Twelve vehicles in a circle pass between obstacles without collisions; the circle narrows and deforms in the passage and re-forms after it.",
                    {"fig5_6_passage.yaml"},
                    [](const std::vector<const RunEntry*>& r, std::string& measured) {
                      const json& m = r[0]->metrics;
                      const int rr = m["collisions"]["robot_robot"].get<int>(), ro = m["collisions"]["robot_obstacle"].get<int>();
                      measured = "contacts: robot–obstacle " + std::to_string(ro) + ", robot–robot " + std::to_string(rr) +
                                 "; in the passage formation error up to " + num(get(m, "formation_error", "max")) +
                                 " m, shape error up to " + num(get(m, "shape_error", "max")) + " m; at the end " +
                                 num(get(m, "formation_error", "final")) + " m; clearance ≥ " +
                                 num(get(m, "min_obstacle_clearance")) + " m";
                      return expectationsHeld(*r[0]) && rr == 0 && ro == 0 && get(m, "shape_error", "max") > 1.0 &&
                             get(m, "formation_error", "final") < 0.1;
                    }});
  auto two_starts = [](const std::vector<const RunEntry*>& r, std::string& measured) {
    bool ok = edgesWithinOnePercent(*r[0], measured);
    ok = edgesWithinOnePercent(*r[1], measured) && ok;
    return differentPlacements(*r[0], *r[1], measured) && ok;
  };
  claims.push_back({"4.2", "Seven vehicles from two random starts reach the desired distances but end at different places and orientations.",
                    {"fig4_2_graph_a.yaml", "fig4_2_graph_b.yaml"}, two_starts});
  claims.push_back({"5.7", "Seven vehicles from random starts form a V under the formation-graph controller.", {"fig5_7_v.yaml"},
                    [](const std::vector<const RunEntry*>& r, std::string& measured) { return edgesWithinOnePercent(*r[0], measured); }});
  claims.push_back({"5.8", "Vehicles form a square from two different random starts.", {"fig5_8_square_a.yaml", "fig5_8_square_b.yaml"}, two_starts});
  claims.push_back({"5.9", "Five vehicles form a line from two different random starts.", {"fig5_9_line_a.yaml", "fig5_9_line_b.yaml"}, two_starts});
  return claims;
}

std::string stem(const std::string& file) { return file.substr(0, file.rfind('.')); }

/// The report's "beyond the thesis" part: the thesis's open problems, measured.
std::string beyondSection(const std::vector<RunEntry>& runs, std::size_t first, int corner_starts) {
  std::ostringstream md;
  md << "\n## Beyond the thesis\n\n"
     << "The thesis names collisions between non-neighbours as open (ch. 6). With the dynamic neighbourhood\n"
     << "(`controller.avoid_robots`, a short-range repulsion from every robot found through Box2D's broadphase):\n\n"
     << "| Scenario | avoid_robots | robot–robot contacts | final formation error [m] |\n| --- | --- | --- | --- |\n";
  std::size_t i = first;
  for (; i < runs.size() && runs[i].file.rfind("beyond/crossing", 0) == 0; ++i) {
    const RunEntry& r = runs[i];
    md << "| `scenarios/" << r.file << "` | " << (r.folder.find("_avoid_on") != std::string::npos ? "on" : "off") << " | "
       << r.metrics["collisions"]["robot_robot"].get<int>() << " | " << num(get(r.metrics, "formation_error", "final")) << " |\n";
  }
  // Corner of Fig. 5.5 from random starts: success = no contact of any kind and the formation
  // recovered (converged_time not null).
  struct Tally { int runs = 0, success = 0, obstacle = 0, robot = 0, recovered = 0; };
  Tally off, on;
  for (; i < runs.size(); ++i) {
    const RunEntry& r = runs[i];
    Tally& t = r.folder.find("rotation_on") != std::string::npos ? on : off;
    const int ro = r.metrics["collisions"]["robot_obstacle"].get<int>(), rr = r.metrics["collisions"]["robot_robot"].get<int>();
    const bool recovered = !r.metrics["converged_time"].is_null();
    ++t.runs;
    t.obstacle += ro > 0;
    t.robot += rr > 0;
    t.recovered += recovered;
    t.success += ro == 0 && rr == 0 && recovered;
  }
  auto row = [&](const char* name, const Tally& t) {
    md << "| " << name << " | " << t.runs << " | " << t.success << " | " << t.obstacle << " | " << t.robot << " | "
       << t.recovered << " |\n";
  };
  md << "\nThe rotation of the obstacle force, which the thesis asserts on one run (Fig. 5.5), over "
     << corner_starts << " random starts of `scenarios/beyond/corner_random.yaml` (seeds 1.." << corner_starts
     << "): success = no contact of any kind and the formation recovered.\n\n"
     << "| Rotation | Runs | Success | Runs touching the obstacle | Runs with robot–robot contact | Formation recovered |\n"
     << "| --- | --- | --- | --- | --- | --- |\n";
  row("off", off);
  row("on", on);
  md << "\nThe robot–robot contacts happen while the diamond forms from random starts (no repulsion between\n"
     << "non-neighbours in the thesis's law); docs/beyond.md has the same table with the dynamic neighbourhood on.\n";
  return md.str();
}

}  // namespace

int reproduce(const ReproduceOptions& options) {
  // One stop session for every run (and the challenge table): a stop ends the current runs as
  // interrupted and starts no more; the command then ends by the signal (app.cpp).
  const os::StopSignals stop_session;
  // Opened once and locked for the whole reproduction (a second one into it fails at once).
  const os::Dir out = openOutputFolder(options.out_dir, "formsim reproduce");
  const std::vector<Claim> claims = thesisClaims();

  // Every run once, in a fixed order; the results do not depend on which worker ran what.
  std::vector<RunEntry> runs;
  for (const Claim& c : claims) {
    for (const std::string& f : c.runs) {
      if (std::none_of(runs.begin(), runs.end(), [&](const RunEntry& r) { return r.file == f; })) {
        RunEntry r;
        r.file = f;
        r.folder = stem(f);
        runs.push_back(r);
      }
    }
  }
  const std::size_t thesis_runs = runs.size();
  // Beyond the thesis: the dynamic neighbourhood off and on, and the corner of Fig. 5.5 from
  // many random starts with and without the rotation of the obstacle force.
  for (const char* file : {"beyond/crossing_potential.yaml", "beyond/crossing_graph.yaml"}) {
    for (const bool on : {false, true}) {
      RunEntry r;
      r.file = file;
      r.folder = "beyond_" + stem(std::string(file).substr(7)) + (on ? "_avoid_on" : "_avoid_off");
      r.overrides = {std::string("controller.avoid_robots.enabled=") + (on ? "true" : "false")};
      runs.push_back(r);
    }
  }
  for (const bool rotate : {false, true}) {
    for (int seed = 1; seed <= options.corner_starts; ++seed) {
      RunEntry r;
      r.file = "beyond/corner_random.yaml";
      r.folder = std::string("beyond_corner/rotation_") + (rotate ? "on" : "off") + "_seed" + std::to_string(seed);
      r.overrides = {std::string("controller.rotate_obstacle_force=") + (rotate ? "true" : "false")};
      r.seed = static_cast<std::uint64_t>(seed);
      runs.push_back(r);
    }
  }

  std::vector<ScenarioSpec> specs;
  std::vector<std::vector<std::pair<std::string, std::string>>> provenance;
  for (const RunEntry& r : runs) {
    LoadOptions lo;
    lo.overrides = r.overrides;
    lo.seed = r.seed;
    cli::RunInput input;
    input.path = options.scenario_dir + "/" + r.file;
    input.bytes = readScenarioFile(input.path);
    input.set = r.overrides;
    input.seed = r.seed;
    specs.push_back(loadScenarioString(*input.bytes, input.path, lo));
    provenance.push_back(cli::provenanceFiles(specs.back(), input));
  }
  // The folder policy for every run folder before any run starts: a refused one stops the
  // reproduction with nothing written (each run then claims its folder itself).
  if (!options.force && out.exists("REPORT.md"))
    throw RunFolderError(options.out_dir + " holds an earlier reproduction (REPORT.md): use --force to replace it, "
                         "or another output folder");
  for (std::size_t i = 0; i < runs.size(); ++i)
    checkRunFolder(options.out_dir + "/" + runs[i].folder, options.force,
                   {options.scenario_dir + "/" + runs[i].file});
  if (!options.force && options.challenge_seeds > 0) {
    std::error_code ec;
    const std::filesystem::path challenge = std::filesystem::path(options.out_dir) / "challenge";
    if (std::filesystem::is_directory(challenge, ec) && !std::filesystem::is_empty(challenge, ec))
      throw RunFolderError(challenge.string() + " holds an earlier challenge table: use --force to replace it, or "
                           "another output folder");
  }
  if (options.force) {
    // The runs of an earlier, larger reproduction (more corner starts, a challenge table) go
    // too: REPORT.md must not sit beside runs it does not list. The challenge table, when
    // asked for, replaces its own folder.
    std::vector<std::string> keep;
    for (const RunEntry& r : runs) keep.push_back(r.folder);
    if (options.challenge_seeds > 0) keep.push_back("challenge");
    removeStaleRuns(options.out_dir, keep, 3);
  }
  std::atomic<std::size_t> next{0};
  std::mutex print;
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < runs.size();) {
      if (os::stopSignal() != 0) break;  // Ctrl-C or SIGTERM: no more runs
      RunEntry& r = runs[i];
      RunOptions ro;
      ro.out_dir = options.out_dir + "/" + r.folder;
      ro.quiet = true;
      ro.force = options.force;
      ro.inputs = {options.scenario_dir + "/" + r.file};
      ro.files = provenance[i];
      try {
        r.code = runScenario(specs[i], ro);
      } catch (const std::exception& e) {
        // The folder changed since it was checked: this run did not happen.
        std::lock_guard<std::mutex> lock(print);
        std::fprintf(stderr, "formsim: reproduce: %s: %s\n", r.folder.c_str(), terminalSafe(e.what()).c_str());
        r.code = kExitBadInput;
        r.metrics = json::object();
        continue;
      }
      const std::string doc = readTextFile(ro.out_dir + "/metrics.json", kMaxMetricsJsonBytes);
      r.metrics = json::parse(doc);
      checkExpectations(specs[i], doc, r.expectations);
      if (options.plot && i < thesis_runs) r.plotted = options.plot(ro.out_dir);
      if (!options.quiet && i < thesis_runs) {
        std::lock_guard<std::mutex> lock(print);
        std::fprintf(stderr, "formsim: reproduce: %-34s %s\n", r.file.c_str(),
                     r.code == kExitOk ? "expectations hold" : "EXPECTATIONS FAIL");
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, options.jobs); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();

  if (const int sig = os::stopSignal()) {
    // Not a reproduction: no claim is decided, and the report says so and lists what ended.
    std::ostringstream md;
    md << "# formsim reproduces the thesis: interrupted\n\n**Interrupted** by "
       << (sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal")
       << " before every run ended: no claim is decided here. Re-run `formsim reproduce --force --out DIR`.\n\n"
       << "| Run | Status |\n| --- | --- |\n";
    for (const RunEntry& r : runs) {
      const std::string status = r.metrics.is_object() && r.metrics.contains("status") && r.metrics["status"].is_string()
                                     ? r.metrics["status"].get<std::string>()
                                     : std::string("not run");
      md << "| " << r.folder << " | " << status << " |\n";
    }
    out.writeAtomically("REPORT.md", md.str());
    std::fprintf(stderr, "formsim: reproduce: interrupted; %s/REPORT.md lists the runs that ended and decides no claim\n",
                 printable(options.out_dir).c_str());
    return kExitRunFailed;
  }
  std::map<std::string, const RunEntry*> by_file;
  for (std::size_t i = 0; i < thesis_runs; ++i) by_file[runs[i].file] = &runs[i];
  bool all = true, failed_run = false;
  for (const RunEntry& r : runs) failed_run = failed_run || r.code == kExitRunFailed || r.code == kExitBadInput;

  std::ostringstream md;
  md << "# formsim reproduces the thesis\n\n"
     << "Every simulation of the thesis's chapter 5 (and Fig. 4.2), run by `formsim reproduce`. Each row is one\n"
     << "claim of the thesis, the figures from the runs' `metrics.json` that decide it, and whether it holds.\n"
     << "Each run's folder (trajectory.csv, metrics.json, plots/) is beside this file; each scenario file in\n"
     << "`scenarios/` says why each of its values is what it is.\n\n"
     << "| Figure | The thesis says | formsim measured | Holds |\n| --- | --- | --- | --- |\n";
  for (const Claim& c : claims) {
    std::vector<const RunEntry*> rs;
    for (const std::string& f : c.runs) rs.push_back(by_file.at(f));
    std::string measured;
    bool holds = false;
    try {
      holds = c.check(rs, measured);
    } catch (const std::exception& e) {
      measured = std::string("could not be measured: ") + e.what();
    }
    all = all && holds;
    md << "| " << c.figure << " | " << c.thesis << " | " << measured << " | " << (holds ? "yes" : "**no**") << " |\n";
  }
  md << "\n## The runs\n\n| Run | Scenario | Plots | Steps | Sim time [s] | Wall time [s] | Its `expect:` checks |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  for (std::size_t i = 0; i < thesis_runs; ++i) {
    const RunEntry& r = runs[i];
    std::string checks = r.expectations;
    std::replace(checks.begin(), checks.end(), '\n', ';');
    const std::string plots = r.plotted ? "[paths](" + r.folder + "/plots/trajectory.png), [offsets](" + r.folder +
                                              "/plots/offsets.png), [errors](" + r.folder + "/plots/series.png)"
                                        : "–";
    md << "| [" << r.folder << "](" << r.folder << "/) | `scenarios/" << r.file << "` | " << plots << " | " << r.metrics.value("steps", 0)
       << " | " << num(r.metrics.value("sim_seconds", 0.0), 4) << " | " << num(r.metrics.value("wall_seconds", 0.0), 3) << " | "
       << checks << " |\n";
  }
  md << beyondSection(runs, thesis_runs, options.corner_starts);
  if (options.challenge_seeds > 0) {
    // The challenge suite (issue 14; docs/safety.md has the same table and says how to read it).
    ChallengeOptions co;
    co.scenario_dir = options.scenario_dir + "/challenge";
    co.out_dir = options.out_dir + "/challenge";
    co.seeds = options.challenge_seeds;
    co.jobs = options.jobs;
    co.quiet = options.quiet;
    co.force = options.force;  // its folders were checked with the rest before the first run
    md << "\n### The challenge suite\n\nEvery `scenarios/challenge/` file (`formsim challenge` alone makes the same "
          "table), in four configurations: the thesis's law alone, with the escape layer, with the safety layer, with "
          "safety and the escape layer (docs/safety.md).\n\n"
       << challengeTable(co);
  }
  md << "\nRe-run with `formsim reproduce --out DIR`; each run alone with `formsim run scenarios/FILE --out DIR`.\n";
  out.writeAtomically("REPORT.md", md.str());
  if (!options.quiet) std::fprintf(stderr, "formsim: reproduce: %s; report in %s/REPORT.md\n", all ? "every claim holds" : "SOME CLAIMS DO NOT HOLD", options.out_dir.c_str());
  if (failed_run) return kExitRunFailed;
  return all ? kExitOk : kExitExpectationFailed;
}

}  // namespace formsim

// ---- the subcommand -----------------------------------------------------------------------
namespace formsim::cli {

Subcommand addReproduceCommand(CLI::App& app) {
  auto repro = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand("reproduce", "run every thesis scenario, check each claim, write DIR/REPORT.md");
  cmd->add_option("--out", repro->out_dir, "output directory (created if missing)")->required();
  cmd->add_option("--scenarios", repro->scenario_dir,
                  "folder of the fig*.yaml and beyond/ scenario files (default: the installed share/formsim/scenarios "
                  "beside this program, or the source tree's scenarios/ in the build tree)");
  cmd->add_option("--jobs", repro->jobs, "runs at once (1..64)")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_flag("--quiet", repro->quiet, "no progress on stderr");
  cmd->add_flag("--force", repro->force, "replace an earlier reproduction in --out (REPORT.md and the runs' files only)");
  cmd->add_option("--corner-starts", repro->corner_starts, "random starts of the Fig. 5.5 corner, with and without rotation (1..10000)")
      ->check(CLI::Range(1, 10000))->capture_default_str();
  cmd->add_option("--challenge-seeds", repro->challenge_seeds,
                  "seeds of each scenarios/challenge/ file in each of its four configurations (0..10000; 0: no challenge table)")
      ->check(CLI::Range(0, 10000))->capture_default_str();
  return {cmd, [repro] {
            if (repro->scenario_dir.empty()) {
              std::string looked_in;
              repro->scenario_dir = findScenarioDir(looked_in);
              if (repro->scenario_dir.empty()) {
                std::fprintf(stderr, "formsim: reproduce: cannot find the thesis scenarios (looked in %s); give --scenarios DIR\n",
                             looked_in.c_str());
                return static_cast<int>(kExitBadInput);
              }
            }
            // Each thesis run's plots beside its outputs, when gnuplot is there (else the report says so).
            if (!findGnuplot(PlotOptions{}.gnuplot).empty()) {
              repro->plot = [](const std::string& run_dir) {
                PlotOptions po;
                po.quiet = true;
                return plotRun(run_dir, po) == 0;
              };
            } else if (!repro->quiet) {
              std::fprintf(stderr, "formsim: reproduce: gnuplot (Debian package gnuplot-nox) not found: no plots\n");
            }
            try {
              return formsim::reproduce(*repro);
            } catch (const ScenarioError&) {
              throw;
            } catch (const std::exception& e) {
              std::fprintf(stderr, "formsim: %s\n", terminalSafe(e.what()).c_str());
              return static_cast<int>(kExitBadInput);
            }
          },
          "formsim reproduce --out out/reproduce --jobs 2"};
}

}  // namespace formsim::cli
