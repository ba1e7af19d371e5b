// --vary's value lists are the items of a YAML flow sequence (issue 17): commas inside a list,
// a map or quotes do not split, and each value is kept as YAML text that --set reads back.
#include <gtest/gtest.h>

#include "cli/sweep_plan.hpp"

namespace formsim {
namespace {

std::vector<std::string> values(const std::string& arg) { return parseVary(arg).values; }

TEST(SweepVary, ScalarsAsBefore) {
  EXPECT_EQ(values("controller.rotate_obstacle_force=false,true"), (std::vector<std::string>{"false", "true"}));
  EXPECT_EQ(values("controller.k_ob=0.5, 1,2e3"), (std::vector<std::string>{"0.5", "1", "2e3"}));
  EXPECT_EQ(parseVary("controller.k_ob=0.5").key, "controller.k_ob");
}

TEST(SweepVary, ListsAreValues) {
  EXPECT_EQ(values("output.size=[320, 240],[640,480]"), (std::vector<std::string>{"[320, 240]", "[640, 480]"}));
  EXPECT_EQ(values("output.size=[320,240]"), (std::vector<std::string>{"[320, 240]"}));
  EXPECT_EQ(values("leader.path=[[0, 0], [10, 0]],[[0,0],[0,10]]"),
            (std::vector<std::string>{"[[0, 0], [10, 0]]", "[[0, 0], [0, 10]]"}));
  EXPECT_EQ(values("robot.x={a: 1, b: [2, 3]}"), (std::vector<std::string>{"{a: 1, b: [2, 3]}"}));
}

TEST(SweepVary, QuotedStringsStayStrings) {
  EXPECT_EQ(values("name=\"a,b\",c"), (std::vector<std::string>{"\"a,b\"", "c"}));
  EXPECT_EQ(values("name='1'"), (std::vector<std::string>{"\"1\""}));  // a string, not the number 1
}

TEST(SweepVary, RangesAsBefore) {
  EXPECT_EQ(values("controller.k_ob=0:1:3"), (std::vector<std::string>{"0", "0.5", "1"}));
  EXPECT_EQ(values("x={a: 1}"), (std::vector<std::string>{"{a: 1}"}));  // a map with ':' is no range
}

TEST(SweepVary, BadListsAreSyntaxErrors) {
  EXPECT_THROW(parseVary("k=[1, 2"), SweepSyntaxError);
  EXPECT_THROW(parseVary("k=1,,2"), SweepSyntaxError);
  EXPECT_THROW(parseVary("k="), SweepSyntaxError);
  EXPECT_THROW(parseVary("k=1:2"), SweepSyntaxError);
  try {
    parseVary("k=[1, 2");
  } catch (const SweepSyntaxError& e) {
    EXPECT_NE(std::string(e.what()).find("YAML list"), std::string::npos) << e.what();
  }
}

TEST(SweepVary, PlannedOverridesCarryTheListText) {
  const auto runs = planSweep({parseVary("output.size=[320, 240],[640, 480]")}, 1);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].overrides, (std::vector<std::string>{"output.size=[640, 480]"}));
}

}  // namespace
}  // namespace formsim
