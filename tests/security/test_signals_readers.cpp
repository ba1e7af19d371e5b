// SIGINT and SIGTERM to the commands that read a run folder (view, plot, render) and to bench
// (issue 26, docs/security.md "Signals and streams"): each stops promptly while it works,
// ends by the signal (a shell shows 130 or 143), leaves no output under its final name and no
// temporary file, and no child of it runs on. The run folder is made big enough that reading
// it takes seconds; the signal is sent once the command has the trajectory open.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/common/files.hpp"
#include "tests/common/stop_bound.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

fs::path workDir(const std::string& tag) { return formsim::test::caseDir("formsim_signals_readers", tag); }

using formsim::test::readFile;

// Two robots for 50,000 s: a run that is still in its step loop when the signal comes.
constexpr const char* kLongRun =
    "name: long\nrobots: {count: 2, start: [[0, 0, 0], [0, 1, 0]]}\n"
    "formation: {shape: line, spacing: 1}\ncontroller: {type: potential}\n"
    "leader: {position: [1, 0]}\nsim: {dt: 0.05, duration: 50000}\n";

/// Runs formsim to its end (stdout and stderr to /dev/null); its exit code.
int formsim(const std::vector<std::string>& args) {
  std::string cmd = FORMSIM_BIN;
  for (const std::string& a : args) cmd += " '" + a + "'";
  return WEXITSTATUS(std::system((cmd + " >/dev/null 2>&1").c_str()));
}

/// A run folder of two robots whose CSV files hold `steps` time steps (about 45 bytes a row):
/// a real run's scenario.json and metrics.json, the CSVs written here, as a long run writes them.
fs::path bigRunFolder(const fs::path& dir, int steps) {
  const fs::path scenario = dir / "one.yaml";
  std::ofstream(scenario) << "name: two\nrobots: {count: 2, start: [[0, 0, 0], [0, 1, 0]]}\n"
                             "formation: {shape: line, spacing: 1}\ncontroller: {type: potential}\n"
                             "leader: {position: [1, 0]}\nsim: {dt: 0.05, duration: 1}\n";
  const fs::path run = dir / "run";
  if (formsim({"run", scenario.string(), "--out", run.string(), "--quiet"}) != 0) return {};
  auto header = [&](const char* name) {
    const std::string text = readFile(run / name);
    return text.substr(0, text.find('\n') + 1);
  };
  const std::string th = header("trajectory.csv"), lh = header("leader.csv"), sh = header("series.csv");
  const long series_fields = std::count(sh.begin(), sh.end(), ',') + 1;
  std::ofstream tr(run / "trajectory.csv", std::ios::binary), le(run / "leader.csv", std::ios::binary),
      se(run / "series.csv", std::ios::binary);
  tr << th;
  le << lh;
  se << sh;
  char buf[256];
  for (int k = 0; k < steps; ++k) {
    const double t = 0.05 * k;
    for (int robot = 0; robot < 2; ++robot) {
      std::snprintf(buf, sizeof buf, "%.2f,%d,%.3f,%d,0,0.3,0,%.3f,%d,0,0\n", t, robot, 0.001 * k, robot, 0.001 * k + 0.2,
                    robot);
      tr << buf;
    }
    std::snprintf(buf, sizeof buf, "%.2f,%.3f,0,0.3,0\n", t, 0.001 * k + 1);
    le << buf;
    std::string row = buf;  // reuse: t first
    row = std::to_string(t).substr(0, std::to_string(t).find('.') + 3);
    for (long f = 1; f < series_fields; ++f) row += ",0";
    se << row << "\n";
  }
  return run;
}

/// True when process `pid` has a descriptor open on a file named `name`.
bool hasOpen(pid_t pid, const std::string& name) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    const fs::path target = fs::read_symlink(e.path(), ec);
    if (!ec && target.filename() == name) return true;
  }
  return false;
}

/// The children of `pid` (from /proc/*/stat's parent field).
std::vector<pid_t> childrenOf(pid_t pid) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = readFile(e.path() / "stat");
    const std::size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 2));
    char state = 0;
    pid_t parent = 0;
    rest >> state >> parent;
    if (parent == pid) out.push_back(std::stoi(name));
  }
  return out;
}

bool alive(pid_t pid) {
  const std::string stat = readFile("/proc/" + std::to_string(pid) + "/stat");
  if (stat.empty()) return false;
  const std::size_t close = stat.rfind(')');
  return close != std::string::npos && stat[close + 2] != 'Z';
}

struct Stopped {
  int status = 0;
  std::chrono::duration<double> took{};  ///< from the signal to the end
  bool signalled = false;                ///< the command was still working when signalled
  std::vector<pid_t> children;           ///< its children just before the signal
};

/// Starts formsim with `args` (environment `env` added), waits until `ready(pid)` (at most
/// 60 s), sends `sig` and waits for the end (at most 30 s).
template <class Ready>
Stopped stopWhile(const std::vector<std::string>& args, Ready ready, int sig, const std::vector<std::string>& env = {}) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    for (const std::string& e : env) ::putenv(const_cast<char*>(e.c_str()));
    std::vector<char*> argv{const_cast<char*>("formsim")};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(FORMSIM_BIN, argv.data());
    ::_exit(127);
  }
  Stopped s;
  for (int i = 0; i < 3000 && !ready(pid); ++i) {
    if (::waitpid(pid, &s.status, WNOHANG) == pid) return s;  // ended before it was ready
    std::this_thread::sleep_for(20ms);
  }
  s.children = childrenOf(pid);
  s.signalled = ::kill(pid, sig) == 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (::waitpid(pid, &s.status, WNOHANG) == 0 && std::chrono::steady_clock::now() - t0 < 30s)
    std::this_thread::sleep_for(10ms);
  s.took = std::chrono::steady_clock::now() - t0;
  if (s.took >= 30s) ::kill(pid, SIGKILL), ::waitpid(pid, &s.status, 0);
  return s;
}

void expectEndedBy(const Stopped& s, int sig) {
  EXPECT_TRUE(s.signalled) << "the command ended before the signal";
  // Issue 26: within 2 s (more in a sanitizer build, tests/common/stop_bound.hpp). The time
  // is printed for the record (docs/security.md lists the measured stop times).
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::printf("stop time: %s %.3f s\n", info->name(), s.took.count());
  EXPECT_LT(s.took, formsim::test::kStopBound) << "it took " << s.took.count() << " s to stop";
  EXPECT_TRUE(WIFSIGNALED(s.status) && WTERMSIG(s.status) == sig)
      << "expected the end by signal " << sig << " (a shell shows " << 128 + sig << "), status " << s.status;
  for (const pid_t c : s.children) EXPECT_FALSE(alive(c)) << "child " << c << " still runs";
}

/// The entries of `dir` (recursively) whose name starts with '.' (formsim's temporaries).
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.path().filename().string().rfind('.', 0) == 0) out.push_back(e.path().string());
  return out;
}

constexpr int kSteps = 800000;  // about 70 MB of trajectory.csv: seconds to read

class ReaderSignals : public ::testing::TestWithParam<int> {};

TEST_P(ReaderSignals, PlotStopsAndReplacesNoPlot) {
  const int sig = GetParam();
  const fs::path run = bigRunFolder(workDir(std::to_string(sig)), kSteps);
  ASSERT_FALSE(run.empty());
  const Stopped s = stopWhile({"plot", run.string()}, [](pid_t p) { return hasOpen(p, "trajectory.csv"); }, sig);
  expectEndedBy(s, sig);
  for (const char* png : {"trajectory.png", "offsets.png", "series.png"}) EXPECT_FALSE(fs::exists(run / "plots" / png));
  EXPECT_EQ(temporaries(run), std::vector<std::string>{});
}

TEST_P(ReaderSignals, PlotStopsGnuplotAndLeavesNoPicture) {
  // Signalled while gnuplot draws: gnuplot is ended with it (before issue 26 a SIGTERM to
  // formsim left gnuplot running and its temporary picture behind).
  const int sig = GetParam();
  const fs::path run = bigRunFolder(workDir(std::to_string(sig)), 20000);
  ASSERT_FALSE(run.empty());
  const Stopped s = stopWhile({"plot", run.string()}, [](pid_t p) { return !childrenOf(p).empty(); }, sig);
  EXPECT_FALSE(s.children.empty()) << "gnuplot was not seen running";
  expectEndedBy(s, sig);
  for (const char* png : {"trajectory.png", "offsets.png", "series.png"}) EXPECT_FALSE(fs::exists(run / "plots" / png));
  EXPECT_EQ(temporaries(run), std::vector<std::string>{});
}

TEST_P(ReaderSignals, ViewStopsAndWritesNoPage) {
  const int sig = GetParam();
  const fs::path run = bigRunFolder(workDir(std::to_string(sig)), kSteps);
  ASSERT_FALSE(run.empty());
  const Stopped s = stopWhile({"view", run.string()}, [](pid_t p) { return hasOpen(p, "trajectory.csv"); }, sig);
  expectEndedBy(s, sig);
  EXPECT_FALSE(fs::exists(run / "view.html"));
  EXPECT_EQ(temporaries(run), std::vector<std::string>{});
}

TEST_P(ReaderSignals, RenderStopsWhileReadingAndWritesNothing) {
  const int sig = GetParam();
  const fs::path run = bigRunFolder(workDir(std::to_string(sig)), kSteps);
  ASSERT_FALSE(run.empty());
  const Stopped s = stopWhile({"render", run.string(), "--frames", "--quiet"},
                              [](pid_t p) { return hasOpen(p, "trajectory.csv"); }, sig);
  expectEndedBy(s, sig);
  EXPECT_FALSE(fs::exists(run / "render")) << "nothing is written before the whole folder was read";
}

TEST_P(ReaderSignals, BenchStopsEndsItsChildAndWritesNoJson) {
  const int sig = GetParam();
  const fs::path dir = workDir(std::to_string(sig));
  fs::create_directories(dir / "tmp");
  // A measurement that takes far longer than the wait: the signal lands in the memory child's
  // run (the first thing bench does), so its child must be ended too.
  const Stopped s = stopWhile({"bench", "--robots", "3000", "--threads", "1", "--steps", "100000", "--warmup", "0",
                               "--repeats", "1", "--no-render", "--no-safety", "--laws", "", "--json",
                               (dir / "bench.json").string()},
                              [](pid_t p) { return !childrenOf(p).empty(); }, sig, {"TMPDIR=" + (dir / "tmp").string()});
  EXPECT_FALSE(s.children.empty()) << "bench started no memory child";
  expectEndedBy(s, sig);
  EXPECT_FALSE(fs::exists(dir / "bench.json"));
  // The child's and bench's temporary folders are removed on the way out.
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(fs::is_empty(dir / "tmp")) << "a temporary folder was left in " << (dir / "tmp");
}

TEST_P(ReaderSignals, RunStopsDuringTheEscapeRoadMapBuild) {
  // 2,000 trees with the escape layer: its road map's build took minutes before issue 26 and
  // ignored Ctrl-C; it now takes seconds and checks the stop flag once per node.
  const int sig = GetParam();
  const fs::path dir = workDir(std::to_string(sig));
  const fs::path field = dir / "field.yaml";
  const std::string make = "/usr/bin/python3 '" FORMSIM_SOURCE_DIR "/tests/hardening/obstacle_field.py' 2000 > '" +
                           field.string() + "'";
  ASSERT_EQ(std::system(make.c_str()), 0);
  const fs::path out = dir / "out";
  // metrics.json says "running" once the folder is claimed; the build starts right after.
  const Stopped s = stopWhile({"run", field.string(), "--out", out.string(), "--quiet"},
                              [&](pid_t) { return fs::exists(out / "scenario.json"); }, sig);
  expectEndedBy(s, sig);
  const std::string metrics = readFile(out / "metrics.json");
  EXPECT_NE(metrics.find("\"status\": \"interrupted\""), std::string::npos) << metrics;
}

TEST_P(ReaderSignals, RunStopsInTheStepLoop) {
  // A run of 50,000 s: signalled once it writes its trajectory, it ends the step loop at the
  // next step, writes metrics.json as interrupted and ends by the signal.
  const int sig = GetParam();
  const fs::path dir = workDir(std::to_string(sig));
  const fs::path scenario = dir / "long.yaml";
  std::ofstream(scenario) << kLongRun;
  const fs::path out = dir / "out";
  const Stopped s = stopWhile({"run", scenario.string(), "--out", out.string(), "--quiet"},
                              [](pid_t p) { return hasOpen(p, "trajectory.csv"); }, sig);
  expectEndedBy(s, sig);
  EXPECT_NE(readFile(out / "metrics.json").find("\"status\": \"interrupted\""), std::string::npos);
  EXPECT_EQ(temporaries(out), std::vector<std::string>{});
}

TEST_P(ReaderSignals, RerunStopsInTheStepLoop) {
  // rerun of a long run's folder (itself interrupted: its resolved.yaml is whole from the start).
  const int sig = GetParam();
  const fs::path dir = workDir(std::to_string(sig));
  const fs::path scenario = dir / "long.yaml";
  std::ofstream(scenario) << kLongRun;
  const fs::path first = dir / "first", again = dir / "again";
  stopWhile({"run", scenario.string(), "--out", first.string(), "--quiet"},
            [](pid_t p) { return hasOpen(p, "trajectory.csv"); }, SIGINT);
  ASSERT_TRUE(fs::exists(first / "resolved.yaml"));
  const Stopped s = stopWhile({"rerun", first.string(), "--out", again.string(), "--quiet"},
                              [](pid_t p) { return hasOpen(p, "trajectory.csv"); }, sig);
  expectEndedBy(s, sig);
  EXPECT_NE(readFile(again / "metrics.json").find("\"status\": \"interrupted\""), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Signals, ReaderSignals, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& i) { return i.param == SIGINT ? "SIGINT" : "SIGTERM"; });

}  // namespace
