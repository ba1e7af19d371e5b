// tools/os on its own: spawn, PATH search, the output-folder rules and the stop flag.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "os/dir.hpp"
#include "os/process.hpp"
#include "os/signals.hpp"
#include "tests/common/run_files.hpp"

namespace fs = std::filesystem;
using namespace formsim::os;

namespace {

fs::path freshDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::path(::testing::TempDir()) / ("formsim_os_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

using formsim::test::readFile;  // tests/common/run_files.hpp

TEST(Spawn, FindProgramGivesAnAbsolutePathOrNothing) {
  const std::string sh = findProgram("sh");
  ASSERT_FALSE(sh.empty());
  EXPECT_EQ(sh.front(), '/');
  EXPECT_EQ(findProgram("formsim-no-such-program"), "");
  EXPECT_EQ(findProgram(""), "");
  EXPECT_EQ(findProgram("/nonexistent/sh"), "");
}

TEST(Spawn, PipesWorkingFolderAndExtraDescriptor) {
  const fs::path dir = freshDir();
  const Dir d = Dir::open(dir.string(), false);
  const int extra = d.createFile("extra.txt");
  SpawnOptions o;
  o.in = Stream::pipe();
  o.out = Stream::pipe();
  o.err = Stream::null();
  o.cwd_fd = d.fd();
  o.extra_fds = {{extra, 3}};
  // The argument with shell syntax in it reaches sh as one argv element, $0 of the script.
  Child c = spawn(findProgram("sh"), {"sh", "-c", "read line; echo \"$line\"; pwd; echo fd3 >&3; echo \"$0\"", "a;b`c`"}, o);
  ::close(extra);
  const std::string text = "hello\n";
  ASSERT_EQ(::write(c.stdinFd(), text.data(), text.size()), static_cast<ssize_t>(text.size()));
  c.closeStdin();
  const std::string out = readTail(c.stdoutFd(), 4096);
  EXPECT_EQ(exitCode(c.wait()), 0);
  EXPECT_EQ(out, "hello\n" + fs::canonical(dir).string() + "\na;b`c`\n");
  EXPECT_EQ(readFile(dir / "extra.txt"), "fd3\n");
}

TEST(Spawn, OwnProcessGroupAndStatus) {
  SpawnOptions o;
  o.own_process_group = true;
  Child c = spawn(findProgram("sleep"), {"sleep", "30"}, o);
  EXPECT_EQ(::getpgid(c.pid()), c.pid());
  EXPECT_FALSE(c.tryWait());
  c.kill(SIGTERM);
  const int status = c.wait();
  EXPECT_EQ(exitCode(status), 128 + SIGTERM);
  EXPECT_NE(describeStatus(status).find("SIGTERM"), std::string::npos) << describeStatus(status);
  EXPECT_THROW(spawn("/nonexistent/program", {"x"}), SpawnError);
}

TEST(Dir, LockIsExclusiveAcrossOpens) {
  const fs::path dir = freshDir();
  Dir a = Dir::open(dir.string(), false);
  a.lock();
  Dir b = Dir::open(dir.string(), false);
  try {
    b.lock();
    FAIL() << "a second lock was granted";
  } catch (const InUseError& e) {
    EXPECT_NE(std::string(e.what()).find("is in use by another formsim run"), std::string::npos) << e.what();
  }
  a = Dir();  // closing the folder releases the lock
  EXPECT_NO_THROW(b.lock());
}

TEST(Dir, OpenRefusesALinkAndMakesMissingFolders) {
  const fs::path dir = freshDir();
  fs::create_directories(dir / "real");
  fs::create_symlink(dir / "real", dir / "link");
  EXPECT_THROW(Dir::open((dir / "link").string(), false), FileError);
  EXPECT_THROW(Dir::open((dir / "link/").string(), true), FileError);
  EXPECT_NO_THROW(Dir::open((dir / "a/b/c").string(), true));
  EXPECT_TRUE(fs::is_directory(dir / "a/b/c"));
}

TEST(Dir, FilesReplaceLinksAndTempNamesAreFresh) {
  const fs::path dir = freshDir();
  std::ofstream(dir / "victim") << "keep";
  fs::create_symlink(dir / "victim", dir / "out.txt");
  const Dir d = Dir::open(dir.string(), false);
  ::close(d.createFile("out.txt"));
  EXPECT_EQ(readFile(dir / "victim"), "keep");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "out.txt")));
  fs::remove(dir / "out.txt");
  fs::create_symlink(dir / "victim", dir / "out.txt");
  d.writeAtomically("out.txt", "new");
  EXPECT_EQ(readFile(dir / "victim"), "keep");
  EXPECT_EQ(readFile(dir / "out.txt"), "new");
  std::set<std::string> names;
  for (int i = 0; i < 20; ++i) {
    std::string t;
    ::close(d.createTemp("x", t));
    EXPECT_TRUE(names.insert(t).second) << t;
  }
  // A folder or FIFO where a file goes is refused, not removed.
  fs::create_directories(dir / "folder");
  EXPECT_THROW(d.createFile("folder"), FileError);
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  EXPECT_THROW(d.remove("fifo"), FileError);
  EXPECT_THROW(d.writeAtomically("fifo", "x"), FileError);
  EXPECT_TRUE(fs::is_fifo(dir / "fifo"));
  EXPECT_THROW(d.createFile("../escape"), FileError);
}

TEST(Dir, SubfolderLinkIsReplacedAndRemoveMatchingDoesNotFollow) {
  const fs::path dir = freshDir();
  fs::create_directories(dir / "elsewhere");
  std::ofstream(dir / "elsewhere/frame_1.png") << "keep";
  fs::create_symlink(dir / "elsewhere", dir / "frames");
  const Dir d = Dir::open(dir.string(), false);
  EXPECT_THROW(d.subdir("frames", false), FileError);
  const Dir frames = d.subdir("frames", true);
  EXPECT_TRUE(fs::is_directory(fs::symlink_status(dir / "frames")));
  std::ofstream(dir / "frames/frame_2.png") << "old";
  fs::create_symlink(dir / "elsewhere/frame_1.png", dir / "frames/frame_3.png");
  frames.removeMatching([](const std::string& n) { return n.rfind("frame_", 0) == 0; });
  EXPECT_TRUE(fs::is_empty(dir / "frames"));
  EXPECT_EQ(readFile(dir / "elsewhere/frame_1.png"), "keep");
}

TEST(Signals, BlockedWriteEndsOnAStopRequest) {
  int p[2];
  ASSERT_EQ(::pipe2(p, O_CLOEXEC), 0);
  const std::vector<char> big(1 << 20, 'x');  // more than a pipe holds; nobody reads
  {
    StopSignals handlers;
    clearStopSignal();
    ::raise(SIGINT);  // the handler sets the flag instead of ending the test
    EXPECT_EQ(stopSignal(), SIGINT);
    EXPECT_EQ(writeAllUnlessStopped(p[1], big.data(), big.size(), 20), -1);
    clearStopSignal();
  }
  ::close(p[0]);
  // The reader is gone: EPIPE, not a SIGPIPE death, though this test program does not ignore
  // SIGPIPE (as a program using formsim as a library may not).
  EXPECT_EQ(writeAllUnlessStopped(p[1], big.data(), big.size(), 20), EPIPE);
  ::close(p[1]);
}

}  // namespace
