// Fuzz target for the scenario loader (GitHub issue 7): the bytes are a scenario file, read
// by loadScenarioString; the same text is read again with a few --set overrides derived
// from it. ScenarioError is the loader's one way to reject input: any other exception, a
// crash, a hang or a sanitizer report is a finding.
//
// Built twice (tests/fuzz/CMakeLists.txt): with libFuzzer (clang, tools/fuzz.sh) and, in the
// normal build, with fuzz_regression_main.cpp, which feeds the saved findings and the seed
// corpus through this same function as a CTest test.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "scenario/loader.hpp"

namespace {

// Keys whose values the loader range-checks or uses to size things: the overrides below
// aim at them so that the fuzzer reaches the validation of each from any seed.
constexpr const char* kKeys[] = {
    "robots.count",       "robots.start.0",        "robots.start",         "sim.dt",
    "sim.duration",       "controller.k_vl",       "controller.type",      "controller.saturation",
    "formation.shape",    "formation.spacing",     "formation.neighbors",  "leader.path.1",
    "leader.speed",       "obstacles.0",           "obstacles.0.polygon",  "robot.sensor.rays",
    "robot.handle_length", "output.size",          "output.trajectory_every", "expect.formation_error.final",
    "seed",               "robots.random",         "robot.mass",           "name",
};
constexpr std::size_t kKeyCount = sizeof(kKeys) / sizeof(kKeys[0]);

/// Up to three "KEY=VALUE" strings from the input: every line that contains '=' (so the
/// fuzzer can write its own overrides, malformed ones included), then one fixed key set to
/// the input's first line. Deterministic in the input.
std::vector<std::string> overridesFrom(std::string_view text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size() && out.size() < 2) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    if (line.find('=') != std::string_view::npos) out.emplace_back(line);
    start = end + 1;
  }
  const std::string_view first = text.substr(0, std::min(text.find('\n'), text.size()));
  std::uint32_t h = 2166136261u;  // FNV-1a of the text picks the key
  for (unsigned char c : text) h = (h ^ c) * 16777619u;
  out.push_back(std::string(kKeys[h % kKeyCount]) + "=" + std::string(first));
  return out;
}

void loadOnce(const std::string& text, const formsim::LoadOptions& options) {
  try {
    (void)formsim::loadScenarioString(text, "fuzz.yaml", options);
  } catch (const formsim::ScenarioError&) {
    // Rejected input, with a message: the expected outcome for most inputs.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_scenario: finding: %s escaped the loader: %s\n", typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz_scenario: finding: a non-std exception escaped the loader\n");
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  loadOnce(text, {});
  formsim::LoadOptions with_overrides;
  with_overrides.overrides = overridesFrom(text);
  loadOnce(text, with_overrides);
  return 0;
}
