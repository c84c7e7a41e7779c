// The broad phase: which parts' boxes overlap (FCL's dynamic AABB tree; FCL stays in the .cpp).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "tcc/collision/triangle_bvh.h"

namespace tcc::collision {

class BroadPhase {
 public:
  /// One box per item; empty boxes (items without a mesh) never overlap anything.
  explicit BroadPhase(const std::vector<Box>& boxes);
  ~BroadPhase();
  BroadPhase(const BroadPhase&) = delete;
  BroadPhase& operator=(const BroadPhase&) = delete;

  /// Every pair (i < j) whose boxes overlap, sorted.
  std::vector<std::pair<int, int>> OverlappingPairs() const;
  /// Every item whose box overlaps \p box, sorted.
  std::vector<int> Query(const Box& box) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tcc::collision
