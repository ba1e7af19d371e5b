#pragma once
// File helpers shared by the tests that read what formsim wrote.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace formsim::test {

/// The whole file as bytes ("" when it cannot be read: the comparison that follows fails).
inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// An empty (removed) folder under the system's temporary directory, named by suite and case
/// so that tests running in parallel never share one.
inline std::filesystem::path freshDir(const std::string& suite, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("formsim_test_" + suite + "_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

/// An empty folder for the running GoogleTest case: TempDir/AREA/<case name>_TAG, created.
inline std::filesystem::path caseDir(const std::string& area, const std::string& tag) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / area /
                                    (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" + tag);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace formsim::test
