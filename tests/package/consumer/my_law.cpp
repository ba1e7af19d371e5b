// A control law of one's own with the whole formsim command line (docs/library.md): a PD law
// on the place, u = k (q_VL + o_i − h) − 2 √k (ḣ − v_VL) (critically damped), registered as
// `controller.type: pd_place`, then runCli: `my_sim run SCENARIO --out DIR --frames ...`.
#include <cmath>
#include <memory>

#include "cli/app.hpp"
#include "core/controller_registry.hpp"

namespace {
class PdPlace final : public formsim::Controller {
 public:
  explicit PdPlace(double k) : k_(k) {}
  formsim::Command control(const formsim::Observation& o) const override {
    const formsim::Vec2 u = k_ * (o.place_W - o.handle.p_WH) - 2.0 * std::sqrt(k_) * (o.handle.v_WH - o.leader.v_WVL);
    return {formsim::CommandKind::HandleAcceleration, u};
  }

 private:
  double k_;  // [1/s²]
};
}  // namespace

int main(int argc, char** argv) {
  formsim::ControllerInfo info;
  info.name = "pd_place";
  info.summary = "critically damped PD on the place q_VL + o_i";
  info.params = {formsim::ParamDecl::number("k", "1/s^2", 1.0, formsim::ParamRange::positive(), "spring to the place")};
  info.make = [](const formsim::ParamValues& v) { return std::make_shared<const PdPlace>(v.number("k")); };
  formsim::registerController(info);
  return formsim::runCli(argc, argv);
}
