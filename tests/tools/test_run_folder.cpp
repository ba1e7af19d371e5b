// removeStaleRuns (sim/run_folder.hpp): with --force, reproduce and challenge clear the runs
// of an earlier, larger invocation that the new plan does not name, and nothing else.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>

#include "sim/run_folder.hpp"
#include "tests/common/files.hpp"

namespace fs = std::filesystem;

namespace formsim {
namespace {

void touch(const fs::path& p, const std::string& text = "x") {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A run folder as formsim leaves it: outputs, frames, plots.
void fakeRun(const fs::path& dir) {
  for (const char* f : {"metrics.json", "trajectory.csv", "leader.csv", "scenario.json", "run.json"}) touch(dir / f);
  touch(dir / "frames" / "frame_000000.png");
  touch(dir / "plots" / "trajectory.png");
}

TEST(RemoveStaleRuns, ClearsUnplannedRunsAndKeepsPlannedOnesAndUsersFiles) {
  const fs::path root = test::freshDir("RemoveStaleRuns", "tree");
  fakeRun(root / "fig5_1_diamond");                          // planned
  fakeRun(root / "beyond_corner" / "rotation_on_seed1");     // planned
  fakeRun(root / "beyond_corner" / "rotation_on_seed2");     // stale
  fakeRun(root / "beyond_corner" / "rotation_off_seed2");    // stale, with a user's file
  touch(root / "beyond_corner" / "rotation_off_seed2" / "notes.txt", "mine");
  touch(root / "beyond_corner" / "README", "mine");          // a user's file among the runs
  fakeRun(root / "old_group" / "stem" / "safety_seed4");     // stale, two levels down
  fakeRun(root / "challenge" / "a" / "thesis_seed1");        // kept whole
  touch(root / "mine" / "data.csv", "mine");                 // no run: never touched
  touch(root / "REPORT.md");

  removeStaleRuns(root.string(), {"fig5_1_diamond", "beyond_corner/rotation_on_seed1", "challenge"}, 3);

  EXPECT_TRUE(fs::exists(root / "fig5_1_diamond" / "metrics.json"));
  EXPECT_TRUE(fs::exists(root / "fig5_1_diamond" / "frames" / "frame_000000.png"));
  EXPECT_TRUE(fs::exists(root / "beyond_corner" / "rotation_on_seed1" / "metrics.json"));
  EXPECT_FALSE(fs::exists(root / "beyond_corner" / "rotation_on_seed2"));
  // The user's file keeps its folder; formsim's files in it are gone.
  EXPECT_EQ(test::readFile(root / "beyond_corner" / "rotation_off_seed2" / "notes.txt"), "mine");
  EXPECT_FALSE(fs::exists(root / "beyond_corner" / "rotation_off_seed2" / "metrics.json"));
  EXPECT_FALSE(fs::exists(root / "beyond_corner" / "rotation_off_seed2" / "frames"));
  EXPECT_EQ(test::readFile(root / "beyond_corner" / "README"), "mine");
  EXPECT_FALSE(fs::exists(root / "old_group"));  // emptied, so removed
  EXPECT_TRUE(fs::exists(root / "challenge" / "a" / "thesis_seed1" / "metrics.json"));
  EXPECT_EQ(test::readFile(root / "mine" / "data.csv"), "mine");
  EXPECT_TRUE(fs::exists(root / "REPORT.md"));  // a file of the root is not a run folder's
  fs::remove_all(root);
}

TEST(RemoveStaleRuns, DepthLimitsTheSearchAndLinksAreNotFollowed) {
  const fs::path root = test::freshDir("RemoveStaleRuns", "depth");
  const fs::path outside = test::freshDir("RemoveStaleRuns", "outside");
  fakeRun(root / "a" / "b" / "deep");
  fakeRun(outside / "run");
  fs::create_directories(root);
  fs::create_directory_symlink(outside, root / "link");
  removeStaleRuns(root.string(), {}, 2);
  EXPECT_TRUE(fs::exists(root / "a" / "b" / "deep" / "metrics.json"));  // three levels down
  EXPECT_TRUE(fs::exists(outside / "run" / "metrics.json"));             // behind a link
  removeStaleRuns(root.string(), {}, 3);
  EXPECT_FALSE(fs::exists(root / "a"));
  EXPECT_TRUE(fs::exists(outside / "run" / "metrics.json"));
  removeStaleRuns((root / "missing").string(), {}, 3);  // nothing there: nothing to do
  fs::remove_all(root);
  fs::remove_all(outside);
}

// --force plans before it removes (issue 26): a non-file carrying one of formsim's names, at
// the top or in frames/, or a folder under a file's name, is refused with nothing touched.
TEST(ClaimRunFolder, ForceRefusesANonFileUnderFormsimsNamesAndTouchesNothing) {
  struct Case {
    const char* what;
    const char* entry;  // relative to the run folder
    bool fifo;          // a FIFO, else a folder
  };
  for (const Case c : {Case{"fifo_top", "series.csv", true}, Case{"fifo_frame", "frames/frame_000007.png", true},
                       Case{"folder_as_file", "trajectory.csv", false}, Case{"fifo_folder", "plots", true}}) {
    SCOPED_TRACE(c.what);
    const fs::path dir = test::freshDir("ClaimRunFolder", c.what);
    fakeRun(dir);
    fs::remove_all(dir / c.entry);
    if (c.fifo) ASSERT_EQ(::mkfifo((dir / c.entry).c_str(), 0644), 0);
    else fs::create_directories(dir / c.entry / "inner");
    try {
      claimRunFolder(os::Dir::open(dir.string(), /*create=*/false), /*force=*/true, {});
      ADD_FAILURE() << "not refused";
    } catch (const RunFolderError& e) {
      EXPECT_NE(std::string(e.what()).find(c.entry), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("nothing was touched"), std::string::npos) << e.what();
    }
    EXPECT_THROW(checkRunFolder(dir.string(), /*force=*/true, {}), RunFolderError);
    // The old run is whole.
    for (const char* f : {"metrics.json", "leader.csv", "scenario.json", "run.json"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
    if (std::string(c.entry) != "plots") {
      EXPECT_TRUE(fs::exists(dir / "plots" / "trajectory.png"));
    }
    if (std::string(c.entry).rfind("frames", 0) != 0) {
      EXPECT_TRUE(fs::exists(dir / "frames" / "frame_000000.png"));
    }
    EXPECT_TRUE(fs::exists(dir / c.entry));
    fs::remove_all(dir);
  }
}

// And a folder of formsim's own names is removed with --force as before (files, then folders).
TEST(ClaimRunFolder, ForceRemovesARunWithItsFolders) {
  const fs::path dir = test::freshDir("ClaimRunFolder", "plain");
  fakeRun(dir);
  touch(dir / "notes.txt", "mine");
  claimRunFolder(os::Dir::open(dir.string(), /*create=*/false), /*force=*/true, {});
  EXPECT_FALSE(fs::exists(dir / "metrics.json"));
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_FALSE(fs::exists(dir / "plots"));
  EXPECT_EQ(test::readFile(dir / "notes.txt"), "mine");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace formsim
