// FCL's dynamic AABB tree over one box per part: building is O(N log N), a query visits
// O(log N + k) nodes, so the sweeps of N parts cost O(N log N) when each part has a bounded
// number of neighbours.
#include "tcc/collision/broad_phase.h"

#include <algorithm>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>

namespace tcc::collision {

namespace {

std::unique_ptr<fcl::CollisionObjectd> MakeObject(const Box& box, intptr_t id) {
  Vec3 size = (box.hi - box.lo).cwiseMax(Vec3::Constant(1e-9));
  auto shape = std::make_shared<fcl::Boxd>(size);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = (box.lo + box.hi) / 2;
  auto obj = std::make_unique<fcl::CollisionObjectd>(shape, tf);
  obj->setUserData(reinterpret_cast<void*>(id));
  obj->computeAABB();
  return obj;
}

intptr_t IdOf(fcl::CollisionObjectd* o) { return reinterpret_cast<intptr_t>(o->getUserData()); }

}  // namespace

struct BroadPhase::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
};

BroadPhase::BroadPhase(const std::vector<Box>& boxes) : impl_(std::make_unique<Impl>()) {
  std::vector<fcl::CollisionObjectd*> raw;
  for (size_t i = 0; i < boxes.size(); ++i) {
    if (boxes[i].empty()) continue;
    impl_->objects.push_back(MakeObject(boxes[i], static_cast<intptr_t>(i)));
    raw.push_back(impl_->objects.back().get());
  }
  impl_->manager.registerObjects(raw);
  impl_->manager.setup();
}

BroadPhase::~BroadPhase() = default;

std::vector<std::pair<int, int>> BroadPhase::OverlappingPairs() const {
  std::vector<std::pair<int, int>> pairs;
  impl_->manager.collide(&pairs,
                         [](fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
                           auto* out = static_cast<std::vector<std::pair<int, int>>*>(data);
                           int i = static_cast<int>(IdOf(a)), j = static_cast<int>(IdOf(b));
                           if (a->getAABB().overlap(b->getAABB()))
                             out->push_back({std::min(i, j), std::max(i, j)});
                           return false;  // keep going
                         });
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

std::vector<int> BroadPhase::Query(const Box& box) const {
  std::vector<int> hits;
  if (box.empty() || impl_->objects.empty()) return hits;
  std::unique_ptr<fcl::CollisionObjectd> query = MakeObject(box, -1);
  impl_->manager.collide(query.get(), &hits,
                         [](fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
                           auto* out = static_cast<std::vector<int>*>(data);
                           fcl::CollisionObjectd* other = IdOf(a) < 0 ? b : a;
                           fcl::CollisionObjectd* q = IdOf(a) < 0 ? a : b;
                           if (q->getAABB().overlap(other->getAABB()))
                             out->push_back(static_cast<int>(IdOf(other)));
                           return false;
                         });
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  return hits;
}

}  // namespace tcc::collision
