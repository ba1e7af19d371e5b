#include "sim/run.hpp"

#include <unistd.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/stop_request.hpp"
#include "os/dir.hpp"
#include "os/printable.hpp"
#include "os/signals.hpp"
#include "sim/atomic_file.hpp"
#include "sim/csv_writer.hpp"
#include "sim/live_frames.hpp"
#include "sim/preflight.hpp"
#include "sim/run_folder.hpp"
#include "sim/run_metrics.hpp"
#include "sim/run_spec_json.hpp"
#include "sim/places_csv.hpp"
#include "sim/sensing_csv.hpp"
#include "sim/simulation.hpp"
#include "sim/trajectory_csv.hpp"

namespace formsim {
namespace {

std::atomic<int> g_interrupted_by{0};  // interruptingSignal()
/// A speed no robot of this simulator reaches unless the physics has blown up [m/s].
constexpr double kRunawaySpeed = 1000.0;

/// Returns an empty string when robot i's snapshot is sane, else what is wrong.
std::string checkRobot(const RobotSnapshot& r, int i, double t) {
  auto bad = [&](const char* what, double value) {
    std::ostringstream m;
    m << "robot " << i << " at t = " << t << " s: " << what << " = " << value;
    return m.str();
  };
  const UnicycleState& s = r.state;
  if (!std::isfinite(s.p_WA.x()) || !std::isfinite(s.p_WA.y())) return bad("position", s.p_WA.x() + s.p_WA.y());
  if (!std::isfinite(s.theta)) return bad("heading", s.theta);
  if (!std::isfinite(s.v)) return bad("speed", s.v);
  if (!std::isfinite(s.omega)) return bad("turn rate", s.omega);
  if (!std::isfinite(r.input.force)) return bad("force", r.input.force);
  if (!std::isfinite(r.input.torque)) return bad("torque", r.input.torque);
  if (std::abs(s.v) > kRunawaySpeed) return bad("speed (physics diverged; past 1000 m/s)", s.v);
  return {};
}

class Progress {
 public:
  Progress(bool quiet, std::int64_t total) : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0), total_(total) {}
  void update(std::int64_t step, double t, double elapsed) {
    if (quiet_ || total_ == 0) return;
    const int percent = static_cast<int>(100 * step / total_);
    if (tty_) {
      if (elapsed - last_ < 0.1 && step != total_) return;
      last_ = elapsed;
      const int width = 30;
      const int filled = width * percent / 100;
      std::fprintf(stderr, "\r[%.*s%*s] %3d%%  t = %8.2f s  %9.0f steps/s", filled,
                   "##############################", width - filled, "", percent, t,
                   elapsed > 0 ? static_cast<double>(step) / elapsed : 0.0);
      if (step == total_) std::fputc('\n', stderr);
    } else if (percent >= next_percent_) {
      std::fprintf(stderr, "formsim: %3d%%  t = %.2f s  %.0f steps/s\n", percent, t,
                   elapsed > 0 ? static_cast<double>(step) / elapsed : 0.0);
      next_percent_ = percent + 10;
    }
    // A reader that went away (`formsim run ... 2>&1 | head -1`: EPIPE, SIGPIPE is ignored)
    // ends the progress output, not the run.
    if (std::fflush(stderr) != 0 || std::ferror(stderr)) quiet_ = true;
  }

 private:
  bool quiet_, tty_;
  std::int64_t total_;
  double last_ = -1;
  int next_percent_ = 0;
};

const nlohmann::json* lookup(const nlohmann::json& doc, const std::string& dotted) {
  const nlohmann::json* node = &doc;
  std::size_t start = 0;
  while (start <= dotted.size()) {
    const std::size_t dot = dotted.find('.', start);
    const std::string part = dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (node->is_object()) {
      auto it = node->find(part);
      if (it == node->end()) return nullptr;
      node = &*it;
    } else if (node->is_array() && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos) {
      std::size_t index = 0;
      const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), index);
      if (error != std::errc() || index >= node->size()) return nullptr;
      node = &(*node)[index];
    } else {
      return nullptr;
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return node;
}

bool stopSignalled() { return os::stopSignal() != 0; }

/// Core's stop query (core/stop_request.hpp) while a run builds its Simulation: installed by
/// the first of the runs building at once (threads of a challenge), removed by the last, so
/// that nothing outside a run (a Python Simulation after an interrupted run, whose stop
/// request is never cleared) is stopped by a stale request.
class RunStopQuery {
 public:
  RunStopQuery() {
    const std::lock_guard<std::mutex> lock(mutex());
    if (users()++ == 0) setStopQuery(&stopSignalled);
  }
  ~RunStopQuery() {
    const std::lock_guard<std::mutex> lock(mutex());
    if (--users() == 0) setStopQuery(nullptr);
  }
  RunStopQuery(const RunStopQuery&) = delete;
  RunStopQuery& operator=(const RunStopQuery&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static int& users() {
    static int n = 0;
    return n;
  }
};

/// What metrics.json says while the run is under way, or when it failed before the first step.
constexpr const char* kRunningMessage =
    "the run has started and not ended; if no formsim process is writing this folder, it was killed";

std::string unfinishedJson(const ScenarioSpec& spec, const std::string& status, const std::string& message) {
  nlohmann::json j;
  j["format"] = "formsim-metrics-1";  // the same format key as the final document (run_metrics.cpp)
  j["scenario"] = spec.name;
  j["status"] = status;
  j["complete"] = false;
  j["message"] = message;
  return j.dump(2) + "\n";
}

}  // namespace

int interruptingSignal() { return g_interrupted_by.load(); }

bool checkExpectations(const ScenarioSpec& spec, const std::string& metrics_json, std::string& report) {
  const nlohmann::json doc = nlohmann::json::parse(metrics_json);
  bool all = true;
  std::ostringstream out;
  for (const Expectation& e : spec.expect) {
    const nlohmann::json* value = lookup(doc, e.metric);
    std::ostringstream want;
    if (e.equals) want << "= " << *e.equals;
    if (e.min) want << (want.tellp() > 0 ? ", " : "") << ">= " << *e.min;
    if (e.max) want << (want.tellp() > 0 ? ", " : "") << "<= " << *e.max;
    bool ok = false;
    std::string found = "missing";
    if (value && (value->is_number() || value->is_boolean())) {
      // A boolean (complete, reformed) compares as 1 or 0.
      const double v = value->is_boolean() ? (value->get<bool>() ? 1.0 : 0.0) : value->get<double>();
      found = value->dump();
      ok = (!e.equals || v == *e.equals) && (!e.min || v >= *e.min) && (!e.max || v <= *e.max);
    } else if (value) {
      found = value->dump();
    }
    out << (ok ? "  pass  " : "  FAIL  ") << e.metric << " " << want.str() << "  (measured " << found << ")";
    if (!ok && !e.where.empty()) out << "  [" << e.where << "]";
    out << "\n";
    all = all && ok;
  }
  report = out.str();
  return all;
}

int runScenario(const ScenarioSpec& spec, const RunOptions& options) {
  // Everything that can fail for reasons outside the physics fails here, before the output
  // folder is touched: a refused run leaves the disk as it was (tools/sim/preflight.hpp).
  checkRunEnvironment(spec, options.out_dir);
  // The folder is opened once and locked for the whole run (a second run into it fails here,
  // touching nothing); every file is made relative to it, never through a planted link
  // (tools/os/dir.hpp).
  const os::Dir out = openOutputFolder(options.out_dir);
  const std::string dir = options.out_dir;
  // One run per folder: another run's files are refused, or with --force removed first (all of
  // them: stale frames never survive beside new CSVs); the inputs are never among them.
  claimRunFolder(out, options.force, options.inputs);
  // From here on the folder says what it holds: "running" until metrics.json is replaced at
  // the end, so a folder whose process was killed says it is incomplete (docs/outputs.md).
  out.writeAtomically("metrics.json", unfinishedJson(spec, "running", kRunningMessage));
  std::unique_ptr<LiveFrameRecorder> frames;
  std::unique_ptr<CsvWriter> trajectory, leader, series, sensed, rays, places;
  try {
    out.writeAtomically("scenario.json", runSpecJson(spec).dump(2) + "\n");
    for (const auto& [name, content] : options.files) out.writeAtomically(name, content);
    if (spec.output.frames || spec.output.video) frames = std::make_unique<LiveFrameRecorder>(spec, out);
    trajectory = std::make_unique<CsvWriter>(out, "trajectory.csv", trajectoryColumns());
    leader = std::make_unique<CsvWriter>(out, "leader.csv", std::vector<std::string>{"t", "x", "y", "vx", "vy"});
    series = std::make_unique<CsvWriter>(
        out, "series.csv",
        std::vector<std::string>{"t", "formation_error", "shape_error", "min_robot_distance", "min_obstacle_clearance",
                                 "procrustes_error", "procrustes_error_mirrored", "procrustes_scale"});
    if (spec.output.sensing) {
      sensed = std::make_unique<CsvWriter>(out, "sensed.csv", sensingColumns());
      rays = std::make_unique<CsvWriter>(out, "rays.csv", sensingColumns());
    }
    if (writesPlaces(spec)) places = std::make_unique<CsvWriter>(out, "places.csv", placesColumns());
  } catch (const std::exception& e) {
    // Passed the pre-flight, failed on the disk (full, or changed under us): a failed run.
    std::fprintf(stderr, "formsim: run failed: %s\n", terminalSafe(e.what()).c_str());
    try {
      out.writeAtomically("metrics.json", unfinishedJson(spec, "failed", e.what()));
    } catch (const std::exception&) {
    }
    return kExitRunFailed;
  }

  // The stop session: the command's, when a command runs this (a stop request during an
  // earlier run of the same command stops this one too), else this run's own.
  g_interrupted_by.store(0);
  std::optional<os::StopSignals> stop_signals(std::in_place);
  std::optional<Simulation> built;
  try {
    // Core's long computations (the escape road map's build, seconds with thousands of
    // obstacles) stop on the same flag.
    const RunStopQuery stop_query;
    built.emplace(spec);
  } catch (const StopRequested& e) {
    const int sig = os::stopSignal();
    g_interrupted_by.store(sig);
    const std::string why = std::string("interrupted by ") + (sig == SIGTERM ? "SIGTERM" : "SIGINT") +
                            " before the first step (" + e.what() + ")";
    try {
      out.writeAtomically("metrics.json", unfinishedJson(spec, "interrupted", why));
    } catch (const std::exception&) {
    }
    std::fprintf(stderr, "formsim: run interrupted: %s\n", why.c_str());
    return kExitRunFailed;
  }
  Simulation& sim = *built;
  RunMetrics metrics(spec);
  Progress progress(options.quiet, sim.totalSteps());
  const auto wall_start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };

  std::vector<Vec2> ray_ends;
  std::vector<int> held_places;
  std::string status = "complete", message;
  int code = kExitOk;
  try {
    for (;;) {
      sim.senseAndControl();
      const std::int64_t k = sim.stepIndex();
      const double t = sim.time();
      const MetricsSample sample = metrics.sample(sim);
      if (places) writePlaceChanges(*places, sim, held_places);

      const auto snap = sim.snapshot();
      for (std::size_t i = 0; i < snap.size(); ++i) {
        const std::string problem = checkRobot(snap[i], static_cast<int>(i), t);
        if (!problem.empty()) throw std::runtime_error("the run diverged: " + problem);
      }
      if (k % spec.output.trajectory_every == 0 || sim.finished()) {
        writeTrajectoryRows(*trajectory, t, snap);
        const LeaderSample& l = sim.leader();
        leader->field(t).field(l.p_WVL.x()).field(l.p_WVL.y()).field(l.v_WVL.x()).field(l.v_WVL.y());
        leader->endRow();
        series->field(t).field(sample.formation_error).field(sample.shape_error);
        sample.min_robot_distance ? series->field(*sample.min_robot_distance) : series->empty();
        sample.min_obstacle_clearance ? series->field(*sample.min_obstacle_clearance) : series->empty();
        series->field(sample.procrustes_error).field(sample.procrustes_error_mirrored).field(sample.procrustes_scale);
        series->endRow();
        if (sensed) writeSensedRows(*sensed, t, sim);
        if (rays) writeRayRows(*rays, t, sim, ray_ends);
      }
      if (frames) frames->onStep(sim);
      progress.update(k, t, elapsed());
      if (sim.finished()) break;
      if (int sig = os::stopSignal()) {
        status = "interrupted";
        g_interrupted_by.store(sig);
        message = std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + " at t = " +
                  std::to_string(t) + " s";
        code = kExitRunFailed;
        break;
      }
      sim.advance();
      metrics.addContacts(sim);
    }
    trajectory->close();
    leader->close();
    series->close();
    if (sensed) sensed->close();
    if (rays) rays->close();
    if (places) places->close();
    if (frames) frames->finish();
  } catch (const std::exception& e) {
    // A failure that follows a stop request (e.g. ffmpeg had to be killed) is the interrupt's.
    status = os::stopSignal() != 0 ? "interrupted" : "failed";
    if (os::stopSignal() != 0) g_interrupted_by.store(os::stopSignal());
    message = e.what();
    code = kExitRunFailed;
    // Keep what was computed up to this moment.
    for (CsvWriter* w : {trajectory.get(), leader.get(), series.get(), sensed.get(), rays.get(), places.get()}) {
      try {
        if (w) w->flush();
      } catch (...) {
      }
    }
  }
  stop_signals.reset();

  const std::string doc = metrics.toJson(sim, elapsed(), status, message).dump(2) + "\n";
  try {
    out.writeAtomically("metrics.json", doc);
  } catch (const std::exception& e) {
    // E.g. the disk filled up during the run: the run happened, its summary could not be kept.
    std::fprintf(stderr, "formsim: run %s, but %s\n", status.c_str(), terminalSafe(e.what()).c_str());
    return kExitRunFailed;
  }

  if (code != kExitOk) {
    std::fprintf(stderr, "formsim: run %s: %s\n", status.c_str(), printable(message).c_str());
    return code;
  }
  if (!options.quiet) {
    std::fprintf(stderr, "formsim: %lld steps, %.1f s simulated in %.2f s wall; outputs in %s\n",
                 static_cast<long long>(sim.stepIndex()), sim.time(), elapsed(), printable(dir).c_str());
  }
  if (!spec.expect.empty()) {
    std::string report;
    const bool ok = checkExpectations(spec, doc, report);
    // --quiet keeps the output for what needs attention: failed checks only.
    if (!options.quiet || !ok) std::fprintf(stderr, "formsim: expectations of %s:\n%s", printable(spec.name).c_str(), report.c_str());
    if (!ok) return kExitExpectationFailed;
  }
  return kExitOk;
}

}  // namespace formsim
