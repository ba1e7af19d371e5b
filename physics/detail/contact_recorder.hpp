#pragma once
// Private to physics/: the Box2D contact listener. It only records; nothing in the world is
// changed from inside a Box2D callback (Box2D forbids it, and it keeps the step order of
// physics_world.hpp true). Not installed.

#include <box2d/box2d.h>

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "physics/physics_world.hpp"

namespace formsim::detail {

class ContactRecorder final : public b2ContactListener {
 public:
  /// Counts one more touching Box2D contact for the (robot, robot) or (robot, obstacle) pair
  /// of the two fixtures; records an event when the pair goes from 0 to 1 touching contact.
  /// (A wall is several edge fixtures: a robot over the joint of two edges touches both, which
  /// is still one contact with the wall.)
  void BeginContact(b2Contact* contact) override;

  /// Counts one touching contact less for the pair.
  void EndContact(b2Contact* contact) override;

  /// Moves the events recorded since the last drain into `out` (cleared first), stamped with
  /// `time` [s] and sorted by (kind, a, b).
  void drain(double time, std::vector<ContactEvent>& out);

 private:
  struct Pair {
    bool valid = false;
    ContactKind kind = ContactKind::RobotRobot;
    int a = 0;
    int b = 0;
    std::uint64_t key() const;
  };
  static Pair classify(const b2Contact& contact);

  std::unordered_map<std::uint64_t, int> touching_;  // pair key -> touching Box2D contacts
  std::vector<ContactEvent> pending_;
};

}  // namespace formsim::detail
