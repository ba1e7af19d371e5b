// linear_damping: a control law of its own in its own binary, with the whole formsim CLI.
//
// The potential-field law (docs/model.md §2) with its damping −k_f p / √(1 + ‖p‖) (eq. 3.18)
// replaced by a linear viscous damping on the velocity relative to the leader,
//     F_D = −c (p − v_VL),   c = 2 ζ √k_VL  [1/s],
// critically damped at ζ = 1: one robot's error then obeys ë = −k_VL e − c ė and settles as
// e(t) = e₀ (1 + ω t) e^(−ω t), ω = √k_VL, without overshoot. Every other term is the thesis's.
//
//   linear_damping run SCENARIO --set controller.type=linear_damping [--set controller.zeta=Z]
//       --out DIR [--frames --video --plots]        (and validate, sweep, reproduce, ...)
#include <cmath>
#include <memory>

#include "cli/app.hpp"
#include "core/potential_controller.hpp"
#include "core/saturation.hpp"

namespace {
using namespace formsim;

class LinearDamping final : public Controller {
 public:
  LinearDamping(const PotentialGains& g, double zeta)
      : others_([g] { PotentialGains o = g; o.k_f = 0.0; return o; }()), gains_(g), c_(2.0 * zeta * std::sqrt(g.k_vl)) {}
  Command control(const Observation& obs) const override {
    const PotentialTerms t = others_.terms(obs);  // every term but the damping (k_f = 0)
    const Vec2 f_d = -c_ * (obs.handle.v_WH - obs.leader.v_WVL);
    return {CommandKind::HandleAcceleration, saturate(t.net + f_d, gains_.saturation, gains_.saturation_mode)};
  }
  double nearbyRadius() const override { return gains_.robot_avoid_radius; }

 private:
  PotentialFieldController others_;
  PotentialGains gains_;
  double c_;  // [1/s]
};
}  // namespace

int main(int argc, char** argv) {
  ControllerInfo info = potentialControllerInfo();  // the same keys, less the replaced damping
  std::erase_if(info.params, [](const ParamDecl& d) { return d.name == "k_f" || d.name == "damping"; });
  info.params.push_back(ParamDecl::number("zeta", "-", 1.0, ParamRange::nonNegative(), "damping ratio: c = 2 zeta sqrt(k_vl)"));
  info.name = "linear_damping";
  info.summary = "potential field with linear damping -c (p - v_VL) relative to the leader";
  info.param_noun = "a linear_damping parameter";
  const auto make_potential = potentialControllerInfo().make;
  info.make = [make_potential](const ParamValues& v) {
    ParamValues p = v;
    p.setNumber("k_f", 0.0);
    p.setWord("damping", "absolute");
    const auto made = make_potential(p);  // kept alive while its gains are read
    const auto& law = dynamic_cast<const PotentialFieldController&>(*made);
    return std::make_shared<const LinearDamping>(law.gains(), v.number("zeta"));
  };
  registerController(info);
  return runCli(argc, argv);
}
