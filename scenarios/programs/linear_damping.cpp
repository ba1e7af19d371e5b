// linear_damping: a scenario as a C++ program with a control law of its own (docs/library.md).
//
// The potential-field controller of THESIS-NOTES §2 with the damping replaced by a linear
// viscous damping on the velocity relative to the leader,
//
//     F_D = −c (p − v_VL),   c = 2 ζ √k_VL   [1/s],
//
// instead of the thesis's −k_f p / √(1 + ‖p‖) (eq. 3.18), which a scenario file cannot
// change. For one robot without neighbours the handle error then obeys the linear
// oscillator ë = −k_VL e − c ė, critically damped at ζ = 1: it settles without overshoot
// as fast as the leader spring allows (e(t) = e₀ (1 + ω t) e^(−ω t), ω = √k_VL, from rest).
//
// Simulation has no hook for a user's control law (its controller is private), so this
// program drives the library's pieces itself: PhysicsWorld (bodies, wheel constraint,
// sensing, contacts), sampleLeader, handleState, potentialControl for the other terms
// (k_f set to 0), saturate, and feedbackLinearize (eq. 2.5). The step is Simulation's:
// sense every robot, then compute every command from that snapshot, then apply, step,
// drain the contacts.
//
//   linear_damping [SCENARIO] [--zeta Z] [--tolerance M] [--set KEY=VALUE]... [--seed N] [--json]
//
// Prints the final formation and shape errors, the largest rise of the formation error from
// one step to the next (0 for a monotone approach) and the collisions. Exit status: 0 when
// the final formation error is below the tolerance, 1 when not (or the run diverged), 2 bad
// input (scenario, arguments, or a scenario that is not a potential-field one or that uses
// leader.pacing, which this program does not implement).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/leader_path.hpp"
#include "core/metrics.hpp"
#include "core/potential_controller.hpp"
#include "core/robot_model.hpp"
#include "core/saturation.hpp"
#include "physics/physics_world.hpp"
#include "scenario/loader.hpp"

namespace {

using formsim::Vec2;

struct Outcome {
  double end_time = 0;                       ///< [s]
  double formation_error = 0, shape_error = 0;  ///< [m] at the end
  double max_rise = 0;                       ///< [m] largest e_{k+1} − e_k over the run, >= 0
  std::optional<double> first_below;         ///< [s] first time the error was below the tolerance
  std::int64_t robot_robot = 0, robot_obstacle = 0;
  std::string failure;
};

std::vector<formsim::RobotBodyDef> bodies(const formsim::ScenarioSpec& spec) {
  std::vector<formsim::RobotBodyDef> defs(static_cast<std::size_t>(spec.count), spec.robot);
  for (std::size_t i = 0; i < defs.size(); ++i) defs[i].initial = spec.start.states[i];
  return defs;
}

Outcome run(const formsim::ScenarioSpec& spec, double zeta, double tolerance) {
  formsim::PhysicsConfig config;
  config.velocity_iterations = spec.sim.velocity_iterations;
  config.position_iterations = spec.sim.position_iterations;
  config.seed = spec.seed;
  formsim::PhysicsWorld world(config, spec.obstacles, bodies(spec));

  const auto n = static_cast<std::size_t>(spec.count);
  const formsim::PotentialGains& gains = spec.controller.potential;
  // The library computes every term but the damping; saturation is applied here, after the
  // custom damping is added (eq. 3.19–3.21 order: sum, then saturate).
  formsim::PotentialGains others = gains;
  others.k_f = 0.0;
  others.saturation = std::numeric_limits<double>::infinity();
  const double c = 2.0 * zeta * std::sqrt(gains.k_vl);  // [1/s]
  const auto& offsets = spec.formation.formation.offsets;
  const auto& neighbors = spec.formation.formation.neighbors;  // empty: no neighbours at all
  const double avoid_radius = gains.robot_avoid_radius;

  std::vector<formsim::RobotParams> params(n);
  for (std::size_t i = 0; i < n; ++i) params[i] = world.effectiveParams(static_cast<int>(i));
  std::vector<formsim::UnicycleState> states(n);
  std::vector<Vec2> p_WH(n), v_WH(n), offset_W(n), nbr_p, nbr_o, obstacle_points, nearby;
  std::vector<formsim::SensedObstacle> sensed;
  std::vector<formsim::WheelInput> inputs(n);
  std::vector<int> ids;

  const auto steps = static_cast<std::int64_t>(std::llround(spec.sim.duration / spec.sim.dt));
  Outcome out;
  std::optional<double> previous_error;
  for (std::int64_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * spec.sim.dt;
    const formsim::LeaderSample leader = formsim::sampleLeader(spec.leader, t);
    const double frame = spec.formation.frame == formsim::OffsetFrame::Leader ? leader.heading : 0.0;

    // Sense: every robot read before any command exists.
    for (std::size_t i = 0; i < n; ++i) {
      states[i] = world.robotState(static_cast<int>(i));
      const formsim::HandleState h = formsim::handleState(states[i], params[i].handle_length);
      p_WH[i] = h.p_WH;
      v_WH[i] = h.v_WH;
      offset_W[i] = formsim::rotate(offsets[i], frame);
    }
    const double error = formsim::formationError(p_WH, leader.p_WVL, offset_W);
    out.end_time = t;
    out.formation_error = error;
    out.shape_error = formsim::shapeError(p_WH, offset_W);
    if (!std::isfinite(error)) {
      out.failure = "the formation error is not finite at t = " + std::to_string(t) + " s";
      break;
    }
    if (previous_error) out.max_rise = std::max(out.max_rise, error - *previous_error);
    previous_error = error;
    if (!out.first_below && error < tolerance) out.first_below = t;
    if (k == steps) break;

    // Control: each command a function of the snapshot above.
    for (std::size_t i = 0; i < n; ++i) {
      nbr_p.clear();
      nbr_o.clear();
      if (!neighbors.empty()) {
        for (int j : neighbors[i]) {
          nbr_p.push_back(p_WH[static_cast<std::size_t>(j)]);
          nbr_o.push_back(offset_W[static_cast<std::size_t>(j)]);
        }
      }
      world.sense(static_cast<int>(i), static_cast<std::uint64_t>(k), sensed);
      obstacle_points.clear();
      for (const formsim::SensedObstacle& s : sensed) obstacle_points.push_back(s.p_W);
      nearby.clear();
      if (avoid_radius > 0.0) {
        world.robotsNear(p_WH[i], avoid_radius + params[i].handle_length, ids);
        for (int j : ids) {
          const auto m = static_cast<std::size_t>(j);
          if (m != i && (p_WH[m] - p_WH[i]).norm() < avoid_radius) nearby.push_back(p_WH[m]);
        }
      }
      formsim::PotentialObservation obs;
      obs.p_WH = p_WH[i];
      obs.v_WH = v_WH[i];
      obs.p_WVL = leader.p_WVL;
      obs.v_WVL = leader.v_WVL;
      obs.a_WVL = leader.a_WVL;
      obs.offset_W = offset_W[i];
      obs.neighbor_p_WH = nbr_p;
      obs.neighbor_offset_W = nbr_o;
      obs.obstacle_points_W = obstacle_points;
      obs.nearby_robot_p_WH = nearby;
      const formsim::PotentialTerms terms = formsim::potentialControl(obs, others);
      const Vec2 f_d = -c * (v_WH[i] - leader.v_WVL);  // the custom damping
      const Vec2 u = formsim::saturate(terms.net + f_d, gains.saturation, gains.saturation_mode);
      inputs[i] = formsim::feedbackLinearize(states[i], params[i], u);  // eq. 2.5
    }

    // Apply, step, drain.
    world.applyInputs(inputs);
    world.step(spec.sim.dt);
    for (const formsim::ContactEvent& e : world.newContacts()) {
      ++(e.kind == formsim::ContactKind::RobotRobot ? out.robot_robot : out.robot_obstacle);
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario = FORMSIM_DEFAULT_SCENARIO;  // set by scenarios/CMakeLists.txt
  double zeta = 1.0;
  std::optional<double> tolerance_arg;
  std::vector<std::string> overrides;
  std::optional<long long> seed;
  bool json = false;
  CLI::App app{"Run a potential-field scenario with linear damping relative to the leader"};
  app.add_option("scenario", scenario, "scenario file (YAML, docs/scenario-format.md)")->capture_default_str();
  app.add_option("--zeta", zeta, "damping ratio ζ of the leader spring: c = 2 ζ √k_vl (1 = critical)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--tolerance", tolerance_arg, "formation error bound [m] (default: output.convergence_tolerance)")
      ->check(CLI::PositiveNumber);
  app.add_option("--set", overrides, "override a scenario key: KEY=VALUE; repeatable")->type_name("KEY=VALUE");
  app.add_option("--seed", seed, "replace the scenario's seed")->check(CLI::NonNegativeNumber);
  app.add_flag("--json", json, "print the outcome as one JSON object on stdout");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  formsim::ScenarioSpec spec;
  try {
    formsim::LoadOptions load;
    load.overrides = overrides;
    if (seed) load.seed = static_cast<std::uint64_t>(*seed);
    spec = formsim::loadScenarioFile(scenario, load);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "linear_damping: %s\n", e.what());
    return 2;
  }
  if (spec.controller.type != formsim::ControllerType::Potential) {
    std::fprintf(stderr, "linear_damping: %s: needs controller.type potential\n", spec.source.c_str());
    return 2;
  }
  if (spec.pacing.enabled) {
    // Pacing couples the leader to the robots (Simulation integrates the paced arc length);
    // this program samples the leader by time only, so it would run a different scenario.
    std::fprintf(stderr, "linear_damping: %s: leader.pacing is not supported by this program\n", spec.source.c_str());
    return 2;
  }
  if (!std::isfinite(zeta)) {
    std::fprintf(stderr, "linear_damping: --zeta must be finite\n");
    return 2;
  }
  const double tolerance = tolerance_arg.value_or(spec.output.convergence_tolerance);

  Outcome out;
  try {
    out = run(spec, zeta, tolerance);
  } catch (const std::exception& e) {
    out.failure = e.what();
  }
  const bool ok = out.failure.empty() && out.formation_error < tolerance;

  if (json) {
    nlohmann::json j = {{"scenario", spec.name},
                        {"zeta", zeta},
                        {"damping", 2.0 * zeta * std::sqrt(spec.controller.potential.k_vl)},
                        {"end_time", out.end_time},
                        {"tolerance", tolerance},
                        {"formation_error", out.formation_error},
                        {"shape_error", out.shape_error},
                        {"max_rise", out.max_rise},
                        {"first_below", out.first_below ? nlohmann::json(*out.first_below) : nlohmann::json(nullptr)},
                        {"collisions", {{"robot_robot", out.robot_robot}, {"robot_obstacle", out.robot_obstacle}}}};
    if (!out.failure.empty()) j["failure"] = out.failure;
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("scenario %s (%s), linear damping c = %g 1/s (zeta %g)\n", spec.name.c_str(), spec.source.c_str(),
                2.0 * zeta * std::sqrt(spec.controller.potential.k_vl), zeta);
    if (!out.failure.empty()) std::printf("failed at t = %.3f s: %s\n", out.end_time, out.failure.c_str());
    std::printf("t = %.3f s: formation error %.6f m, shape error %.6f m (tolerance %g m: %s)\n", out.end_time,
                out.formation_error, out.shape_error, tolerance, ok ? "formed" : "not formed");
    if (out.first_below) std::printf("first below the tolerance at t = %.3f s\n", *out.first_below);
    std::printf("largest step-to-step rise of the error %.3g m\n", out.max_rise);
    std::printf("collisions: robot-robot %lld, robot-obstacle %lld\n", static_cast<long long>(out.robot_robot),
                static_cast<long long>(out.robot_obstacle));
  }
  return ok ? 0 : 1;
}
