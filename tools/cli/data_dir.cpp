#include "cli/data_dir.hpp"

#include <filesystem>
#include <system_error>

namespace formsim::cli {

namespace fs = std::filesystem;

std::string findScenarioDir(std::string& looked_in) {
  looked_in.clear();
  std::error_code ec;
  const fs::path exe = fs::canonical("/proc/self/exe", ec);
  if (!ec) {
    // FORMSIM_BIN_TO_DATA: the install's datadir/formsim relative to its bindir (CMake).
    const fs::path installed = (exe.parent_path() / FORMSIM_BIN_TO_DATA / "scenarios").lexically_normal();
    looked_in = installed.string();
    if (fs::is_directory(installed, ec)) return installed.string();
    // A program of this build tree (not installed): the source tree's scenarios. An installed
    // program never looks there, even when the source tree is still around.
    const fs::path build = fs::weakly_canonical(FORMSIM_BUILD_DIR, ec);
    if (!ec) {
      const auto rel = exe.lexically_relative(build);
      if (!rel.empty() && *rel.begin() != "..") {
        looked_in += ", " + std::string(FORMSIM_SOURCE_SCENARIO_DIR);
        if (fs::is_directory(FORMSIM_SOURCE_SCENARIO_DIR, ec)) return FORMSIM_SOURCE_SCENARIO_DIR;
      }
    }
  } else {
    looked_in = "/proc/self/exe (unreadable)";
  }
  return {};
}

}  // namespace formsim::cli
