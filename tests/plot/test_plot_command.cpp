// writePlots / plotRun end to end with the real gnuplot: the PNGs, their size and content,
// the files beside them, and the failures (no gnuplot, gnuplot failing).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <set>

#include "render/png_writer.hpp"
#include "test_plot_helpers.hpp"
#include "plot/plots.hpp"
#include "os/dir.hpp"
#include "plot/gnuplot.hpp"
#include "plot/scripts.hpp"

namespace formsim {
namespace {

using namespace plot_test;

std::size_t distinctColours(const render::Image& img) {
  std::set<std::uint32_t> colours;
  for (std::size_t p = 0; p + 3 < img.rgba.size(); p += 4) {
    colours.insert(static_cast<std::uint32_t>(img.rgba[p]) << 16 | static_cast<std::uint32_t>(img.rgba[p + 1]) << 8 |
                   img.rgba[p + 2]);
  }
  return colours.size();
}

std::size_t pixelsOf(const render::Image& img, std::uint32_t rgb) {
  std::size_t n = 0;
  for (std::size_t p = 0; p + 3 < img.rgba.size(); p += 4) {
    n += img.rgba[p] == (rgb >> 16 & 0xff) && img.rgba[p + 1] == (rgb >> 8 & 0xff) && img.rgba[p + 2] == (rgb & 0xff);
  }
  return n;
}

std::vector<std::string> pngsAndTmps(const fs::path& plots) {
  std::vector<std::string> found;
  if (!fs::exists(plots)) return found;
  for (const auto& e : fs::directory_iterator(plots)) {
    const std::string name = e.path().filename().string();
    // Temporary files are ".NAME.XXXXXXXX" (os::Dir::createTemp).
    if (name.ends_with(".png") || name.ends_with(".tmp") || name.starts_with(".")) found.push_back(name);
  }
  return found;
}

TEST(PlotCommand, WritesThreeReadablePngs) {
  const fs::path dir = testDir();
  writeFiles(dir, Synthetic().files());
  PlotOptions o;
  o.quiet = true;
  ASSERT_EQ(plotRun(dir.string(), o), 0);
  const fs::path plots = dir / "plots";
  for (const char* name : {"trajectory.png", "offsets.png", "series.png"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(fs::exists(plots / name));
    const render::Image img = render::readPng((plots / name).string());
    EXPECT_EQ(img.width, 1200);
    EXPECT_EQ(img.height, 800);
    // Text, lines in several colours and antialiasing: a blank or one-colour picture has
    // a handful of colours at most.
    EXPECT_GT(distinctColours(img), 100u);
    // Mostly white background, but far from all of it.
    const std::size_t white = pixelsOf(img, 0xffffff);
    EXPECT_GT(white, img.rgba.size() / 4 / 2);
    EXPECT_LT(white, img.rgba.size() / 4 * 99 / 100);
  }
  // trajectory.png: the filled box (4 m x 2 m, about 20 px per m here: ~3000 px of the
  // obstacle grey) and the leader's blue path.
  const render::Image traj = render::readPng((plots / "trajectory.png").string());
  EXPECT_GT(pixelsOf(traj, 0xb8b8b8), 1500u);
  EXPECT_GT(pixelsOf(traj, 0x1f3fbf), 200u);
  // offsets.png: the three robots' colours.
  const render::Image off = render::readPng((plots / "offsets.png").string());
  for (const std::uint32_t c : {0xe6194bu, 0x3cb44bu, 0xf58231u}) EXPECT_GT(pixelsOf(off, c), 100u) << std::hex << c;
  // Nothing temporary left, and the scripts and data beside the pictures.
  for (const std::string& f : pngsAndTmps(plots)) EXPECT_FALSE(f.ends_with(".tmp") || f.starts_with(".")) << f;
  for (const PlotFile& f : plotFiles(readRun(dir.string(), 2000), o)) EXPECT_TRUE(fs::exists(plots / f.name)) << f.name;
}

TEST(PlotCommand, EveryObstacleKindAndAFailedRun) {
  const fs::path dir = testDir();
  auto files = Synthetic().files();
  std::string& sc = files["scenario.json"];
  sc.replace(sc.find("\"obstacles\":["), 13,
             "\"obstacles\":[{\"kind\":\"circle\",\"center\":[0,-6],\"radius\":1.5,\"name\":\"\"},"
             "{\"kind\":\"polygon\",\"points\":[[-6,-1],[-4,-1],[-5,1]],\"name\":\"tri\"},"
             "{\"kind\":\"wall\",\"points\":[[-12,-8],[12,-8],[12,8],[-12,8]],\"closed\":true,\"name\":\"arena\"},");
  std::string& m = files["metrics.json"];
  m.replace(m.find("\"status\":\"complete\""), 19, "\"status\":\"failed\",\"message\":\"the run diverged: robot 2\"");
  writeFiles(dir, files);
  const PlotResult r = writePlots(dir.string());
  ASSERT_EQ(r.pngs.size(), 3u);
  const std::string gp = readText(dir / "plots" / "trajectory.gp");
  EXPECT_NE(gp.find("(run failed: the run diverged: robot 2)"), std::string::npos);
  EXPECT_EQ(datBlocks(readText(dir / "plots" / "walls.dat"))[0].size(), 5u);  // closed: back to the start
  const auto solids = datBlocks(readText(dir / "plots" / "obstacles.dat"))[0];
  EXPECT_EQ(solids.size(), 97u + 4u + 5u);  // circle, triangle, box, each closed (first vertex repeated)
  const render::Image traj = render::readPng(r.pngs[0]);
  EXPECT_GT(pixelsOf(traj, 0x505050), 300u);   // the arena walls, drawn thick
  EXPECT_GT(pixelsOf(traj, 0xb8b8b8), 3000u);  // box, circle and triangle filled
}

TEST(PlotCommand, OtherSizeAndRerunGivesSameDataBytes) {
  const fs::path dir = testDir();
  writeFiles(dir, Synthetic().files());
  PlotOptions o;
  o.width = 800;
  o.height = 600;
  const PlotResult first = writePlots(dir.string(), o);
  ASSERT_EQ(first.pngs.size(), 3u);
  EXPECT_EQ(render::readPng(first.pngs[2]).width, 800);
  EXPECT_EQ(render::readPng(first.pngs[2]).height, 600);
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(dir / "plots")) before[e.path().filename().string()] = readText(e.path());
  (void)writePlots(dir.string(), o);
  for (const auto& [name, content] : before) {
    if (name.ends_with(".dat") || name.ends_with(".gp")) {
      EXPECT_EQ(readText(dir / "plots" / name), content) << name;
    }
  }
}

TEST(PlotCommand, LongRunIsDecimatedOnDisk) {
  const fs::path dir = testDir();
  Synthetic run;
  run.steps = 6001;
  run.dt = 0.01;
  writeFiles(dir, run.files());
  PlotOptions o;
  o.max_points = 500;
  const PlotResult r = writePlots(dir.string(), o);
  EXPECT_EQ(r.trajectory_steps, 6001);
  EXPECT_LE(r.plotted_steps, 500u);
  const auto blocks = datBlocks(readText(dir / "plots" / "paths.dat"));
  ASSERT_EQ(blocks.size(), 3u);
  for (const auto& rows : blocks) {
    EXPECT_LE(rows.size(), 500u);
    EXPECT_GE(rows.size(), 250u);
    EXPECT_DOUBLE_EQ(rows.front()[0], 0.0);
    EXPECT_DOUBLE_EQ(rows.back()[0], run.t(6000));
  }
}

TEST(PlotCommand, GnuplotMissingIsAClearErrorBeforeAnythingIsWritten) {
  const fs::path dir = testDir();
  writeFiles(dir, Synthetic().files());
  const fs::path empty = dir / "empty_bin";
  fs::create_directories(empty);
  {
    EnvGuard path("PATH", empty.string());
    EXPECT_EQ(findGnuplot("gnuplot"), "");
    try {
      (void)writePlots(dir.string());
      ADD_FAILURE() << "plots written without gnuplot";
    } catch (const GnuplotNotFoundError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("gnuplot"), std::string::npos) << msg;
      EXPECT_NE(msg.find("not on PATH"), std::string::npos) << msg;
      EXPECT_NE(msg.find("gnuplot-nox"), std::string::npos) << msg;
    }
    PlotOptions quiet;
    quiet.quiet = true;
    EXPECT_EQ(plotRun(dir.string(), quiet), 2);
    // Checked before reading: even a missing folder reports the missing program.
    EXPECT_THROW((void)writePlots((dir / "nope").string()), GnuplotNotFoundError);
  }
  EXPECT_FALSE(fs::exists(dir / "plots"));
  EXPECT_FALSE(findGnuplot("gnuplot").empty());  // PATH restored
}

// A stand-in for gnuplot: a shell script that runs the real one, except for `fail_on`,
// where it prints an error as gnuplot would and exits 1.
fs::path fakeGnuplot(const fs::path& dir, const std::string& fail_on) {
  const std::string real = findGnuplot("gnuplot");
  const fs::path fake = dir / "fake_gnuplot";
  std::ofstream(fake) << "#!/bin/sh\n"
                      << "for a in \"$@\"; do script=\"$a\"; done\n"
                      << "if [ \"$script\" = \"" << fail_on << "\" ]; then\n"
                      << "  echo \"\\\"$script\\\" line 42: fake gnuplot: undefined variable: boom\" >&2\n"
                      << "  exit 1\nfi\n"
                      << "exec '" << real << "' \"$@\"\n";
  fs::permissions(fake, fs::perms::owner_all);
  return fake;
}

TEST(PlotCommand, GnuplotFailureCarriesItsStderrAndLeavesNoPng) {
  const fs::path dir = testDir();
  writeFiles(dir, Synthetic().files());
  PlotOptions o;
  o.quiet = true;
  // trajectory.gp succeeds, offsets.gp fails: the finished trajectory picture must not be
  // left in place either (all or nothing).
  o.gnuplot = fakeGnuplot(dir, "offsets.gp").string();
  try {
    (void)writePlots(dir.string(), o);
    ADD_FAILURE() << "a failing gnuplot was not reported";
  } catch (const PlotError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("offsets.gp"), std::string::npos) << msg;
    EXPECT_NE(msg.find("line 42: fake gnuplot: undefined variable: boom"), std::string::npos) << msg;
    EXPECT_NE(msg.find("exit status 1"), std::string::npos) << msg;
  }
  EXPECT_TRUE(pngsAndTmps(dir / "plots").empty());
  EXPECT_EQ(plotRun(dir.string(), o), 1);
  EXPECT_TRUE(pngsAndTmps(dir / "plots").empty());
  // The scripts are kept for the user to fix and re-run.
  EXPECT_TRUE(fs::exists(dir / "plots" / "offsets.gp"));
}

TEST(PlotCommand, ScriptsRerunByHandInThePlotsFolder) {
  const fs::path dir = testDir();
  writeFiles(dir, Synthetic().files());
  (void)writePlots(dir.string());
  // What a user does after editing a script: gnuplot NAME.gp in DIR/plots.
  const fs::path plots = dir / "plots";
  fs::remove(plots / "series.png");
  const os::Dir folder = os::Dir::open(plots.string(), false);
  runGnuplot(findGnuplot("gnuplot"), folder.fd(), folder.path(), "series.gp", "series.png");
  EXPECT_EQ(render::readPng((plots / "series.png").string()).width, 1200);
}

TEST(PlotCommand, BadOptions) {
  PlotOptions o;
  o.max_points = 1;
  EXPECT_THROW((void)writePlots("/nonexistent", o), std::invalid_argument);
  o = {};
  o.width = 10;
  EXPECT_THROW((void)writePlots("/nonexistent", o), std::invalid_argument);
  o.quiet = true;
  EXPECT_EQ(plotRun("/nonexistent", o), 2);
}

}  // namespace
}  // namespace formsim
