// Runs that go wrong (GitHub issue 7): physics that diverges and a run stopped by a signal
// both end with exit code 1, a whole metrics.json that says why ("complete": false, the
// status, a message naming the robot, the time and the quantity), and CSV files whose every
// row is complete, up to the moment the run stopped.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/common/run_files.hpp"
#include "sim/run.hpp"
#include "scenario/loader.hpp"

namespace fs = std::filesystem;
using namespace formsim;

namespace {

using test::readFile;

fs::path freshDir(const std::string& name) { return test::freshDir("hardening", name); }

int run(const ScenarioSpec& spec, const fs::path& dir) { return test::runQuiet(spec, dir); }

/// What a CSV output holds, after checking that every row is complete: the file ends with a
/// newline, every row has the header's number of fields, every non-empty field is a finite
/// number or (for the optional series columns) empty.
struct CsvContents {
  std::size_t rows = 0;
  double last_t = std::nan("");
};

CsvContents checkCsv(const fs::path& path, std::size_t columns) {
  CsvContents out;
  const std::string text = readFile(path);
  EXPECT_FALSE(text.empty()) << path;
  if (text.empty()) return out;
  EXPECT_EQ(text.back(), '\n') << path << " ends in a partial row";
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  EXPECT_EQ(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1, columns) << path;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream ls(line);
    std::string f;
    while (std::getline(ls, f, ',')) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    EXPECT_EQ(fields.size(), columns) << path << " row " << out.rows + 1 << ": " << line;
    for (const std::string& field : fields) {
      if (field.empty()) continue;
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      EXPECT_TRUE(*end == '\0' && std::isfinite(v)) << path << " row " << out.rows + 1 << ": '" << field << "'";
    }
    if (!fields.empty()) out.last_t = std::strtod(fields[0].c_str(), nullptr);
    ++out.rows;
  }
  return out;
}

/// The number after "t = " in a run's message [s].
double timeIn(const std::string& message) {
  const std::size_t at = message.find("t = ");
  EXPECT_NE(at, std::string::npos) << message;
  return at == std::string::npos ? std::nan("") : std::strtod(message.c_str() + at + 4, nullptr);
}

// metrics.json of a run that failed: checks it says so, and returns its message.
std::string failedRunMessage(const fs::path& dir) {
  const auto m = nlohmann::json::parse(readFile(dir / "metrics.json"));
  EXPECT_FALSE(m["complete"].get<bool>());
  EXPECT_EQ(m["status"], "failed");
  return m["message"].get<std::string>();
}

void expectNoTemporaryFiles(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path() << " left behind";
}

// Two robots, one step of 1 ms; from t = 0.5 s the leader runs away at 100 km/s and the
// robots chase it with a stiff, undamped, unsaturated law (u = k_VL e, eq. 3.3, with
// k_VL = 100 /s², k_f = 0). Box2D caps a step's motion at 2 m (2000 m/s here), so the speed
// passes the runner's 1000 m/s runaway limit a few hundredths of a second after 0.5 s.
const char* kRunaway = R"(
name: runaway
sim: {dt: 0.001, duration: 2}
robots:
  count: 2
  start: [[-1, 0, 0], [-1, 3, 0]]
formation: {shape: line, spacing: 3.0}
controller: {type: potential, k_vl: 100.0, k_iv: 0, k_f: 0}
robot: {max_force: 1e12, max_torque: 1e12}
leader: {path: [[0, 0], [1e5, 0]], speed: 1e5, start_time: 0.5}
output: {trajectory_every: 1}
)";

}  // namespace

TEST(Hardening, RunawaySpeedFailsNamingRobotTimeAndQuantityAndKeepsTheRowsBefore) {
  const ScenarioSpec spec = loadScenarioString(kRunaway, "runaway.yaml");
  const fs::path dir = freshDir("runaway");
  EXPECT_EQ(run(spec, dir), kExitRunFailed);

  const std::string message = failedRunMessage(dir);
  EXPECT_NE(message.find("robot 0"), std::string::npos) << message;
  EXPECT_NE(message.find("speed"), std::string::npos) << message;
  const double t_fail = timeIn(message);
  // After the leader starts (before that the robots sit still) and well before the end.
  EXPECT_GT(t_fail, 0.5);
  EXPECT_LT(t_fail, 1.0);
  expectNoTemporaryFiles(dir);

  // Every step before the failing one is in the file, both robots each: rows at
  // t = 0, dt, ..., t_fail - dt; the failing step's state is not written.
  const CsvContents traj = checkCsv(dir / "trajectory.csv", 11);
  const auto steps = static_cast<std::size_t>(std::lround(t_fail / 0.001));
  EXPECT_EQ(traj.rows, 2 * steps);
  EXPECT_NEAR(traj.last_t, t_fail - 0.001, 1e-9);
  EXPECT_EQ(checkCsv(dir / "leader.csv", 5).rows, steps);
  EXPECT_EQ(checkCsv(dir / "series.csv", 8).rows, steps);
}

TEST(Hardening, InfiniteForceFailsAtTheFirstStep) {
  // k_VL = 1e308 /s² times a start 1 m or more from the place overflows the inputs to inf
  // in the first control step (eq. 3.3, then 2.5's [F, T] = diag(m, J) M⁻¹ (u - c)).
  const ScenarioSpec spec = loadScenarioString(kRunaway, "runaway.yaml", {{"controller.k_vl=1e308"}, {}});
  const fs::path dir = freshDir("inf_force");
  EXPECT_EQ(run(spec, dir), kExitRunFailed);
  const std::string message = failedRunMessage(dir);
  EXPECT_NE(message.find("robot 0"), std::string::npos) << message;
  // Which input overflows first depends on the heading and the offset; either is named.
  EXPECT_TRUE(message.find("force = inf") != std::string::npos || message.find("torque = inf") != std::string::npos)
      << message;
  EXPECT_DOUBLE_EQ(timeIn(message), 0.0);
  EXPECT_EQ(checkCsv(dir / "trajectory.csv", 11).rows, 0u);  // the header, whole
  expectNoTemporaryFiles(dir);
}

namespace {

/// True when `sig` has a handler other than the default (the runner's, during a run).
bool handlerInstalled(int sig) {
  struct sigaction current {};
  sigaction(sig, nullptr, &current);  // query only
  return current.sa_handler != SIG_DFL && current.sa_handler != SIG_IGN;
}

// A 6-robot run of 10^4 s (10^6 steps): far longer than the test waits before the signal.
const char* kLong = R"(
name: long
sim: {dt: 0.01, duration: 10000}
robots:
  count: 6
  start: [[-10, -5, 0], [-10, 0, 0], [-10, 5, 0], [-15, -5, 0], [-15, 0, 0], [-15, 5, 0]]
formation: {shape: diamond}
controller: {type: potential}
leader: {position: [0, 0]}
output: {trajectory_every: 1}
)";

void interruptedBy(int sig, const char* name) {
  const ScenarioSpec spec = loadScenarioString(kLong, "long.yaml");
  const fs::path dir = freshDir(name);
  ASSERT_FALSE(handlerInstalled(sig)) << "the test runner itself handles " << name;
  // The signal is sent once the run has installed its handler and written some rows to
  // disk (trajectory.csv past 64 KiB), so it lands in the middle of the step loop. No
  // timing is asserted; the poll only waits.
  std::atomic<bool> sent{false};
  std::thread sender([&] {
    const fs::path traj = dir / "trajectory.csv";
    for (;;) {
      std::error_code ec;
      if (handlerInstalled(sig) && fs::file_size(traj, ec) > 65536 && !ec) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::raise(sig);
    sent = true;
  });
  const int code = run(spec, dir);
  sender.join();
  ASSERT_TRUE(sent);
  EXPECT_EQ(code, kExitRunFailed);
  EXPECT_FALSE(handlerInstalled(sig)) << "the run did not restore the previous handler";

  const auto m = nlohmann::json::parse(readFile(dir / "metrics.json"));
  EXPECT_FALSE(m["complete"].get<bool>());
  EXPECT_EQ(m["status"], "interrupted");
  const std::string message = m["message"].get<std::string>();
  EXPECT_NE(message.find(name), std::string::npos) << message;
  const double t_stop = timeIn(message);
  EXPECT_GT(t_stop, 0.0);
  EXPECT_LT(t_stop, 10000.0);
  expectNoTemporaryFiles(dir);

  // The step at which the signal was seen is written, then the loop stops: the last rows
  // are at t_stop (the message prints 6 decimals), 6 robots per step from t = 0.
  const CsvContents traj = checkCsv(dir / "trajectory.csv", 11);
  EXPECT_NEAR(traj.last_t, t_stop, 1e-6);
  const auto steps = static_cast<std::size_t>(std::lround(t_stop / 0.01)) + 1;
  EXPECT_EQ(traj.rows, 6 * steps);
  EXPECT_EQ(checkCsv(dir / "leader.csv", 5).rows, steps);
  EXPECT_EQ(checkCsv(dir / "series.csv", 8).rows, steps);
  EXPECT_NEAR(m["sim_seconds"].get<double>(), t_stop, 1e-6);
}

}  // namespace

TEST(Hardening, SigintStopsTheRunWithCompleteOutputs) { interruptedBy(SIGINT, "SIGINT"); }

TEST(Hardening, SigtermStopsTheRunWithCompleteOutputs) { interruptedBy(SIGTERM, "SIGTERM"); }

// Found while writing these tests: bodies Box2D's float cannot hold passed the loader and
// then aborted the run inside Box2D (an assertion, no metrics.json). The loader rejects them.
TEST(Hardening, BodiesBeyondBox2dFloatRangeAreRejectedByTheLoader) {
  for (const char* body : {"robot={mass: 1e300}", "robot={mass: 1e-300}", "robot={radius: 1e-25, handle_length: 1e-26}",
                           "robot={chassis: box, box_size: [1e-25, 1e-25], handle_length: 1e-26}"}) {
    try {
      (void)loadScenarioString(kRunaway, "runaway.yaml", {{body}, {}});
      ADD_FAILURE() << body << " was accepted";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.key(), "robot") << body;
      EXPECT_NE(std::string(e.what()).find("single-precision"), std::string::npos) << e.what();
    }
  }
  // The thesis's bodies are far inside the range.
  EXPECT_NO_THROW((void)loadScenarioString(kRunaway, "runaway.yaml", {{"robot={mass: 1e6, radius: 0.01, handle_length: 0.05}"}, {}}));
}

// ---- issue 16: crash-evident folders ---------------------------------------------------------
// A run killed with SIGKILL (no handler can run) leaves a folder that says what it holds:
// metrics.json is written with "status": "running" before any other output and replaced
// atomically at the end, and the CSV files hold whole rows only. The kill lands at several
// moments of the run, each chosen by what is on disk (not by a clock): at once, once
// metrics.json exists, once trajectory.csv has rows, and after several 1 MiB batches.

namespace {

/// A CSV killed mid-run: empty, or whole rows of `columns` fields each, every one ending in
/// '\n' — except that the last line may be cut when the kill landed inside the kernel's
/// write() of a batch: Linux stops a large write at a page boundary on SIGKILL, and no
/// user-space order of writes can prevent it (docs/outputs.md). Such a line has no '\n'; the
/// folder's metrics.json says "running", and readers drop the line.
void expectWholeRows(const fs::path& path, std::size_t columns) {
  std::string text = readFile(path);
  if (!text.empty() && text.back() != '\n') {
    const std::size_t cut = text.rfind('\n');
    text.erase(cut == std::string::npos ? 0 : cut + 1);
    // The write that was cut started at a row boundary: what is left ends in whole rows.
  }
  if (text.empty()) return;
  std::istringstream in(text);
  std::size_t row = 0;
  for (std::string line; std::getline(in, line); ++row)
    EXPECT_EQ(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1, columns)
        << path << " row " << row << ": " << line;
}

/// Kills a run of kLong into `dir` with SIGKILL once `ready()` holds, then checks the folder.
void killedWhen(const std::string& name, const std::function<bool(const fs::path&)>& ready) {
  const ScenarioSpec spec = loadScenarioString(kLong, "long.yaml");
  const fs::path dir = freshDir("kill9_" + name);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) ::_exit(run(spec, dir));
  for (int polls = 0; !ready(dir) && polls < 60000; ++polls) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(ready(dir)) << name << ": the run never reached the moment to kill it";
  ::kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << name << ": the run ended before the kill";

  const bool has_outputs = fs::exists(dir / "scenario.json") || fs::exists(dir / "trajectory.csv") ||
                           fs::exists(dir / "leader.csv") || fs::exists(dir / "series.csv");
  if (!fs::exists(dir / "metrics.json")) {
    EXPECT_FALSE(has_outputs) << name << ": outputs without a metrics.json that says what they are";
    return;
  }
  const auto m = nlohmann::json::parse(readFile(dir / "metrics.json"));  // whole: written atomically
  EXPECT_FALSE(m["complete"].get<bool>()) << name;
  EXPECT_EQ(m["status"], "running") << name;
  EXPECT_NE(m["message"].get<std::string>().find("was killed"), std::string::npos);
  expectWholeRows(dir / "trajectory.csv", 11);
  expectWholeRows(dir / "leader.csv", 5);
  expectWholeRows(dir / "series.csv", 8);
}

std::uintmax_t sizeOf(const fs::path& path) {
  std::error_code ec;
  const auto n = fs::file_size(path, ec);
  return ec ? 0 : n;
}

}  // namespace

TEST(CrashEvident, KilledAtOnce) {
  killedWhen("at_once", [](const fs::path&) { return true; });
}

TEST(CrashEvident, KilledOnceMetricsJsonExists) {
  killedWhen("metrics", [](const fs::path& dir) { return fs::exists(dir / "metrics.json"); });
}

TEST(CrashEvident, KilledAfterTheFirstRows) {
  killedWhen("first_rows", [](const fs::path& dir) { return sizeOf(dir / "trajectory.csv") > 0; });
}

TEST(CrashEvident, KilledAfterSeveralBatches) {
  killedWhen("batches", [](const fs::path& dir) { return sizeOf(dir / "trajectory.csv") > (3u << 20); });
}

TEST(CrashEvident, AFinishedRunReplacesRunningWithComplete) {
  const ScenarioSpec spec = loadScenarioString(
      std::string(kLong).replace(std::string(kLong).find("duration: 10000"), 15, "duration: 1"), "short.yaml");
  const fs::path dir = freshDir("kill9_finished");
  EXPECT_EQ(run(spec, dir), kExitOk);
  const auto m = nlohmann::json::parse(readFile(dir / "metrics.json"));
  EXPECT_TRUE(m["complete"].get<bool>());
  EXPECT_EQ(m["status"], "complete");
  expectNoTemporaryFiles(dir);
}
