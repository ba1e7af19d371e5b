// The built-in laws, registered by the registry on its first use (controller_registry.cpp).
#include "core/behavior_controller.hpp"
#include "core/consensus_controller.hpp"
#include "core/controller_registry.hpp"
#include "core/leader_follower_controller.hpp"
#include "core/graph_controller.hpp"
#include "core/potential_controller.hpp"

namespace formsim {

void registerBuiltinControllers() {
  registerController(potentialControllerInfo());
  registerController(graphControllerInfo());
  registerController(consensusControllerInfo());
  registerController(behaviorControllerInfo());
  registerController(leaderFollowerControllerInfo());
}

}  // namespace formsim
