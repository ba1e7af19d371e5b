// The one audited way text reaches a gnuplot script (plot/gnuplot.hpp), checked as text and
// with the real gnuplot: whatever the string, gnuplot prints it back and runs nothing.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "os/dir.hpp"
#include "os/process.hpp"
#include "plot/gnuplot.hpp"

namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& tag) {
  const fs::path d = fs::path(::testing::TempDir()) / ("formsim_quoting_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(GnuplotString, SingleQuotedOneLine) {
  using formsim::gnuplotString;
  EXPECT_EQ(gnuplotString("plain"), "'plain'");
  EXPECT_EQ(gnuplotString("it's"), "'it'.\"'\".'s'");
  EXPECT_EQ(gnuplotString("'"), "''.\"'\".''");
  EXPECT_EQ(gnuplotString("a\nb\rc\td"), "'a b c d'");  // no newline ends the command
  EXPECT_EQ(gnuplotString("`x` \"y\" \\z @w"), "'`x` \"y\" \\z @w'");  // inert inside single quotes
  EXPECT_EQ(gnuplotString(std::string("a\xff") + "b"), "'a?b'");        // not UTF-8
  EXPECT_EQ(gnuplotString("\xc3\xa9t\xc3\xa9"), "'\xc3\xa9t\xc3\xa9'");  // UTF-8 kept
  EXPECT_EQ(gnuplotString("x\xc2\x85y"), "'x y'");                         // C1 control (NEL)
}

TEST(GnuplotComment, NoNewlineNoContinuation) {
  EXPECT_EQ(formsim::gnuplotComment("a\nsystem 'x'"), "a system 'x'");
  EXPECT_EQ(formsim::gnuplotComment("ends in a backslash\\"), "ends in a backslash");
}

// Every hostile string, printed by the real gnuplot: the output is the string as data, and the
// commands in it did not run.
TEST(GnuplotString, RealGnuplotPrintsItAndRunsNothing) {
  const std::string gnuplot = formsim::findGnuplot("gnuplot");
  if (gnuplot.empty()) GTEST_SKIP() << "gnuplot is not installed (Debian package gnuplot-nox)";
  const fs::path dir = freshDir("real");
  const std::string marker = (dir / "marker").string();
  const std::vector<std::string> hostile = {
      "a\nsystem \"touch " + marker + "\"",
      "`touch " + marker + "`",
      "'; system('touch " + marker + "'); x='",
      "\"`touch " + marker + "`\"",
      "@x $(touch " + marker + ") \\",
      "end\\",
      "'",
      "''a'''",
  };
  std::string script = "set print '-'\n";
  for (const std::string& h : hostile) script += "print " + formsim::gnuplotString(h) + "\n";
  const formsim::os::Dir d = formsim::os::Dir::open(dir.string(), false);
  d.writeAtomically("t.gp", script);
  const int out = d.createFile("out.txt");
  formsim::os::SpawnOptions o;
  o.out = formsim::os::Stream::file(out);
  o.err = formsim::os::Stream::file(out);
  o.cwd_fd = d.fd();
  formsim::os::Child c = formsim::os::spawn(gnuplot, {"gnuplot", "--default-settings", "t.gp"}, o);
  EXPECT_EQ(formsim::os::exitCode(c.wait()), 0);
  ::close(out);
  EXPECT_FALSE(fs::exists(marker));
  std::ifstream in(dir / "out.txt");
  std::string line;
  for (const std::string& h : hostile) {
    ASSERT_TRUE(std::getline(in, line));
    std::string expected = h;
    for (char& ch : expected)
      if (ch == '\n') ch = ' ';
    EXPECT_EQ(line, expected);
  }
}

}  // namespace
