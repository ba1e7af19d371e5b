// The formsim command line: exit codes and messages for bad input, as a user sees them.

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/common/shell.hpp"

namespace fs = std::filesystem;

namespace {

using Result = formsim::test::ShellResult;

Result runFormsim(const std::string& args) { return formsim::test::shell(std::string(FORMSIM_BIN) + " " + args); }

std::string expectedError(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  const std::string tag = "# expect-error: ";
  while (std::getline(in, line)) {
    if (line.rfind(tag, 0) == 0) return line.substr(tag.size());
  }
  return {};
}

std::vector<fs::path> badFiles() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(FORMSIM_TEST_DATA_DIR) / "scenarios_bad")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

class BadScenario : public ::testing::TestWithParam<fs::path> {};

TEST_P(BadScenario, ValidateExitsTwoWithTheDocumentedMessage) {
  const fs::path file = GetParam();
  const std::string expected = expectedError(file);
  ASSERT_FALSE(expected.empty()) << file << " has no '# expect-error:' line";
  const Result r = runFormsim("validate " + file.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(expected), std::string::npos) << "expected: " << expected << "\nfound: " << r.output;
}

TEST_P(BadScenario, RunExitsTwoAndWritesNothing) {
  const fs::path file = GetParam();
  const fs::path out = fs::temp_directory_path() / ("formsim_cli_bad_" + file.stem().string());
  fs::remove_all(out);
  const Result r = runFormsim("run " + file.string() + " --quiet --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a rejected scenario must not create its output directory";
}

INSTANTIATE_TEST_SUITE_P(AllFiles, BadScenario, ::testing::ValuesIn(badFiles()),
                         [](const ::testing::TestParamInfo<fs::path>& info) {
                           std::string name = info.param.stem().string();
                           std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
                           return name;
                         });

TEST(Cli, GoodScenarioValidates) {
  const Result r = runFormsim("validate " + (fs::path(FORMSIM_TEST_DATA_DIR) / "scenarios_good" / "minimal.yaml").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("valid"), std::string::npos);
}

TEST(Cli, BadArgumentsExitTwo) {
  const std::string good = (fs::path(FORMSIM_TEST_DATA_DIR) / "scenarios_good" / "minimal.yaml").string();
  EXPECT_EQ(runFormsim("").code, 2);
  EXPECT_EQ(runFormsim("frobnicate").code, 2);
  EXPECT_EQ(runFormsim("run " + good).code, 2);  // --out missing
  EXPECT_EQ(runFormsim("run " + good + " --out /tmp/formsim_cli_x --size 12x").code, 2);
  EXPECT_EQ(runFormsim("run " + good + " --out /tmp/formsim_cli_x --fps abc").code, 2);
  EXPECT_EQ(runFormsim("run " + good + " --out /tmp/formsim_cli_x --seed -3").code, 2);
  EXPECT_EQ(runFormsim("validate /nonexistent/scenario.yaml").code, 2);
  const Result typo = runFormsim("validate " + good + " --set controller.k_VL=0.1");
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.output.find("did you mean 'k_vl'"), std::string::npos) << typo.output;
  EXPECT_EQ(runFormsim("run " + good + " --out /tmp/formsim_cli_x --fps 0").code, 2);
  EXPECT_EQ(runFormsim("--help").code, 0);
}

// ---- issue 16: validate everything before writing anything; no abort, ever ---------------

namespace {

const std::string kMinimal = (fs::path(FORMSIM_TEST_DATA_DIR) / "scenarios_good" / "minimal.yaml").string();

/// Every file of a folder (relative path, contents) and every folder in it, to compare a
/// folder before and after a command byte for byte.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (e.is_directory()) {
      out[rel + "/"] = "";
    } else {
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      out[rel] = s.str();
    }
  }
  return out;
}

/// A folder holding the outputs of an earlier run (stand-ins with known bytes).
fs::path earlierRun(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("formsim_cli_untouched_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {"metrics.json", "trajectory.csv", "leader.csv", "series.csv", "scenario.json", "video.mp4"})
    std::ofstream(dir / f) << "earlier " << f << "\n";
  return dir;
}

/// Runs `args` (with OUT replaced by the folder) and checks: exit 2, `message` in the output,
/// the folder byte-for-byte as it was.
void refusedAndUntouched(const std::string& name, const std::string& args, const std::string& message,
                         const std::function<void(const fs::path&)>& prepare = {}) {
  const fs::path dir = earlierRun(name);
  if (prepare) prepare(dir);
  const auto before = snapshot(dir);
  std::string command = args;
  for (std::size_t at; (at = command.find("OUT")) != std::string::npos;) command.replace(at, 3, dir.string());
  const Result r = runFormsim(command);
  EXPECT_EQ(r.code, 2) << command << "\n" << r.output;
  EXPECT_NE(r.output.find("formsim: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << "expected: " << message << "\nfound: " << r.output;
  EXPECT_EQ(snapshot(dir), before) << command << ": the folder changed";
  fs::remove_all(dir);
}

}  // namespace

TEST(CliUntouched, MissingFfmpegForVideo) {
  // The binary is named by its path; PATH holds no ffmpeg.
  const std::string bin = FORMSIM_BIN;
  const fs::path dir = earlierRun("ffmpeg");
  const auto before = snapshot(dir);
  const std::string cmd = "env PATH=/nonexistent " + bin + " run " + kMinimal + " --quiet --video --out " + dir.string() + " 2>&1";
  std::FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = pclose(pipe);
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 2) << out;
  EXPECT_NE(out.find("needs the ffmpeg program"), std::string::npos) << out;
  EXPECT_EQ(snapshot(dir), before);
  fs::remove_all(dir);
}

TEST(CliUntouched, FramesPathIsAFile) {
  refusedAndUntouched("frames_file", "run " + kMinimal + " --quiet --frames --out OUT", "is in the way: it is a file",
                      [](const fs::path& dir) { std::ofstream(dir / "frames") << "a file\n"; });
}

TEST(CliUntouched, OutputFileIsAFolder) {
  refusedAndUntouched("metrics_dir", "run " + kMinimal + " --quiet --out OUT", "is in the way: it is a folder",
                      [](const fs::path& dir) {
                        fs::remove(dir / "metrics.json");
                        fs::create_directory(dir / "metrics.json");
                      });
}

TEST(CliUntouched, OutIsAFileOrBelowOne) {
  refusedAndUntouched("out_file", "run " + kMinimal + " --quiet --out OUT/metrics.json", "is not a directory");
  refusedAndUntouched("below_file", "run " + kMinimal + " --quiet --out OUT/metrics.json/sub", "Not a directory");
}

TEST(CliUntouched, ScenarioCountsThatOverflow) {
  refusedAndUntouched("steps", "run " + kMinimal + " --quiet --set sim.duration=1e300 --out OUT",
                      "sim.duration: expected at most 1000000000 steps");
  refusedAndUntouched("frames", "run " + kMinimal + " --quiet --frames --speedup 1e-12 --out OUT",
                      "output.speedup: expected at most 10000000 frames");
  refusedAndUntouched("box", "run " + kMinimal + " --quiet --set 'obstacles=[{box: {center: [0, 0], size: [1, 1], angle: 3e38}}]' --out OUT",
                      "obstacles.0.box.angle: expected a number in [-6.283185307, 6.283185307], found 3e38");
}

TEST(CliUntouched, SeedBeyondUint64IsARangeErrorNotAClamp) {
  refusedAndUntouched("seed", "run " + kMinimal + " --quiet --seed 18446744073709551616 --out OUT",
                      "--seed: expected an integer in 0..18446744073709551615, found '18446744073709551616'");
  refusedAndUntouched("seed_neg", "run " + kMinimal + " --quiet --seed -1 --out OUT",
                      "--seed: expected an integer in 0..18446744073709551615, found '-1'");
  const Result top = runFormsim("validate " + kMinimal + " --seed 18446744073709551615");
  EXPECT_EQ(top.code, 0) << top.output;
}

TEST(CliUntouched, TagsAndNonUtf8FromTheCommandLine) {
  refusedAndUntouched("tag", "run " + kMinimal + " --quiet --set 'sim.dt=!!str 0.01' --out OUT",
                      "YAML tags are not accepted, found '!!str'");
  refusedAndUntouched("utf8", "run " + kMinimal + " --quiet --set \"$(printf 'name=caf\\351')\" --out OUT",
                      "bytes that are not UTF-8");
}

TEST(CliNoAbort, EndlessFileIsRefusedWithTheLimit) {
  const Result r = runFormsim("validate /dev/zero");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("formsim: /dev/zero: the file is larger than 16777216 bytes (16 MiB)"), std::string::npos)
      << r.output;
}

TEST(CliNoAbort, BenchJsonOnAFullDiskFails) {
  const Result r = runFormsim("bench --robots 1 --threads 1 --steps 1 --warmup 0 --repeats 1 --no-render --no-memory "
                           "--json /dev/full");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("formsim: bench: cannot write /dev/full: No space left on device"), std::string::npos)
      << r.output;
}

TEST(CliNoAbort, SweepFailuresAreExitCodesWithMessages) {
  const fs::path dir = fs::temp_directory_path() / "formsim_cli_sweep_noabort";
  fs::remove_all(dir);
  // --emit-jobs into a folder that does not exist: the write fails after the plan.
  Result r = runFormsim("sweep " + kMinimal + " --quiet --out " + dir.string() + " --emit-jobs " +
                     (dir / "missing" / "jobs.txt").string());
  EXPECT_TRUE(r.code == 1 || r.code == 2) << r.output;
  EXPECT_EQ(r.output.find("terminate"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("formsim: sweep: cannot"), std::string::npos) << r.output;
  // --collect of a folder from elsewhere: a sweep.json and a metrics.json of odd types.
  fs::create_directories(dir / "runs" / "a");
  std::ofstream(dir / "sweep.json") << R"({"scenario": "x.yaml", "axes": [], "runs": [{"index": 0, "name": "a", "values": [], "seed": 1}]})";
  std::ofstream(dir / "runs" / "a" / "metrics.json") << R"({"status": 5, "collisions": "many"})";
  r = runFormsim("sweep --quiet --collect " + dir.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("terminate"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// --collect of a stranger's sweep folder (issue 26, "Stranger's folders"): a run folder that
// is a link, a metrics.json that is a FIFO or a link to /dev/zero, and a status that holds a
// newline. No read follows a link or blocks, nothing is read without bound, and summary.csv
// keeps one row per run.
TEST(CliNoAbort, SweepCollectReadsOnlyTheFoldersOwnRegularFiles) {
  const fs::path dir = fs::temp_directory_path() / "formsim_cli_sweep_stranger";
  const fs::path elsewhere = fs::temp_directory_path() / "formsim_cli_sweep_elsewhere";
  fs::remove_all(dir);
  fs::remove_all(elsewhere);
  fs::create_directories(elsewhere);
  std::ofstream(elsewhere / "metrics.json") << R"({"status": "complete", "secret": "SECRET"})";
  std::string runs_json;
  const std::vector<std::string> names = {"linked", "fifo", "zero", "forged", "missing"};
  for (std::size_t i = 0; i < names.size(); ++i)
    runs_json += std::string(i ? ", " : "") + R"({"index": )" + std::to_string(i) + R"(, "name": ")" + names[i] +
                 R"(", "values": [], "seed": 1})";
  fs::create_directories(dir / "runs");
  std::ofstream(dir / "sweep.json") << R"({"scenario": "x.yaml", "axes": [], "runs": [)" + runs_json + "]}";
  fs::create_directory_symlink(elsewhere, dir / "runs" / "linked");
  fs::create_directories(dir / "runs" / "fifo");
  ASSERT_EQ(::mkfifo((dir / "runs" / "fifo" / "metrics.json").c_str(), 0644), 0);
  fs::create_directories(dir / "runs" / "zero");
  fs::create_symlink("/dev/zero", dir / "runs" / "zero" / "metrics.json");
  fs::create_directories(dir / "runs" / "forged");
  std::ofstream(dir / "runs" / "forged" / "metrics.json") << R"({"status": "complete\n99,1,2,complete,0,0", "collisions": {}})";
  const Result r = formsim::test::shell("timeout 20 " + std::string(FORMSIM_BIN) + " sweep --collect " + dir.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("run linked left out: " + (dir / "runs" / "linked").string() + " is a symbolic link"),
            std::string::npos) << r.output;
  EXPECT_NE(r.output.find("a named pipe (FIFO), not a regular file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("zero/metrics.json is a symbolic link"), std::string::npos) << r.output;
  std::ifstream in(dir / "summary.csv");
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  // The header, then five rows: the forged status is one quoted field that spans two lines.
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_NE(lines[1].find(",unreadable,"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find(",unreadable,"), std::string::npos) << lines[2];
  EXPECT_NE(lines[3].find(",unreadable,"), std::string::npos) << lines[3];
  EXPECT_NE(lines[4].find(",\"complete"), std::string::npos) << lines[4];
  EXPECT_EQ(lines[5].rfind("99,1,2,complete,0,0\",", 0), 0u) << lines[5];
  EXPECT_EQ(lines[6].rfind("4,", 0), 0u) << lines[6];
  EXPECT_EQ(r.output.find("SECRET"), std::string::npos) << r.output;
  fs::remove_all(dir);
  fs::remove_all(elsewhere);
}

TEST(CliExact, FpsAndSpeedupReachTheScenarioUnrounded) {
  const fs::path dir = fs::temp_directory_path() / "formsim_cli_exact_fps";
  fs::remove_all(dir);
  const Result r = runFormsim("run " + kMinimal + " --quiet --set sim.duration=0.05 --fps 29.97002997002997 --speedup 0.0000001234 --out " +
                           dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(dir / "scenario.json");
  std::ostringstream s;
  s << in.rdbuf();
  // nlohmann writes the shortest text that reads back to the same double.
  EXPECT_NE(s.str().find("\"fps\": 29.97002997002997"), std::string::npos) << s.str();
  EXPECT_NE(s.str().find("\"speedup\": 1.234e-07"), std::string::npos) << s.str();
  fs::remove_all(dir);
}

// ---- issue 14: expect: names a metric that exists; warnings on stderr and in metrics.json --

TEST(CliUntouched, ExpectNamingAnUnknownMetricIsRefusedBeforeTheRun) {
  const std::string bad = (fs::path(FORMSIM_TEST_DATA_DIR) / "scenarios_bad" / "expect_unknown_metric.yaml").string();
  refusedAndUntouched("expect_file", "run " + bad + " --quiet --out OUT",
                      "expect_unknown_metric.yaml:10:25: expect.formation_eror.final: no metric 'formation_eror.final' "
                      "in metrics.json; did you mean 'formation_error.final'?");
  // From an override too: the check is the loader's, whatever brought the key.
  refusedAndUntouched("expect_set", "run " + kMinimal + " --quiet --out OUT --set 'expect={min_robot_distanse: {min: 1}}'",
                      "no metric 'min_robot_distanse' in metrics.json; did you mean 'min_robot_distance'?");
  const Result v = runFormsim("validate " + kMinimal + " --set 'expect={procrustes_eror.final: {max: 0.1}}'");
  EXPECT_EQ(v.code, 2) << v.output;
  EXPECT_NE(v.output.find("did you mean 'procrustes_error.final'?"), std::string::npos) << v.output;
  EXPECT_EQ(v.output.find("valid ("), std::string::npos) << v.output;
}

TEST(Cli, ExpectOnABooleanMetricComparesOneOrZero) {
  const fs::path dir = fs::temp_directory_path() / "formsim_cli_expect_boolean";
  fs::remove_all(dir);
  // Six robots already around a fixed leader form in the 60 s: complete is 1.
  const Result ok = runFormsim("run " + kMinimal + " --out " + dir.string() + " --set 'expect={complete: 1}'");
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("pass  complete = 1  (measured true)"), std::string::npos) << ok.output;
  const Result no = runFormsim("run " + kMinimal + " --force --out " + dir.string() + " --set 'expect={complete: 0}'");
  EXPECT_EQ(no.code, 3) << no.output;
  fs::remove_all(dir);
}

TEST(Cli, WarningsGoToStderrAndIntoMetricsJson) {
  const fs::path dir = fs::temp_directory_path() / "formsim_cli_warnings";
  fs::remove_all(dir);
  const std::string yaml = (fs::temp_directory_path() / "formsim_cli_warnings.yaml").string();
  {
    std::ofstream f(yaml);
    f << "name: warned\nseed: 7\nsim: {duration: 2}\nrobots:\n  count: 2\n  start: [[0, 0, 0], [0, 3, 0]]\n"
      << "formation: {shape: line, spacing: 3}\ncontroller: {type: potential}\n"
      << "leader: {path: [[0, 0], [10, 0]], speed: 1}\n";
  }
  const std::string seed = "seed 7 cannot change anything: the starts are explicit and robot.sensor.noise is 0, so every "
                           "seed gives the same run";
  const std::string duration = "sim.duration 2 s ends before the leader reaches the end of its path (at 10 s: start_time "
                               "0 s + 10 m at 1 m/s); it stops 8 m short";
  const Result v = runFormsim("validate " + yaml);
  EXPECT_EQ(v.code, 0) << v.output;  // warnings, not errors
  EXPECT_NE(v.output.find("formsim: warning: " + yaml + ": " + seed), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("formsim: warning: " + yaml + ": " + duration), std::string::npos) << v.output;
  const Result r = runFormsim("run " + yaml + " --quiet --out " + dir.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("formsim: warning: " + yaml + ": " + seed), std::string::npos) << r.output;
  std::ifstream in(dir / "metrics.json");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_NE(s.str().find("\"warnings\": [\n    \"" + seed + "\",\n    \"" + duration + "\"\n  ]"), std::string::npos)
      << s.str();
  fs::remove_all(dir);
  fs::remove(yaml);
}
