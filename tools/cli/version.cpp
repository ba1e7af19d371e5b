#include "cli/version.hpp"

#include <Eigen/Core>

#include "cli/version_info.hpp"  // generated: cmake/write_version_header.cmake

namespace formsim::cli {

std::string formsimVersion() {
  const std::string git = FORMSIM_GIT_DESCRIBE;
  return std::string(FORMSIM_VERSION) + (git.empty() ? "" : " (git " + git + ")");
}

std::string versionText() {
  // Box2D's and Mesa's versions are pkg-config's at configure time: printing them loads no GL.
  return "formsim " + formsimVersion() + "\n" +
         "Box2D " + FORMSIM_BOX2D_VERSION + "\n" +
         "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION) + "\n" +
         "Mesa " + FORMSIM_MESA_VERSION;
}

}  // namespace formsim::cli
