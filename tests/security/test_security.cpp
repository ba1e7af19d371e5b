// docs/security.md, tested as an attacker would try it: the formsim binary with hostile scenario
// names and paths, links planted in the output folder, two runs at once, broken and closed
// standard streams, and signals while ffmpeg runs or hangs.

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "os/process.hpp"
#include "tests/common/run_files.hpp"
#include "tests/common/shell.hpp"
#include "tests/common/stop_bound.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

using Result = formsim::test::ShellResult;

// Runs `sh -c CMD` in `cwd`, FORMSIM standing for the binary.
Result sh(const std::string& cmd, const fs::path& cwd = fs::current_path()) {
  return formsim::test::shell("cd '" + cwd.string() + "' && FORMSIM='" + FORMSIM_BIN + "'; " + cmd);
}

fs::path freshDir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::path(::testing::TempDir()) /
                     ("formsim_security_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + tag);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

using formsim::test::readFile;  // tests/common/run_files.hpp

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

bool have(const std::string& program) { return !formsim::os::findProgram(program).empty(); }

// A short scenario (3 robots); `name_yaml` is the YAML text of the name (quoted as needed).
std::string scenario(const std::string& name_yaml, double duration = 2.0, const std::string& extra = "") {
  std::ostringstream s;
  s << "name: " << name_yaml << "\n"
    << "robots:\n  count: 3\n  start:\n    - [-10, -5, 0]\n    - [-10, 0, 0]\n    - [-10, 5, 0]\n"
    << "formation:\n  shape: line\ncontroller:\n  type: potential\nleader:\n  position: [0, 0]\n"
    << "sim:\n  duration: " << duration << "\n"
    << extra;
  return s.str();
}

std::string statusOf(const fs::path& run) {
  const std::string m = readFile(run / "metrics.json");
  const auto at = m.find("\"status\": \"");
  if (at == std::string::npos) return "(no status in metrics.json)";
  const auto from = at + 11;
  return m.substr(from, m.find('"', from) - from);
}

// ---- gnuplot: no user string becomes gnuplot code ---------------------------------------

// The scenario name, the name of an obstacle, through `run --plots`, `plot` and a run folder's
// own scenario.json (a folder from a stranger): the marker is never made.
TEST(Gnuplot, HostileNamesRunNothing) {
  if (!have("gnuplot")) GTEST_SKIP() << "gnuplot is not installed (Debian package gnuplot-nox)";
  const fs::path dir = freshDir("d");
  const std::string m1 = (dir / "marker1").string(), m2 = (dir / "marker2").string(), m3 = (dir / "marker3").string();
  const std::string name = "\"evil\\nsystem \\\"touch " + m1 + "\\\"\\n`touch " + m2 + "` ' \\\" \\\\\"";
  const std::string obstacles =
      "obstacles:\n  - name: \"o\\nsystem 'touch " + m3 + "'\\n\"\n    circle: {center: [5, 20], radius: 1}\n";
  writeFile(dir / "evil.yaml", scenario(name, 1.0, obstacles));
  Result r = sh("\"$FORMSIM\" run evil.yaml --quiet --plots --out run", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "run/plots/trajectory.png"));
  r = sh("\"$FORMSIM\" plot run", dir);
  EXPECT_EQ(r.code, 0) << r.output;
  // A run folder whose scenario.json and metrics.json carry other hostile strings.
  std::string spec = readFile(dir / "run/scenario.json");
  const auto ctl = spec.find("\"potential\"");
  ASSERT_NE(ctl, std::string::npos);
  std::string metrics = readFile(dir / "run/metrics.json");
  const auto st = metrics.find("\"message\": \"");
  if (st != std::string::npos) {
    metrics.insert(st + 12, "x\\nsystem \\\"touch " + m1 + "\\\"\\n`touch " + m2 + "`");
    writeFile(dir / "run/metrics.json", metrics);
    r = sh("\"$FORMSIM\" plot run", dir);
  }
  for (const std::string& m : {m1, m2, m3}) EXPECT_FALSE(fs::exists(m)) << m << " was made: a name ran as gnuplot code";
}

// The sweep's summary.png script: the scenario's file name and the varied keys.
TEST(Gnuplot, SweepSummaryRunsNothing) {
  if (!have("gnuplot")) GTEST_SKIP() << "gnuplot is not installed (Debian package gnuplot-nox)";
  const fs::path dir = freshDir("d");
  const std::string file = "x'`touch marker`'.yaml";
  writeFile(dir / file, scenario("s", 0.5));
  const Result r = sh("\"$FORMSIM\" sweep \"x'\\`touch marker\\`'.yaml\" --seeds 2 --jobs 2 --quiet --out sw", dir);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "sw/summary.png")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "marker"));
  EXPECT_FALSE(fs::exists(dir / "sw/marker"));
}

// ---- ffmpeg: an output path is a path -------------------------------------------------

// --out tcp://127.0.0.1:PORT is a folder of that name: a listening socket gets no connection.
TEST(Ffmpeg, UrlLikeOutputOpensNoConnection) {
  if (!have("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 0.5));
  const int sock = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
  ASSERT_GE(sock, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  ASSERT_EQ(::bind(sock, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(::listen(sock, 4), 0);
  socklen_t len = sizeof addr;
  ::getsockname(sock, reinterpret_cast<sockaddr*>(&addr), &len);
  const std::string out = "tcp://127.0.0.1:" + std::to_string(ntohs(addr.sin_port));
  const Result r = sh("\"$FORMSIM\" run s.yaml --quiet --video --size 64x64 --out " + out, dir);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_LT(::accept(sock, nullptr, nullptr), 0) << "ffmpeg connected to the socket";
  ::close(sock);
  EXPECT_GT(fs::file_size(dir / out / "video.mp4"), 0u);
}

// --out -o-dash is a plain folder name, not an ffmpeg option.
TEST(Ffmpeg, DashOutputIsAFolderName) {
  if (!have("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 0.5));
  const Result r = sh("\"$FORMSIM\" run s.yaml --quiet --video --size 64x64 --out -o-dash", dir);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_GT(fs::file_size(dir / "-o-dash" / "video.mp4"), 0u);
  EXPECT_EQ(statusOf(dir / "-o-dash"), "complete");
}

// ---- planted links ----------------------------------------------------------------------

// A link under every name formsim writes (and the old temporary names) points at a victim
// file; frames -> a folder with a PNG in it. Those names make the folder a run folder, so the
// run needs --force, which removes the links themselves (never their targets). After the run
// every victim is as it was, and the run folder holds real files.
TEST(Links, PlantedLinksAreReplacedNeverFollowed) {
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 0.5));
  const fs::path out = dir / "out", victims = dir / "victims", elsewhere = dir / "elsewhere";
  fs::create_directories(out);
  fs::create_directories(victims);
  fs::create_directories(elsewhere);
  writeFile(elsewhere / "frame_000000.png", "not a frame: keep");
  std::vector<std::string> names = {"metrics.json", "trajectory.csv", "leader.csv", "series.csv", "scenario.json",
                                    "metrics.json.tmp", "scenario.json.tmp", ".formsim-write-test"};
  const bool video = have("ffmpeg");
  if (video) names.push_back("video.mp4");
  for (const std::string& n : names) {
    writeFile(victims / n, "victim " + n);
    fs::create_symlink(victims / n, out / n);
  }
  fs::create_symlink(elsewhere, out / "frames");
  const Result r = sh("\"$FORMSIM\" run s.yaml --quiet --force --frames --size 64x64 " +
                      std::string(video ? "--video " : "") + "--out out", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const std::string& n : names) EXPECT_EQ(readFile(victims / n), "victim " + n) << n;
  EXPECT_EQ(readFile(elsewhere / "frame_000000.png"), "not a frame: keep");
  EXPECT_EQ(std::distance(fs::directory_iterator(elsewhere), fs::directory_iterator()), 1);
  for (const char* n : {"metrics.json", "trajectory.csv", "leader.csv", "series.csv", "scenario.json"})
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out / n))) << n;
  EXPECT_TRUE(fs::is_directory(fs::symlink_status(out / "frames")));
  EXPECT_TRUE(fs::exists(out / "frames/frame_000000.png"));
  EXPECT_EQ(statusOf(out), "complete");
}

// The same for the plots folder and its files.
TEST(Links, PlantedLinksInThePlotsFolder) {
  if (!have("gnuplot")) GTEST_SKIP() << "gnuplot is not installed (Debian package gnuplot-nox)";
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 0.5));
  ASSERT_EQ(sh("\"$FORMSIM\" run s.yaml --quiet --out run", dir).code, 0);
  const fs::path victims = dir / "victims";
  fs::create_directories(victims);
  fs::create_directories(dir / "run/plots");
  const std::vector<std::string> names = {"trajectory.png", "trajectory.png.tmp", "trajectory.gp", "paths.dat",
                                          "series.gp.tmp", "offsets.png"};
  for (const std::string& n : names) {
    writeFile(victims / n, "victim");
    fs::create_symlink(victims / n, dir / "run/plots" / n);
  }
  Result r = sh("\"$FORMSIM\" plot run", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const std::string& n : names) EXPECT_EQ(readFile(victims / n), "victim") << n;
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "run/plots/trajectory.png")));
  // plots -> elsewhere: replaced by a real folder, elsewhere untouched.
  fs::remove_all(dir / "run/plots");
  fs::create_directories(dir / "elsewhere");
  writeFile(dir / "elsewhere/trajectory.png", "keep");
  fs::create_symlink(dir / "elsewhere", dir / "run/plots");
  r = sh("\"$FORMSIM\" plot run", dir);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(readFile(dir / "elsewhere/trajectory.png"), "keep");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "elsewhere"), fs::directory_iterator()), 1);
  EXPECT_TRUE(fs::is_directory(fs::symlink_status(dir / "run/plots")));
}

// `plot` reads a run folder's own files only: a planted link to another file is an error, and
// nothing of the target reaches the terminal.
TEST(Links, PlotReadsNoLinkedFile) {
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 0.5));
  ASSERT_EQ(sh("\"$FORMSIM\" run s.yaml --quiet --out run", dir).code, 0);
  writeFile(dir / "secret", "t,robot,SECRET-LINE\n");
  fs::remove(dir / "run/trajectory.csv");
  fs::create_symlink(dir / "secret", dir / "run/trajectory.csv");
  const Result r = sh("\"$FORMSIM\" plot run", dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("symbolic link"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("SECRET"), std::string::npos) << r.output;
}

// The readers of a stranger's run folder (view, plot) print its bytes only escaped (issue 26,
// "Terminal control bytes"): an OSC sequence in a CSV cell must not reach the terminal raw.
TEST(TerminalBytes, ReadersOfARunFolderEscapeItsBytes) {
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 0.5));
  ASSERT_EQ(sh("\"$FORMSIM\" run s.yaml --quiet --out run", dir).code, 0);
  std::string csv = readFile(dir / "run/trajectory.csv");
  const std::size_t row = csv.find('\n', csv.find('\n') + 1) + 1;  // the second data row
  const std::size_t cell = csv.find(',', csv.find(',', row) + 1) + 1;  // its third field (x)
  csv.insert(cell, "\x1b]0;owned\x07\x1b[2J\xc2\x9b");
  writeFile(dir / "run/trajectory.csv", csv);
  for (const std::string command : {"view", "plot"}) {
    SCOPED_TRACE(command);
    const Result r = sh("\"$FORMSIM\" " + command + " run", dir);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("trajectory.csv:3"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("\\x1B]0;owned\\x07"), std::string::npos) << r.output;
    for (const char c : {'\x1b', '\x07'}) EXPECT_EQ(r.output.find(c), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("\xc2\x9b"), std::string::npos) << r.output;  // C1 CSI
    EXPECT_EQ(r.output.back(), '\n');  // formsim's own line end is kept as it is
  }
}

// Documents that validate as JSON but not as a run (issue 26, "Deep or huge documents" and
// "Inconsistent readers"): a contact index of 2^32, and a scenario.json nested 10^6 deep. view,
// plot and render refuse them with exit 2 and a short message; nothing crashes.
TEST(HostileDocuments, ReadersRefuseWithShortMessages) {
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 0.5));
  ASSERT_EQ(sh("\"$FORMSIM\" run s.yaml --quiet --out run", dir).code, 0);
  const std::string metrics = readFile(dir / "run/metrics.json");
  const std::string empty_events = "\"events\": []";
  ASSERT_NE(metrics.find(empty_events), std::string::npos);
  std::string bad = metrics;
  bad.replace(bad.find(empty_events), empty_events.size(),
              R"("events": [{"time": 0.1, "kind": "robot_robot", "robots": [4294967296, 1]}])");
  writeFile(dir / "run/metrics.json", bad);
  for (const std::string command : {"view", "render --size 64x48"}) {
    SCOPED_TRACE(command);
    const Result r = sh("timeout 60 \"$FORMSIM\" " + command + " run", dir);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("out of range"), std::string::npos) << r.output;
  }
  writeFile(dir / "run/metrics.json", metrics);
  const std::string good_scenario = readFile(dir / "run/scenario.json");
  std::string deep = good_scenario;
  deep.insert(deep.rfind('}'), ", \"deep\": " + std::string(1000000, '[') + std::string(1000000, ']'));
  writeFile(dir / "run/scenario.json", deep);
  for (const std::string command : {"view", "plot", "render --size 64x48"}) {
    SCOPED_TRACE(command);
    const Result r = sh("timeout 60 \"$FORMSIM\" " + command + " run", dir);
    EXPECT_TRUE(r.code == 0 || r.code == 2) << r.code << " " << r.output.substr(0, 500);
    EXPECT_LT(r.output.size(), 4000u) << r.output.substr(0, 500);
  }
  // A value 10^6 items long in a place that expects a point is named by its size.
  std::string huge = good_scenario;
  const std::string key = "\"offsets\": [";
  ASSERT_NE(huge.find(key), std::string::npos);
  std::string items = "[";
  for (int k = 0; k < 1000000; ++k) items += k ? ",1" : "1";
  items += "]";
  const std::size_t first = huge.find(key) + key.size();  // the first offset, [x, y], replaced
  huge.replace(first, huge.find(']', first) + 1 - first, items);
  writeFile(dir / "run/scenario.json", huge);
  const Result r = sh("timeout 60 \"$FORMSIM\" view run", dir);
  EXPECT_EQ(r.code, 2) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find("an array of 1000000 items"), std::string::npos) << r.output.substr(0, 500);
  EXPECT_LT(r.output.size(), 1000u);
}

// A device (or anything not a regular file or link) where an output goes is an error, never
// unlinked. (A FIFO stands for a device: no root needed.)
TEST(Links, ANonRegularFileIsNotReplaced) {
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 0.5));
  fs::create_directories(dir / "out");
  ASSERT_EQ(::mkfifo((dir / "out/leader.csv").c_str(), 0644), 0);
  const Result r = sh("\"$FORMSIM\" run s.yaml --quiet --out out", dir);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("formsim: "), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir / "out/leader.csv")));
}

// ---- one run per folder -----------------------------------------------------------------

TEST(Lock, SecondRunIntoTheSameFolderFailsAtOnce) {
  const fs::path dir = freshDir("d");
  writeFile(dir / "long.yaml", scenario("long", 100000.0));
  writeFile(dir / "short.yaml", scenario("short", 0.5));
  formsim::os::SpawnOptions o;
  o.out = formsim::os::Stream::null();
  o.err = formsim::os::Stream::null();
  const std::string out = (dir / "out").string();
  formsim::os::Child first =
      formsim::os::spawn(FORMSIM_BIN, {"formsim", "run", (dir / "long.yaml").string(), "--quiet", "--out", out}, o);
  // Wait until the first run has its outputs open (scenario.json is written after the lock).
  for (int i = 0; i < 200 && !fs::exists(dir / "out/trajectory.csv"); ++i) std::this_thread::sleep_for(50ms);
  ASSERT_TRUE(fs::exists(dir / "out/trajectory.csv"));
  const std::string before = readFile(dir / "out/scenario.json");
  const auto start = std::chrono::steady_clock::now();
  const Result r = sh("\"$FORMSIM\" run short.yaml --quiet --out out", dir);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("formsim: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("is in use by another formsim run"), std::string::npos) << r.output;
  EXPECT_LT(seconds, 5.0);  // at once, not after waiting for the first
  EXPECT_EQ(readFile(dir / "out/scenario.json"), before);  // the second touched nothing
  // plot takes the lock before it reads (issue 26): a run still writing is "in use", not a
  // half-written file's parse error.
  const Result p = sh("\"$FORMSIM\" plot out", dir);
  EXPECT_EQ(p.code, 2) << p.output;
  EXPECT_NE(p.output.find("is in use by another formsim run"), std::string::npos) << p.output;
  EXPECT_FALSE(fs::exists(dir / "out/plots"));
  first.kill(SIGINT);
  // Interrupted: the files are written, then formsim re-raises SIGINT (128 + 2 for a shell).
  EXPECT_EQ(formsim::os::exitCode(first.wait()), 128 + SIGINT);
  EXPECT_EQ(statusOf(dir / "out"), "interrupted");
  EXPECT_NE(readFile(dir / "out/scenario.json").find("\"long\""), std::string::npos);
}

// Under a low open-files limit (issue 26, "Faults"): helpers start while descriptors are left
// (every helper failed with "Invalid argument" under ulimit -n 64 or lower).
TEST(Limits, HelpersStartUnderALowDescriptorLimit) {
  if (!have("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 0.5));
  Result r = sh("ulimit -n 32 && \"$FORMSIM\" run s.yaml --quiet --video --size 160x120 --out ok", dir);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_GT(fs::file_size(dir / "ok/video.mp4"), 0u);
  // (When none is left, the message names the limit: "... Too many open files: no descriptor
  // free (open files limit, ulimit -n: 11)"; not asserted here, because how many descriptors a
  // test inherits, and how many the shell needs for its own redirections, vary.)
}

// ---- standard streams ---------------------------------------------------------------------

// stderr is a pipe whose reader went away after one line: the run goes on and finishes.
TEST(Streams, BrokenStderrPipeDropsProgressOnly) {
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 20.0));
  const Result r = sh("\"$FORMSIM\" run s.yaml --out out 2>&1 | head -c 1 >/dev/null; sleep 0", dir);
  EXPECT_EQ(r.code, 0) << r.output;
  // The pipeline's status is head's; the run's own is in metrics.json.
  for (int i = 0; i < 100 && statusOf(dir / "out") != "complete"; ++i) std::this_thread::sleep_for(100ms);
  EXPECT_EQ(statusOf(dir / "out"), "complete");
  const std::string traj = readFile(dir / "out/trajectory.csv");
  ASSERT_FALSE(traj.empty());
  EXPECT_EQ(traj.back(), '\n');
  EXPECT_NE(traj.find("\n20,"), std::string::npos);  // the last step is there
}

// Descriptors 0, 1 and 2 closed at start: no progress text in any output file.
TEST(Streams, ClosedStandardDescriptorsKeepProgressOutOfTheFiles) {
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 2.0));
  const Result r = sh("\"$FORMSIM\" run s.yaml --out out <&- >&- 2>&-; echo rc=$?", dir);
  EXPECT_NE(r.output.find("rc=0"), std::string::npos) << r.output;
  for (const auto& e : fs::directory_iterator(dir / "out")) {
    EXPECT_EQ(readFile(e.path()).find("formsim:"), std::string::npos) << e.path();
  }
  EXPECT_EQ(statusOf(dir / "out"), "complete");
}

// ---- signals while ffmpeg runs -----------------------------------------------------------

// An "ffmpeg" that never reads its input: the pipe fills, then SIGINT ends the run within a
// few seconds (the write polls and sees the stop flag; ffmpeg gets its grace, then is killed).
TEST(Signals, InterruptWhileFfmpegBlocks) {
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 60.0));
  fs::create_directories(dir / "bin");
  writeFile(dir / "bin/ffmpeg", "#!/bin/sh\nexec sleep 1000\n");
  fs::permissions(dir / "bin/ffmpeg", fs::perms::owner_all);
  const char* path = std::getenv("PATH");
  ::setenv("PATH", ((dir / "bin").string() + ":" + (path ? path : "")).c_str(), 1);
  formsim::os::SpawnOptions o;
  o.out = formsim::os::Stream::null();
  o.err = formsim::os::Stream::null();
  formsim::os::Child run = formsim::os::spawn(
      FORMSIM_BIN, {"formsim", "run", (dir / "s.yaml").string(), "--quiet", "--video", "--out", (dir / "out").string()}, o);
  if (path) ::setenv("PATH", path, 1);
  std::this_thread::sleep_for(2s);  // the 1280x720 frames fill the pipe at once
  ASSERT_TRUE(run.running());
  const auto start = std::chrono::steady_clock::now();
  run.kill(SIGINT);
  std::optional<int> status;
  while (!(status = run.tryWait()) && std::chrono::steady_clock::now() - start < 30s) std::this_thread::sleep_for(50ms);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!status) run.kill(SIGKILL);
  ASSERT_TRUE(status) << "the run ignored SIGINT while ffmpeg did not read";
  // ffmpeg's grace (VideoEncoder::kStopGraceSeconds, 1 s), then it is killed: within 2 s.
  std::printf("stop time: run --video, ffmpeg not reading/SIGINT %.3f s\n", seconds);
  EXPECT_LT(seconds, std::chrono::duration<double>(formsim::test::kStopBound).count());
  // Interrupted: the files are written, then formsim re-raises SIGINT (128 + 2 for a shell).
  EXPECT_EQ(formsim::os::exitCode(*status), 128 + SIGINT);
  EXPECT_EQ(statusOf(dir / "out"), "interrupted");
}

// Ctrl-C as a terminal sends it: SIGINT to the whole process group. ffmpeg, in a group of its
// own, is not hit; formsim closes its input, ffmpeg finishes the file, the run says
// "interrupted" and the MP4 plays (ffprobe counts its frames).
TEST(Signals, CtrlCToTheGroupLeavesAPlayableVideo) {
  if (!have("ffmpeg") || !have("ffprobe")) GTEST_SKIP() << "ffmpeg or ffprobe is not installed";
  const fs::path dir = freshDir("d");
  writeFile(dir / "s.yaml", scenario("s", 600.0));
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setpgid(0, 0);  // a group of its own, as a shell makes for a foreground job
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(FORMSIM_BIN, "formsim", "run", (dir / "s.yaml").c_str(), "--quiet", "--video", "--size", "160x120", "--out",
            (dir / "out").c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  for (int i = 0; i < 200 && (!fs::exists(dir / "out/video.mp4") || fs::file_size(dir / "out/video.mp4") == 0); ++i)
    std::this_thread::sleep_for(50ms);
  std::this_thread::sleep_for(1500ms);  // some frames encoded
  ASSERT_EQ(::kill(-pid, SIGINT), 0);
  int status = 0;
  const auto start = std::chrono::steady_clock::now();
  while (::waitpid(pid, &status, WNOHANG) == 0 && std::chrono::steady_clock::now() - start < 30s)
    std::this_thread::sleep_for(50ms);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  std::printf("stop time: run --video, Ctrl-C to the group/SIGINT %.3f s\n", took.count());
  EXPECT_LT(took, formsim::test::kStopBound);
  // Ended by the re-raised SIGINT once the files and the video were finished.
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;
  EXPECT_EQ(statusOf(dir / "out"), "interrupted");
  const Result probe = sh("ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=codec_name,nb_read_frames "
                          "-of default=noprint_wrappers=1 out/video.mp4", dir);
  EXPECT_EQ(probe.code, 0) << probe.output;
  EXPECT_NE(probe.output.find("codec_name=h264"), std::string::npos) << probe.output;
  const auto at = probe.output.find("nb_read_frames=");
  ASSERT_NE(at, std::string::npos) << probe.output;
  EXPECT_GT(std::stoi(probe.output.substr(at + 15)), 0) << probe.output;
}

// Every command that runs many runs stops as a whole on SIGINT or SIGTERM (issue 26, "Signals
// in every command"): no more runs start, the running ones end as interrupted (sweep passes the
// signal on to its workers), the report says it is incomplete, no child is left, and the
// command ends by the signal. Sent to the formsim process alone, as `kill PID` would.
namespace {

// Processes whose command line mentions `needle` (the test's own folder): left-over workers.
int processesMentioning(const std::string& needle) {
  int n = 0;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "cmdline", std::ios::binary);
    std::string cmd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (cmd.find(needle) != std::string::npos && std::stoi(name) != ::getpid()) ++n;
  }
  return n;
}

struct Stopped {
  int status = 0;
  std::chrono::duration<double> took{};
};

// Issue 26: within 2 s (more in a sanitizer build, tests/common/stop_bound.hpp); the time is
// printed for the record (docs/security.md lists the measured stop times).
void expectStoppedInTime(const Stopped& s, const char* what) {
  std::printf("stop time: %s %.3f s\n", what, s.took.count());
  EXPECT_LT(s.took, formsim::test::kStopBound) << what << " took " << s.took.count() << " s to stop";
}

// Starts formsim with `args`, waits until `started` exists, sends `sig`, waits for the end.
Stopped stopWhileRunning(const std::vector<std::string>& args, const fs::path& started, int sig) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>("formsim"));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(FORMSIM_BIN, argv.data());
    ::_exit(127);
  }
  for (int i = 0; i < 600 && !fs::exists(started); ++i) std::this_thread::sleep_for(50ms);
  std::this_thread::sleep_for(300ms);
  ::kill(pid, sig);
  Stopped s;
  const auto t0 = std::chrono::steady_clock::now();
  while (::waitpid(pid, &s.status, WNOHANG) == 0 && std::chrono::steady_clock::now() - t0 < 60s)
    std::this_thread::sleep_for(20ms);
  s.took = std::chrono::steady_clock::now() - t0;
  if (s.took >= 60s) ::kill(pid, SIGKILL), ::waitpid(pid, &s.status, 0);
  return s;
}

}  // namespace

TEST(Signals, ChallengeStopsAsAWholeAndMarksItsTable) {
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig);
    const fs::path dir = freshDir(std::to_string(sig));
    fs::create_directories(dir / "challenge");
    writeFile(dir / "challenge/long.yaml", scenario("long", 50000.0));
    const Stopped s = stopWhileRunning({"challenge", "--scenarios", (dir / "challenge").string(), "--seeds", "20",
                                        "--jobs", "2", "--out", (dir / "out").string()},
                                       dir / "out/long/thesis_seed1/metrics.json", sig);
    expectStoppedInTime(s, sig == SIGINT ? "challenge/SIGINT" : "challenge/SIGTERM");
    EXPECT_TRUE(WIFSIGNALED(s.status) && WTERMSIG(s.status) == sig) << s.status;
    const std::string table = readFile(dir / "out/CHALLENGE.md");
    EXPECT_NE(table.find("**Interrupted** by"), std::string::npos) << table;
    EXPECT_EQ(statusOf(dir / "out/long/thesis_seed1"), "interrupted");
    EXPECT_FALSE(fs::exists(dir / "out/long/thesis_seed5"));  // no run started after the stop
  }
}

TEST(Signals, ReproduceStopsAsAWholeAndDecidesNoClaim) {
  const fs::path dir = freshDir("d");
  const Stopped s = stopWhileRunning({"reproduce", "--jobs", "1", "--challenge-seeds", "0", "--corner-starts", "2",
                                      "--out", (dir / "out").string()},
                                     dir / "out/fig4_2_graph_a/metrics.json", SIGTERM);
  expectStoppedInTime(s, "reproduce/SIGTERM");
  EXPECT_TRUE(WIFSIGNALED(s.status) && WTERMSIG(s.status) == SIGTERM) << s.status;
  const std::string report = readFile(dir / "out/REPORT.md");
  EXPECT_NE(report.find("interrupted"), std::string::npos) << report;
  EXPECT_NE(report.find("no claim is decided"), std::string::npos) << report;
  EXPECT_NE(report.find("not run"), std::string::npos) << report;
}

TEST(Signals, SweepPassesTheSignalToItsWorkersAndLeavesNone) {
  const fs::path dir = freshDir("d");
  writeFile(dir / "long.yaml", scenario("long", 50000.0));
  const Stopped s = stopWhileRunning({"sweep", (dir / "long.yaml").string(), "--seeds", "6", "--jobs", "2", "--out",
                                      (dir / "out").string()},
                                     dir / "out/runs/0_seed1/metrics.json", SIGTERM);
  expectStoppedInTime(s, "sweep/SIGTERM");
  EXPECT_TRUE(WIFSIGNALED(s.status) && WTERMSIG(s.status) == SIGTERM) << s.status;
  EXPECT_EQ(processesMentioning((dir / "out").string()), 0);
  EXPECT_EQ(statusOf(dir / "out/runs/0_seed1"), "interrupted");
  EXPECT_EQ(readFile(dir / "out/runs/0_seed1/exit_code"), "143\n");
  EXPECT_TRUE(fs::exists(dir / "out/summary.csv"));
  EXPECT_FALSE(fs::exists(dir / "out/runs/5_seed6/metrics.json"));  // never started
}

}  // namespace
