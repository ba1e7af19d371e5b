// The formsim command line: exit codes and messages for bad input, as a user sees them.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Result {
  int code;
  std::string output;  // stdout and stderr together
};

Result formsim(const std::string& args) {
  const std::string cmd = std::string(FORMSIM_BIN) + " " + args + " 2>&1";
  std::FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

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
  const Result r = formsim("validate " + file.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(expected), std::string::npos) << "expected: " << expected << "\nfound: " << r.output;
}

TEST_P(BadScenario, RunExitsTwoAndWritesNothing) {
  const fs::path file = GetParam();
  const fs::path out = fs::temp_directory_path() / ("formsim_cli_bad_" + file.stem().string());
  fs::remove_all(out);
  const Result r = formsim("run " + file.string() + " --quiet --out " + out.string());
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
  const Result r = formsim("validate " + (fs::path(FORMSIM_TEST_DATA_DIR) / "scenarios_good" / "minimal.yaml").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("valid"), std::string::npos);
}

TEST(Cli, BadArgumentsExitTwo) {
  const std::string good = (fs::path(FORMSIM_TEST_DATA_DIR) / "scenarios_good" / "minimal.yaml").string();
  EXPECT_EQ(formsim("").code, 2);
  EXPECT_EQ(formsim("frobnicate").code, 2);
  EXPECT_EQ(formsim("run " + good).code, 2);  // --out missing
  EXPECT_EQ(formsim("run " + good + " --out /tmp/formsim_cli_x --size 12x").code, 2);
  EXPECT_EQ(formsim("run " + good + " --out /tmp/formsim_cli_x --fps abc").code, 2);
  EXPECT_EQ(formsim("run " + good + " --out /tmp/formsim_cli_x --seed -3").code, 2);
  EXPECT_EQ(formsim("validate /nonexistent/scenario.yaml").code, 2);
  const Result typo = formsim("validate " + good + " --set controller.k_VL=0.1");
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.output.find("did you mean 'k_vl'"), std::string::npos) << typo.output;
  EXPECT_EQ(formsim("run " + good + " --out /tmp/formsim_cli_x --fps 0").code, 2);
  EXPECT_EQ(formsim("--help").code, 0);
}
