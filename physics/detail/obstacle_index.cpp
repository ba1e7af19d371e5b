#include "physics/detail/obstacle_index.hpp"

#include "physics/detail/box2d_tags.hpp"

namespace formsim::detail {
namespace {

class Collector {
 public:
  Collector(const b2DynamicTree& tree, std::vector<const ObstacleChild*>& out) : tree_(tree), out_(out) {}
  bool QueryCallback(int32 proxy) {
    out_.push_back(static_cast<const ObstacleChild*>(tree_.GetUserData(proxy)));
    return true;  // keep querying
  }

 private:
  const b2DynamicTree& tree_;
  std::vector<const ObstacleChild*>& out_;
};

}  // namespace

ObstacleIndex::ObstacleIndex(const b2World& world) {
  for (const b2Body* b = world.GetBodyList(); b != nullptr; b = b->GetNext()) {
    if (b->GetType() != b2_staticBody) continue;
    for (const b2Fixture* f = b->GetFixtureList(); f != nullptr; f = f->GetNext()) {
      if (!isObstacle(*f)) continue;
      for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) children_.push_back(ObstacleChild{f, c, tagIndex(*f)});
    }
  }
  // children_ is complete: pointers into it stay valid from here on.
  for (ObstacleChild& oc : children_) {
    b2AABB box;
    oc.fixture->GetShape()->ComputeAABB(&box, oc.fixture->GetBody()->GetTransform(), oc.child);
    tree_.CreateProxy(box, &oc);
  }
}

void ObstacleIndex::query(const b2AABB& box, std::vector<const ObstacleChild*>& out) const {
  out.clear();
  if (children_.empty()) return;
  Collector collector(tree_, out);
  tree_.Query(&collector, box);
}

}  // namespace formsim::detail
