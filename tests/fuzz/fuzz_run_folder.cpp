// Fuzz target for the readers of a run folder from a stranger (issue 26): the bytes are split
// at '\0' into the files of a folder, which is written afresh into a temporary folder, and every
// reader that a command uses on such a folder reads it in-process:
//   formsim plot            readRun (scenario.json, metrics.json, trajectory/leader/series.csv)
//   formsim render          openRecordedRun, StepReader and PointReader (sensed.csv, rays.csv;
//                           places.csv through openRecordedRun), without drawing a frame
//   formsim view            view::readViewData (everything the page packs), without the page
//   formsim rerun           run.json as rerun reads it (readTextFile, JSON without exceptions)
//   formsim sweep --collect collectSweep on a sweep folder whose one run is this folder
// '\0' never occurs in a file formsim writes (CSV of numbers, JSON), so it separates files
// without escaping. RunReadError is how the readers reject a folder; collectSweep reports by its
// exit code. Any other exception, an abort, a crash, a hang, a leak or a sanitizer report is a
// finding. Nothing is drawn, simulated or run (no GL, no gnuplot): one input takes milliseconds.
//
// Built twice (tests/fuzz/CMakeLists.txt): with libFuzzer (clang, tools/fuzz.sh) and, in the
// normal build, with fuzz_regression_main.cpp over tests/fuzz/regressions_folder/.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <typeinfo>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/sweep.hpp"
#include "cli/text_file.hpp"
#include "plot/error.hpp"
#include "plot/run_reader.hpp"
#include "replay/recorded_run.hpp"
#include "view/view_data.hpp"

namespace {

namespace fs = std::filesystem;

/// The files of the input, in the order of its '\0'-separated parts. Parts beyond the input's
/// last are absent files; a part that is exactly "\x01" is an absent file too, so that the
/// fuzzer can leave out a file in the middle (a run without series.csv but with sensed.csv).
/// sweep.json and exit_code belong to the sweep folder around the run (collectSweep).
constexpr const char* kFiles[] = {
    "scenario.json", "metrics.json", "trajectory.csv", "leader.csv", "series.csv", "sensed.csv",
    "rays.csv",      "places.csv",   "run.json",       "exit_code",  "sweep.json",
};
constexpr std::size_t kFileCount = sizeof(kFiles) / sizeof(kFiles[0]);

/// The sweep.json written when the input has none: one run, named like the run folder, so
/// that collectSweep reaches the run's metrics.json and exit_code from any seed.
constexpr const char* kDefaultSweepJson =
    R"({"scenario": "s.yaml", "axes": [], "runs": [{"index": 0, "name": "run", "values": [], "seed": 1}]})";

/// The temporary sweep folder (ROOT, with the run folder ROOT/runs/run), one per process,
/// emptied before each input and removed when the process ends.
struct TempFolder {
  std::string root;
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
};

const std::string& rootFolder() {
  static const TempFolder folder{[] {
    // gnuplot is looked up on PATH by collectSweep (summary.png): with none found it is not
    // started, so an input never forks a program and costs milliseconds.
    ::setenv("PATH", "", 1);
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/formsim_fuzz_folder_XXXXXX";
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    if (!::mkdtemp(buf.data())) std::abort();
    return std::string(buf.data());
  }()};
  return folder.root;
}

void writeFile(const fs::path& path, const std::string& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (!bytes.empty()) std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

[[noreturn]] void finding(const char* reader, const char* what) {
  std::fprintf(stderr, "fuzz_run_folder: finding: %s: %s\n", reader, what);
  std::abort();
}

/// Calls `read`; a RunReadError is the reader's rejection of the folder, anything else a finding.
template <typename F>
void readOnce(const char* reader, F&& read) {
  try {
    read();
  } catch (const formsim::RunReadError&) {
    // A rejected folder, with a message naming the file: the expected outcome for most inputs.
  } catch (const std::exception& e) {
    const std::string what = std::string(typeid(e).name()) + " escaped: " + e.what();
    finding(reader, what.c_str());
  } catch (...) {
    finding(reader, "a non-std exception escaped");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  for (std::size_t start = 0; start <= input.size() && parts.size() < kFileCount;) {
    std::size_t end = input.find('\0', start);
    if (end == std::string::npos) end = input.size();
    parts.push_back(input.substr(start, end - start));
    start = end + 1;
  }

  const fs::path root = rootFolder();
  const fs::path run = root / "runs" / "run";
  // Every input sees only its own files: collectSweep leaves summaries behind.
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(root, ec)) fs::remove_all(entry.path(), ec);
  fs::create_directories(run, ec);
  if (ec) std::abort();
  bool has_sweep_json = false;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (parts[k] == "\x01") continue;
    const std::string name = kFiles[k];
    if (name == "sweep.json") has_sweep_json = true;
    writeFile((name == "sweep.json" ? root : run) / name, parts[k]);
  }
  if (!has_sweep_json) writeFile(root / "sweep.json", kDefaultSweepJson);
  const std::string dir = run.string();

  // formsim plot (a few samples: decimation is exercised, memory stays small).
  readOnce("readRun", [&] { (void)formsim::readRun(dir, 16); });

  // formsim render: the folder, then every step with the points of its time, as renderRecordedRun
  // reads them.
  readOnce("openRecordedRun", [&] {
    const formsim::RecordedRun recorded = formsim::openRecordedRun(dir);
    const int count = recorded.setup.count;
    formsim::StepReader steps(recorded);
    std::vector<formsim::PointReader> points;
    if (recorded.has_sensed) points.emplace_back(dir, "sensed.csv", count);
    if (recorded.has_rays) points.emplace_back(dir, "rays.csv", count);
    formsim::RecordedStep step;
    std::vector<std::pair<int, formsim::Vec2>> at;
    while (steps.next(step))
      for (formsim::PointReader& p : points) p.at(step.t, at);
    for (formsim::PointReader& p : points) (void)p.skipAll();
  });

  // formsim view (small limits: the packing's decimation and the point limit are reached).
  readOnce("readViewData", [&] {
    formsim::view::ViewLimits limits;
    limits.max_poses = 4096;
    limits.max_series = 64;
    limits.max_points = 256;
    (void)formsim::view::readViewData(dir, limits);
  });

  // formsim rerun: the version line of run.json (madeBy in cli/rerun.cpp). Running resolved.yaml
  // is the scenario loader's (fuzz_scenario) and a simulation's business, not a reader's.
  readOnce("run.json", [&] {
    const nlohmann::json j = nlohmann::json::parse(formsim::readTextFile(dir + "/run.json", formsim::kMaxRunJsonBytes),
                                                   nullptr, /*allow_exceptions=*/false);
    if (j.is_object() && j.contains("formsim_version") && j["formsim_version"].is_string())
      (void)j["formsim_version"].get<std::string>();
  });

  // formsim sweep --collect: returns 0 or 2 (1: an exception it caught, e.g. out of memory).
  const int code = formsim::collectSweep(root.string(), /*quiet=*/true);
  if (code != 0 && code != 2) {
    const std::string what = "returned " + std::to_string(code);
    finding("collectSweep", what.c_str());
  }
  return 0;
}
