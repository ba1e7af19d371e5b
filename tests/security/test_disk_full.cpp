// A full disk in the middle of a run, as a user meets it (issue 26, docs/security.md "What
// formsim does under resource limits", **Disk**). A full tmpfs needs root, so `formsim run`
// runs in a child under setrlimit(RLIMIT_FSIZE) with SIGXFSZ ignored: each write past the
// limit gets EFBIG, as a write to a full disk gets ENOSPC, and formsim takes the same path for
// both (tools/sim/csv_writer.cpp, tools/sim/run.cpp writeLastMetrics). At several limits, so
// that the write that fails is a different file and a different step each time:
//  - every CSV ends with a newline and holds whole rows (as many fields as its header) and
//    whole steps (trajectory.csv: a row per robot for each time), and all end at one step;
//  - metrics.json parses and says "failed", naming the file and the cause;
//  - the exit code is 1 (a run that failed, docs/cli.md);
//  - no temporary file stays, every PNG under frames/ is whole, and a video.mp4 that stays
//    has its index (a cut MP4 is removed).

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/common/files.hpp"

namespace fs = std::filesystem;

namespace {

fs::path workDir(const std::string& tag) { return formsim::test::caseDir("formsim_disk_full", tag); }

using formsim::test::readFile;

/// `formsim run SCENARIO --out OUT --quiet` with every file it writes limited to `limit`
/// bytes (SIGXFSZ ignored: the writes fail with EFBIG instead of killing it). Its stderr goes
/// to `err` (a short text, under any limit used here). Returns the exit code, or -signal.
int runLimited(const fs::path& scenario, const fs::path& out, rlim_t limit, const fs::path& err) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 2);
      ::close(fd);
    }
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, 1);
    ::signal(SIGXFSZ, SIG_IGN);  // ignored dispositions survive exec: formsim and ffmpeg get EFBIG
    const rlimit rl{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &rl);
    ::execl(FORMSIM_BIN, FORMSIM_BIN, "run", scenario.c_str(), "--out", out.c_str(), "--quiet",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

/// Whole rows only: ends with '\n' (or is empty), every row has the header's field count.
/// Returns the data rows.
std::vector<std::string> wholeRows(const fs::path& csv) {
  const std::string text = readFile(csv);
  std::vector<std::string> rows;
  if (text.empty()) return rows;
  EXPECT_EQ(text.back(), '\n') << csv << " ends inside a row";
  std::istringstream in(text);
  std::string line, header;
  std::getline(in, header);
  const auto fields = std::count(header.begin(), header.end(), ',');
  while (std::getline(in, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), fields) << csv << ": a cut row: " << line;
    rows.push_back(line);
  }
  return rows;
}

/// Checks the folder after a run that met the limit; returns metrics.json's message.
std::string checkFolder(const fs::path& out, int robots, int code, const std::string& err) {
  EXPECT_EQ(code, 1) << "a run that failed exits 1; stderr: " << err;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_NE(name[0], '.') << "a temporary file stayed: " << e.path();
    if (e.path().extension() == ".csv") wholeRows(e.path());
    if (e.path().extension() == ".png") {
      const std::string png = readFile(e.path());
      // A PNG ends with its IEND chunk (length 0, "IEND", CRC AE 42 60 82).
      EXPECT_TRUE(png.size() > 12 && png.compare(png.size() - 8, 4, "IEND") == 0) << "a cut PNG: " << e.path();
    }
    if (name == "video.mp4") {
      EXPECT_NE(readFile(e.path()).find("moov"), std::string::npos) << "a cut MP4 (no index) stayed: " << e.path();
    }
  }
  // trajectory.csv: whole steps, a row per robot for each time, in order.
  const std::vector<std::string> rows = wholeRows(out / "trajectory.csv");
  EXPECT_EQ(rows.size() % static_cast<std::size_t>(robots), 0u) << "trajectory.csv ends inside a step";
  for (std::size_t i = 0; i + 1 < rows.size(); i += static_cast<std::size_t>(robots)) {
    const std::string t = rows[i].substr(0, rows[i].find(','));
    for (int r = 1; r < robots && i + r < rows.size(); ++r)
      EXPECT_EQ(rows[i + r].substr(0, rows[i + r].find(',')), t) << "a step of trajectory.csv is cut";
  }
  // Every file with rows at every recorded step ends at the same step: the readers refuse a
  // folder whose leader.csv ends before its trajectory.csv.
  auto lastTime = [](const std::vector<std::string>& r) { return r.empty() ? std::string() : r.back().substr(0, r.back().find(',')); };
  const std::string t_end = lastTime(rows);
  for (const char* name : {"leader.csv", "series.csv", "rays.csv"}) {
    if (fs::exists(out / name)) {
      EXPECT_EQ(lastTime(wholeRows(out / name)), t_end) << name << " ends at another step";
    }
  }
  const std::string text = readFile(out / "metrics.json");
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "metrics.json does not parse: " << e.what() << "\n" << text.substr(0, 300);
    return {};
  }
  EXPECT_EQ(m.value("status", ""), "failed") << text.substr(0, 600);
  EXPECT_EQ(m.value("complete", true), false);
  const std::string message = m.value("message", "");
  // The cause, as a CSV writer names it or as the atomic write of metrics.json does.
  EXPECT_TRUE(message.find("the file size limit (ulimit -f) was reached") != std::string::npos ||
              message.find("File too large") != std::string::npos)
      << message;
  return message;
}

constexpr int kRobots = 5;

fs::path scenario(const fs::path& dir, const std::string& extra) {
  const fs::path s = dir / "disk.yaml";
  std::ofstream(s) << "name: disk\nrobots: {count: " << kRobots
                   << ", start: {random: {region: [[-3, -3], [0, 3]]}}}\nformation: {shape: line, spacing: 1}\ncontroller: {type: potential}\n"
                      "leader: {position: [2, 0]}\nsim: {dt: 0.02, duration: 30}\n"
                   << extra;
  return s;
}

}  // namespace

// The CSV files alone: the limit is met by trajectory.csv (the largest), at a different step
// for each limit; or, at the largest limit, by the full metrics.json after a whole run.
TEST(DiskFull, EveryCsvEndsWithWholeStepsAndMetricsSaysWhy) {
  const fs::path dir = workDir("csv");
  const fs::path s = scenario(dir, "output: {sensing: true}\n");
  int named_csv = 0;
  // The writers buffer 1 MiB: below it the first write fails, above it a later one.
  for (const rlim_t limit : {rlim_t{6000}, rlim_t{200000}, rlim_t{1500000}, rlim_t{3000000}}) {
    const fs::path out = dir / ("out_" + std::to_string(limit));
    const int code = runLimited(s, out, limit, dir / "err.txt");
    const std::string err = readFile(dir / "err.txt");
    SCOPED_TRACE("limit " + std::to_string(limit) + " bytes; stderr: " + err);
    const std::string message = checkFolder(out, kRobots, code, err);
    if (message.find(".csv at step ") != std::string::npos) {
      ++named_csv;
      EXPECT_NE(message.find(": the file ends at the last whole step"), std::string::npos) << message;
    } else {
      EXPECT_NE(message.find("metrics.json"), std::string::npos) << message;
    }
    EXPECT_NE(err.find("formsim: run failed"), std::string::npos) << err;
  }
  EXPECT_GE(named_csv, 3) << "the limits were meant to stop the run inside trajectory.csv";
}

// 150 robots that touch often: the full metrics.json (contacts, an offset per robot: 108 KB)
// is longer than the limit, while every CSV fits (trajectory.csv at t = 0 and 20 s only), so the run
// completes and the short document replaces the reserved "running" one in place: "failed",
// and that the run had completed.
TEST(DiskFull, MetricsLongerThanTheLimitIsReplacedInPlace) {
  const fs::path dir = workDir("inplace");
  const fs::path s = dir / "many.yaml";
  std::ofstream(s) << "name: many\nrobots: {count: 150, start: {random: {region: [[-30, -30], [0, 30]]}}}\n"
                      "formation: {shape: line, spacing: 1}\ncontroller: {type: potential}\n"
                      "leader: {position: [2, 0]}\nsim: {dt: 0.02, duration: 20}\noutput: {trajectory_every: 1000}\n";
  const fs::path out = dir / "out";
  const int code = runLimited(s, out, 80000, dir / "err.txt");
  const std::string err = readFile(dir / "err.txt");
  const std::string message = checkFolder(out, 150, code, err);
  EXPECT_NE(message.find("metrics.json: File too large (the full document did not fit; the run had completed)"),
            std::string::npos)
      << message;
  EXPECT_LE(readFile(out / "metrics.json").size(), 4096u);
}

// The room metrics.json keeps is 4 KiB: below it not even the "running" document can be
// written, and the run stops before anything else, with a message naming metrics.json.
TEST(DiskFull, BelowTheRoomOfMetricsNothingStarts) {
  const fs::path dir = workDir("tiny");
  const fs::path out = dir / "out";
  const int code = runLimited(scenario(dir, ""), out, 2000, dir / "err.txt");
  const std::string err = readFile(dir / "err.txt");
  EXPECT_EQ(code, 1) << err;
  EXPECT_NE(err.find("metrics.json: File too large"), std::string::npos) << err;
  for (const auto& e : fs::recursive_directory_iterator(out)) ADD_FAILURE() << "left behind: " << e.path();
}

// Frames and video: a PNG or an MP4 that met the limit is not left under its final name.
TEST(DiskFull, FramesAndVideoAreWholeOrAbsent) {
  const fs::path dir = workDir("frames");
  const bool ffmpeg = std::system("command -v ffmpeg >/dev/null 2>&1") == 0;
  const fs::path s = scenario(dir, std::string("output: {frames: true, fps: 5, size: [320, 180]") +
                                       (ffmpeg ? ", video: true" : "") + "}\n");
  // 5000: a PNG (7.5 KB) does not fit, the first frame fails; 9000 and up: trajectory.csv, the
  // full metrics.json, the MP4 (removed when cut) meet it.
  for (const rlim_t limit : {rlim_t{5000}, rlim_t{9000}, rlim_t{40000}, rlim_t{150000}}) {
    const fs::path out = dir / ("out_" + std::to_string(limit));
    const int code = runLimited(s, out, limit, dir / "err.txt");
    const std::string err = readFile(dir / "err.txt");
    SCOPED_TRACE("limit " + std::to_string(limit) + " bytes; stderr: " + err);
    checkFolder(out, kRobots, code, err);
  }
}
