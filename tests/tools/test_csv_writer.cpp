// CsvWriter: exact text of numbers, and a full disk is an error that names the file.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "sim/atomic_file.hpp"
#include "sim/csv_writer.hpp"

using formsim::CsvWriter;

TEST(CsvWriter, WritesShortestRoundTripNumbers) {
  const auto path = std::filesystem::temp_directory_path() / "formsim_test_csv_writer.csv";
  {
    CsvWriter w(path.string(), {"a", "b", "c"});
    w.field(0.1).field(1e-300).field(static_cast<long long>(-42));
    w.endRow();
    w.field(1.0 / 3.0).empty().field(2.5);
    w.endRow();
    w.close();
  }
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "a,b,c\n0.1,1e-300,-42\n0.3333333333333333,,2.5\n");
  // Every number reads back to the same double.
  EXPECT_EQ(std::stod("0.3333333333333333"), 1.0 / 3.0);
}

TEST(CsvWriter, FullDiskIsAClearErrorNamingTheFile) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  CsvWriter w("/dev/full", {"t", "x"});
  try {
    for (int i = 0; i < 200000; ++i) {  // more than the writer's buffer
      w.field(static_cast<double>(i)).field(0.5);
      w.endRow();
    }
    w.flush();
    FAIL() << "writing to a full disk did not fail";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/dev/full"), std::string::npos) << m;
    EXPECT_NE(m.find("No space left on device"), std::string::npos) << m;
  }
}

// A run that ends inside a step (an exception between two rows of one step): endAtLastStep
// keeps the whole steps only, also the part of a step an earlier batch had already written.
TEST(CsvWriter, EndAtLastStepKeepsWholeStepsOnly) {
  const auto path = std::filesystem::temp_directory_path() / "formsim_test_csv_steps.csv";
  auto text = [&] {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  {
    CsvWriter w(path.string(), {"t", "robot"}, /*whole_steps=*/true);
    for (int k = 0; k < 2; ++k) {
      for (int r = 0; r < 3; ++r) w.field(k).field(r).endRow();
      w.endStep();
    }
    w.field(2).field(0).endRow();  // step 2 begun, not ended
    w.endAtLastStep();
  }
  EXPECT_EQ(text(), "t,robot\n0,0\n0,1\n0,2\n1,0\n1,1\n1,2\n");
  {
    // Steps of more than the 1 MiB batch: a batch written mid-step is cut back off the file.
    CsvWriter w(path.string(), {"t", "x"}, /*whole_steps=*/true);
    for (int i = 0; i < 100000; ++i) w.field(0).field(0.125 * i).endRow();
    w.endStep();
    for (int i = 0; i < 100000; ++i) w.field(1).field(0.125 * i).endRow();  // past a batch
    w.endAtLastStep();
  }
  const std::string t = text();
  ASSERT_FALSE(t.empty());
  EXPECT_EQ(t.back(), '\n');
  EXPECT_EQ(t.find("\n1,"), std::string::npos) << "rows of the unfinished step stayed";
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 100001);
  std::filesystem::remove(path);
}

TEST(AtomicFile, FailedWriteLeavesNoFileBehind) {
  const auto dir = std::filesystem::temp_directory_path() / "formsim_test_atomic";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string target = (dir / "metrics.json").string();
  formsim::writeFileAtomically(target, "{\"a\": 1}\n");
  EXPECT_TRUE(std::filesystem::exists(target));
  EXPECT_FALSE(std::filesystem::exists(target + ".tmp"));
  // A directory that is gone: an error naming the path, and nothing half-written appears.
  const std::string missing = (dir / "gone" / "metrics.json").string();
  EXPECT_THROW(formsim::writeFileAtomically(missing, "x"), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(missing));
}
