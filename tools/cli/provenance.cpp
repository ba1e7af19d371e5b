#include "cli/provenance.hpp"

#include <nlohmann/json.hpp>

#include "cli/version.hpp"
#include "cli/version_info.hpp"  // generated: cmake/write_version_header.cmake
#include "scenario/resolved_writer.hpp"

namespace formsim::cli {
namespace {

std::vector<std::string>& storedCommandLine() {
  static std::vector<std::string> line;
  return line;
}

}  // namespace

void setCommandLine(int argc, char** argv) {
  storedCommandLine().assign(argv, argv + argc);
}

const std::vector<std::string>& commandLine() { return storedCommandLine(); }

std::string box2dVersion() { return FORMSIM_BOX2D_VERSION; }

std::vector<std::pair<std::string, std::string>> provenanceFiles(const ScenarioSpec& spec, const RunInput& input) {
  std::vector<std::pair<std::string, std::string>> files;
  if (input.bytes) files.emplace_back("input.yaml", *input.bytes);

  nlohmann::json j;
  j["format"] = "formsim-run-1";
  // argv as the process got it, each argument one string (no shell quoting to undo).
  j["command"] = commandLine();
  j["formsim_version"] = formsimVersion();
  j["box2d_version"] = box2dVersion();
  j["input"] = {{"path", input.path}, {"copy", input.bytes ? nlohmann::json("input.yaml") : nlohmann::json()}};
  j["seed"] = spec.seed;
  j["seed_option"] = input.seed ? nlohmann::json(*input.seed) : nlohmann::json();
  j["set"] = input.set;
  j["flag_overrides"] = input.flag_overrides;
  try {
    files.emplace_back("resolved.yaml",
                       resolvedScenarioYaml(spec, "The resolved scenario of this run, written by formsim " +
                                                      formsimVersion() +
                                                      ".\nformsim run resolved.yaml (or formsim rerun on this "
                                                      "folder) runs it again to the same bytes.\nEvery value is "
                                                      "explicit (starts, offsets, neighbours, defaults); the "
                                                      "controller's\ndefaults are comments (docs/outputs.md)."));
    j["resolved"] = "resolved.yaml";
  } catch (const NotWritableError& e) {
    j["resolved"] = nullptr;
    j["resolved_error"] = e.what();
  }
  // Invalid UTF-8 in argv or paths is replaced, not an exception (nlohmann's dump default).
  files.emplace_back("run.json", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  return files;
}

}  // namespace formsim::cli
