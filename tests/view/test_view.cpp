// `formsim view`: base64 and quantization, and the page of a real run decoded back and
// compared with the run's CSV files (positions within the quantization step), decimation,
// the sensed/rays layers, contacts, and the command's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "view/page_writer.hpp"
#include "view/view_data.hpp"
#include "tests/common/files.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace formsim::view;

namespace {

std::string unbase64(const std::string& text) {
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    else if (c >= '0' && c <= '9') v = c - '0' + 52;
    else if (c == '+') v = 62;
    else if (c == '/') v = 63;
    else continue;  // '=' padding
    acc = acc << 6 | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xff);
    }
  }
  return out;
}

/// The text of <script ... id="ID">...</script> in the page.
std::string element(const std::string& page, const std::string& id) {
  const std::string open = "id=\"" + id + "\">";
  const std::size_t a = page.find(open);
  if (a == std::string::npos) return {};
  const std::size_t b = page.find("</script>", a);
  return page.substr(a + open.size(), b - a - open.size());
}

template <class T>
std::vector<T> blob(const std::string& page, const std::string& id) {
  const std::string bytes = unbase64(element(page, id));
  std::vector<T> v(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return v;
}

// One stderr file per test process: CTest runs this binary's tests in parallel processes,
// which shared one file (a test could read another's messages).
fs::path errPath() { return fs::temp_directory_path() / ("formsim_view_test_" + std::to_string(::getpid()) + ".err"); }

int runFormsim(const std::string& args) {
  const std::string cmd = std::string(FORMSIM_BIN) + " " + args + " 2>" + errPath().string();
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
std::string lastErr() { return formsim::test::readFile(errPath()); }

struct Row {
  double t, x, y, theta, v, omega;
};

std::vector<Row> trajectory(const fs::path& dir) {
  std::ifstream in(dir / "trajectory.csv");
  std::string line;
  std::getline(in, line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<double> f;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ',')) f.push_back(std::stod(field));
    rows.push_back({f[0], f[2], f[3], f[4], f[5], f[6]});
  }
  return rows;
}

class ViewRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("formsim_view_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    ASSERT_EQ(runFormsim("run " + std::string(FORMSIM_SOURCE_DIR) + "/scenarios/fig5_6_passage.yaml --set sim.duration=20 --set expect={} --quiet --out " +
                      dir_.string()),
              0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path ViewRun::dir_;

}  // namespace

TEST(ViewBase64, Rfc4648Vectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(ViewQuantizer, RoundTripWithinHalfAStepAndClamped) {
  const Quantizer q{10.0, 0.001};
  for (double x : {10.0, -22.7, 42.7, 10.0005, 9.99949}) EXPECT_NEAR(q.decode(q.encode(x)), x, 0.0005 + 1e-12) << x;
  EXPECT_EQ(q.encode(1e9), 32767);
  EXPECT_EQ(q.encode(-1e9), -32767);
}

TEST_F(ViewRun, PageHoldsEveryRecordedPoseWithinTheQuantizationStep) {
  ASSERT_EQ(runFormsim("view " + dir_.string()), 0) << lastErr();
  EXPECT_NE(lastErr().find("formsim: wrote "), std::string::npos) << lastErr();
  EXPECT_NE(lastErr().find("no rays recorded"), std::string::npos) << lastErr();
  const std::string page = formsim::test::readFile(dir_ / "view.html");
  EXPECT_EQ(page.find("{{"), std::string::npos) << "a template token was left";
  EXPECT_NE(page.find("Content-Security-Policy"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);

  const json meta = json::parse(element(page, "formsim-meta"));
  const int n = meta["count"];
  ASSERT_EQ(n, 12);
  const std::vector<Row> rows = trajectory(dir_);
  const std::size_t steps = rows.size() / static_cast<std::size_t>(n);
  EXPECT_EQ(meta["recorded_steps"], steps);
  ASSERT_EQ(meta["kept_steps"], steps);
  EXPECT_FALSE(meta["sensed"]["recorded"].get<bool>());
  EXPECT_TRUE(meta["places"].get<bool>());
  EXPECT_EQ(meta["offsets"].size(), 12u);
  EXPECT_EQ(meta["links"].size(), 12u);  // the ring
  EXPECT_EQ(meta["obstacles"].size(), 2u);

  const auto times = blob<double>(page, "formsim-times");
  const auto poses = blob<std::int16_t>(page, "formsim-poses");
  ASSERT_EQ(times.size(), steps);
  ASSERT_EQ(poses.size(), steps * static_cast<std::size_t>(n) * 5);
  const json& q = meta["quant"];
  auto dec = [&](const char* k, std::int16_t v) { return q[k]["offset"].get<double>() + v * q[k]["scale"].get<double>(); };
  const double sx = q["x"]["scale"], sy = q["y"]["scale"];
  EXPECT_LT(sx, 0.002);  // a world of ~100 m at ~1.5 mm
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Row& row = rows[r];
    const std::size_t k = r / static_cast<std::size_t>(n);
    ASSERT_EQ(times[k], row.t);
    const std::int16_t* p = &poses[r * 5];
    ASSERT_NEAR(dec("x", p[0]), row.x, 0.5 * sx + 1e-12) << r;
    ASSERT_NEAR(dec("y", p[1]), row.y, 0.5 * sy + 1e-12) << r;
    ASSERT_NEAR(std::remainder(dec("theta", p[2]) - row.theta, 2 * M_PI), 0, 0.5 * q["theta"]["scale"].get<double>() + 1e-12) << r;
    ASSERT_NEAR(dec("v", p[3]), row.v, 0.5 * q["v"]["scale"].get<double>() + 1e-12) << r;
    ASSERT_NEAR(dec("omega", p[4]), row.omega, 0.5 * q["omega"]["scale"].get<double>() + 1e-12) << r;
  }
}

TEST_F(ViewRun, DecimatesToTheLimitKeepingTheFirstAndLastStep) {
  ASSERT_EQ(runFormsim("view --quiet --max-poses 120 " + dir_.string()), 0) << lastErr();
  const std::string page = formsim::test::readFile(dir_ / "view.html");
  const json meta = json::parse(element(page, "formsim-meta"));
  const auto times = blob<double>(page, "formsim-times");
  const std::vector<Row> rows = trajectory(dir_);
  EXPECT_LE(times.size(), 10u);  // 120 poses / 12 robots
  EXPECT_GE(times.size(), 5u);
  EXPECT_EQ(times.front(), rows.front().t);
  EXPECT_EQ(times.back(), rows.back().t);
  EXPECT_EQ(meta["kept_steps"], times.size());
  EXPECT_EQ(blob<std::int16_t>(page, "formsim-poses").size(), times.size() * 12 * 5);
}

TEST_F(ViewRun, SensedPointsAndContactsOfTheFolderAreInThePage) {
  const fs::path copy = dir_.string() + "_layers";
  fs::remove_all(copy);
  fs::copy(dir_, copy);
  const std::vector<Row> rows = trajectory(copy);
  {
    std::ofstream s(copy / "sensed.csv");
    s << "t,robot,x,y\n" << rows[0].t << ",3,1.25,-2.5\n" << rows[0].t << ",5,7.5,0.125\n" << rows.back().t << ",0,-1,1\n";
  }
  json metrics = json::parse(formsim::test::readFile(copy / "metrics.json"));
  metrics["collisions"]["events"] = json::array({json{{"time", 1.5}, {"kind", "robot_obstacle"}, {"robot_obstacle", {4, 1}}}});
  std::ofstream(copy / "metrics.json") << metrics.dump();
  ASSERT_EQ(runFormsim("view " + copy.string()), 0) << lastErr();
  EXPECT_NE(lastErr().find("no rays recorded"), std::string::npos) << lastErr();
  const std::string page = formsim::test::readFile(copy / "view.html");
  const json meta = json::parse(element(page, "formsim-meta"));
  EXPECT_TRUE(meta["sensed"]["recorded"].get<bool>());
  EXPECT_FALSE(meta["rays"]["recorded"].get<bool>());
  EXPECT_EQ(meta["contacts"], json::parse("[[1.5, 1, 4, 1]]"));
  const auto start = blob<std::uint32_t>(page, "formsim-sensed-start");
  const auto xy = blob<std::int16_t>(page, "formsim-sensed-xy");
  const auto robot = blob<std::uint16_t>(page, "formsim-sensed-robot");
  ASSERT_EQ(start.size(), meta["kept_steps"].get<std::size_t>() + 1);
  EXPECT_EQ(start[0], 0u);
  EXPECT_EQ(start[1], 2u);
  EXPECT_EQ(start.back(), 3u);
  ASSERT_EQ(robot, (std::vector<std::uint16_t>{3, 5, 0}));
  const json& q = meta["quant"];
  EXPECT_NEAR(q["x"]["offset"].get<double>() + xy[0] * q["x"]["scale"].get<double>(), 1.25, q["x"]["scale"].get<double>());
  EXPECT_NEAR(q["y"]["offset"].get<double>() + xy[3] * q["y"]["scale"].get<double>(), 0.125, q["y"]["scale"].get<double>());
  fs::remove_all(copy);
}

// One recorded step with more points than the page's limit (issue 26: the stride doubled for
// ever). The layer is left out with a note; the page is written and the rest is whole.
TEST_F(ViewRun, AStepAboveThePointLimitLeavesItsLayerOutInsteadOfLooping) {
  const fs::path copy = dir_.string() + "_dense";
  fs::remove_all(copy);
  fs::copy(dir_, copy);
  const std::vector<Row> rows = trajectory(copy);
  {
    std::ofstream s(copy / "rays.csv");
    s << "t,robot,x,y\n";
    for (int k = 0; k < 20; ++k) s << rows[0].t << ",1," << k << ",0.5\n";
  }
  formsim::view::ViewLimits limits;
  limits.max_points = 10;
  const formsim::view::ViewData d = formsim::view::readViewData(copy.string(), limits);
  EXPECT_TRUE(d.rays.recorded);
  EXPECT_TRUE(d.rays.omitted);
  EXPECT_TRUE(d.rays.xy.empty());
  ASSERT_EQ(d.rays.start.size(), d.times.size() + 1);
  EXPECT_EQ(d.rays.start.back(), 0u);
  limits.max_points = 20;  // exactly the limit: kept
  const formsim::view::ViewData fits = formsim::view::readViewData(copy.string(), limits);
  EXPECT_FALSE(fits.rays.omitted);
  EXPECT_EQ(fits.rays.start.back(), 20u);
  fs::remove_all(copy);
}

TEST(ViewCommand, MissingFolderIsBadInputAndWritesNothing) {
  const fs::path missing = fs::temp_directory_path() / "formsim_view_test_no_such_run";
  fs::remove_all(missing);
  EXPECT_EQ(runFormsim("view " + missing.string()), 2);
  EXPECT_EQ(lastErr().rfind("formsim: view: ", 0), 0u) << lastErr();
  EXPECT_FALSE(fs::exists(missing));
}

TEST(ViewCommand, HelpNamesTheLayersThatNeedSensing) {
  const std::string out = (fs::temp_directory_path() / "formsim_view_help.txt").string();
  ASSERT_EQ(std::system((std::string(FORMSIM_BIN) + " view --help > " + out).c_str()), 0);
  const std::string help = formsim::test::readFile(out);
  EXPECT_NE(help.find("output.sensing: true"), std::string::npos) << help;
  EXPECT_NE(help.find("sensed.csv"), std::string::npos) << help;
}
