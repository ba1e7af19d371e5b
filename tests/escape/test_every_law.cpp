// The layers behind a C++ law registered by name (docs/safety.md, "Every law, every door"):
// controller.safety and controller.escape apply to it as to a built-in law, metrics.json has
// their keys, and a head-on swap that collides with the law alone is contact-free with the
// safety layer, for each of the three command kinds. (The Python doors: tests/python/test_layers.py.)
// Also: every command kind is one the safety layer can filter (core/controller.hpp, filterable),
// and a value outside the kinds is refused.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/controller_registry.hpp"
#include "core/robot_model.hpp"
#include "scenario/loader.hpp"
#include "sim/run.hpp"

namespace formsim {
namespace {

namespace fs = std::filesystem;

// Place tracking only, nothing keeps robots apart: ḧ = −0.4 (h − place) − 0.9 ḣ, |ḧ| <= 2,
// sent as the kind under test (the same ḧ as wheel inputs; as (v, ω) a pull toward the place).
class Track final : public Controller {
 public:
  explicit Track(CommandKind kind) : kind_(kind) {}
  Command control(const Observation& o) const override {
    Vec2 u = -0.4 * (o.handle.p_WH - o.place_W) - 0.9 * o.handle.v_WH;
    if (u.norm() > 2.0) u *= 2.0 / u.norm();
    switch (kind_) {
      case CommandKind::HandleAcceleration:
        return {kind_, u};
      case CommandKind::WheelInput: {
        const WheelInput in = feedbackLinearize(o.state, o.params, u);
        return {kind_, Vec2(in.force, in.torque)};
      }
      case CommandKind::UnicycleVelocity: {
        const Vec2 e = o.place_W - o.handle.p_WH, f(std::cos(o.state.theta), std::sin(o.state.theta));
        const double v = std::clamp(0.5 * e.dot(f), -0.8, 0.8);
        const double w = std::clamp(2.0 * (f.x() * e.y() - f.y() * e.x()) / std::max(e.norm(), 0.2), -2.0, 2.0);
        return {kind_, Vec2(v, w)};
      }
    }
    return {};
  }

 private:
  CommandKind kind_;
};

std::string lawName(CommandKind kind) { return std::string("cpp_track_") + commandKindName(kind); }

void registerTrack(CommandKind kind) {
  if (findController(lawName(kind))) return;
  ControllerInfo info;
  info.name = lawName(kind);
  info.summary = "place tracking, for the layer tests";
  info.param_noun = "a parameter of " + info.name;
  info.formation = FormationKind::Places;
  info.make = [kind](const ParamValues&) { return std::make_shared<const Track>(kind); };
  registerController(std::move(info));
}

// Two robots 10 m apart sent to each other's start around a leader at rest: head on.
std::string swap(const std::string& type, const std::string& layers) {
  std::ostringstream y;
  y << "name: swap\nsim: {dt: 0.05, duration: 30}\n"
       "robot: {radius: 0.4, handle_length: 0.2, sensor: {rays: 32, range: 3.0}}\n"
       "robots: {count: 2, start: [[-5, 0, 0], [5, 0.1, 3.14159]]}\n"
       "formation: {shape: offsets, neighbors: none, offsets: [[5, 0.1], [-5, 0]]}\n"
       "controller: {type: "
    << type << layers << "}\nleader: {position: [0, 0]}\n";
  return y.str();
}

nlohmann::json runAndRead(const std::string& yaml, const std::string& folder) {
  const fs::path dir = fs::temp_directory_path() / ("formsim_every_law_" + folder);
  fs::remove_all(dir);
  RunOptions options;
  options.out_dir = dir.string();
  options.quiet = true;
  EXPECT_EQ(runScenario(loadScenarioString(yaml, "swap.yaml"), options), kExitOk) << folder;
  std::ifstream in(dir / "metrics.json");
  nlohmann::json j = nlohmann::json::parse(in);
  fs::remove_all(dir);
  return j;
}

int contacts(const nlohmann::json& m) {
  return m["collisions"]["robot_robot"].get<int>() + m["collisions"]["robot_obstacle"].get<int>();
}

const CommandKind kKinds[] = {CommandKind::HandleAcceleration, CommandKind::UnicycleVelocity, CommandKind::WheelInput};

TEST(EveryLaw, SafetyAppliesToARegisteredCppLawOfEveryKind) {
  for (CommandKind kind : kKinds) {
    registerTrack(kind);
    const std::string name = lawName(kind);
    const nlohmann::json off = runAndRead(swap(name, ""), name + "_off");
    EXPECT_FALSE(off.contains("safety")) << name;
    EXPECT_GT(contacts(off), 0) << name;  // the law alone drives them into each other
    const nlohmann::json on = runAndRead(swap(name, ", safety: {enabled: true, margin: 0.1}"), name + "_on");
    EXPECT_EQ(on["controller"], name);
    ASSERT_TRUE(on.contains("safety")) << name;
    EXPECT_GT(on["safety"]["active_robot_steps"].get<long>(), 0) << name;
    EXPECT_EQ(contacts(on), 0) << name;
  }
}

TEST(EveryLaw, SafetyAndEscapeApplyToARegisteredCppLaw) {
  for (CommandKind kind : kKinds) {
    registerTrack(kind);
    const std::string name = lawName(kind);
    // Places given anew off: they would hand the robots back their own sides (no head-on).
    const nlohmann::json m = runAndRead(
        swap(name, ", safety: {enabled: true, margin: 0.1}, escape: {enabled: true, reassign_period: 0}"), name + "_both");
    EXPECT_TRUE(m.contains("safety")) << name;
    EXPECT_TRUE(m.contains("blocked") && m.contains("places")) << name;
    EXPECT_EQ(contacts(m), 0) << name;
  }
}

TEST(EveryLaw, EveryCommandKindCanBeFilteredAndNoOtherValue) {
  for (CommandKind kind : kKinds) EXPECT_TRUE(filterable(kind)) << commandKindName(kind);
  // A value outside the enumeration (what a future kind is until it answers) is refused.
  EXPECT_FALSE(filterable(static_cast<CommandKind>(99)));
}

}  // namespace
}  // namespace formsim
