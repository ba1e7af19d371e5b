#include "physics/detail/contact_recorder.hpp"

#include <algorithm>
#include <cassert>
#include <tuple>
#include <utility>

#include "physics/detail/box2d_tags.hpp"

namespace formsim::detail {

std::uint64_t ContactRecorder::Pair::key() const {
  // kind in bit 63, a in bits 32..62, b in bits 0..31: indices are non-negative ints.
  return (static_cast<std::uint64_t>(kind == ContactKind::RobotObstacle) << 63) |
         (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint64_t>(static_cast<std::uint32_t>(b));
}

ContactRecorder::Pair ContactRecorder::classify(const b2Contact& contact) {
  const b2Fixture& fa = *contact.GetFixtureA();
  const b2Fixture& fb = *contact.GetFixtureB();
  Pair p;
  if (isRobot(fa) && isRobot(fb)) {
    p.valid = true;
    p.kind = ContactKind::RobotRobot;
    p.a = std::min(tagIndex(fa), tagIndex(fb));
    p.b = std::max(tagIndex(fa), tagIndex(fb));
  } else if (isRobot(fa) && isObstacle(fb)) {
    p = Pair{true, ContactKind::RobotObstacle, tagIndex(fa), tagIndex(fb)};
  } else if (isObstacle(fa) && isRobot(fb)) {
    p = Pair{true, ContactKind::RobotObstacle, tagIndex(fb), tagIndex(fa)};
  }
  // Obstacle-obstacle contacts cannot exist (static bodies, and the filter masks them out).
  assert(!p.valid || (p.a >= 0 && p.b >= 0));
  return p;
}

void ContactRecorder::BeginContact(b2Contact* contact) {
  const Pair p = classify(*contact);
  if (!p.valid) return;
  if (touching_[p.key()]++ == 0) pending_.push_back(ContactEvent{0.0, p.kind, p.a, p.b});
}

void ContactRecorder::EndContact(b2Contact* contact) {
  const Pair p = classify(*contact);
  if (!p.valid) return;
  auto it = touching_.find(p.key());
  // Box2D calls EndContact only for contacts it reported with BeginContact.
  assert(it != touching_.end() && it->second > 0);
  if (it == touching_.end()) return;
  if (--it->second == 0) touching_.erase(it);
}

void ContactRecorder::drain(double time, std::vector<ContactEvent>& out) {
  out.clear();
  std::swap(out, pending_);
  for (ContactEvent& e : out) e.time = time;
  std::sort(out.begin(), out.end(), [](const ContactEvent& x, const ContactEvent& y) {
    return std::tuple(static_cast<int>(x.kind), x.a, x.b) < std::tuple(static_cast<int>(y.kind), y.a, y.b);
  });
}

}  // namespace formsim::detail
