// Placed queries. The penetration contacts come from FCL's mesh-mesh collision on OBBRSS trees
// (its contact points, normals and depths are what the contact simulation was tuned on); the
// distances from tcc's own trees, which are much faster for surfaces near each other. The memo
// only ever skips an FCL call whose answer is known to be "no contact", so it never changes a
// result.
#include "tcc/collision/penetration.h"

#include <algorithm>
#include <cmath>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

namespace tcc::collision {

namespace {

// How much closer than a proven gap two surfaces must stay before the exact test is skipped.
// FCL's triangle test is a separating-axis test without tolerances, so rounding is all this
// has to cover (vertex coordinates of 1 m carry errors of 1e-16 m); 0.1 um is far above it and
// far below any contact the simulation resolves.
constexpr double kGapMargin = 1e-10;
// The near list of a pair holds its triangle pairs within this distance; it is rebuilt when the
// two have moved this far. Larger lists cost more to re-measure, smaller ones are rebuilt more
// often.
constexpr double kReach = 1e-3;

fcl::Transform3d ToFcl(const Pose& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = p.rotation.toRotationMatrix();
  t.translation() = p.position;
  return t;
}

}  // namespace

struct CollisionMesh::PenetrationTree {
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> model;
};

const CollisionMesh::PenetrationTree& CollisionMesh::penetration_tree() const {
  std::call_once(penetration_once_, [this] {
    auto tree = std::make_shared<PenetrationTree>();
    tree->model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Vector3d> vertices(vertices_.begin(), vertices_.end());
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(triangles_.size());
    for (const auto& t : triangles_) triangles.emplace_back(t[0], t[1], t[2]);
    tree->model->beginModel();
    tree->model->addSubModel(vertices, triangles);
    tree->model->endModel();
    penetration_ = std::move(tree);
  });
  return *penetration_;
}

double PlacedDistance(const CollisionMesh& a, const Pose& a_pose, const CollisionMesh& b,
                      const Pose& b_pose, double max_distance, PlacedScratch& scratch) {
  if (a.bvh().empty() || b.bvh().empty()) return kInfinity;
  bool a_small = a.vertices().size() <= b.vertices().size();
  const CollisionMesh& small = a_small ? a : b;
  const CollisionMesh& large = a_small ? b : a;
  const Pose to_large = (a_small ? b_pose : a_pose).Inverse() * (a_small ? a_pose : b_pose);
  const Eigen::Matrix3d r = to_large.rotation.toRotationMatrix();
  const std::vector<Vec3>& from = small.vertices();
  scratch.vertices.resize(from.size());
  for (size_t i = 0; i < from.size(); ++i) scratch.vertices[i] = r * from[i] + to_large.position;
  small.bvh().RefitInto(&scratch.vertices, scratch.bvh);
  return SurfaceDistance(scratch.bvh, large.bvh(), max_distance);
}

std::optional<Penetration> MeshPenetration(const CollisionMesh& a, const Pose& a_pose,
                                           const CollisionMesh& b, const Pose& b_pose,
                                           size_t max_contacts) {
  if (a.triangles().empty() || b.triangles().empty() || max_contacts == 0) return std::nullopt;
  fcl::CollisionRequestd request(max_contacts, true);
  fcl::CollisionResultd result;
  fcl::collide(a.penetration_tree().model.get(), ToFcl(a_pose), b.penetration_tree().model.get(),
               ToFcl(b_pose), request, result);
  if (!result.isCollision()) return std::nullopt;
  const fcl::Contactd* deepest = nullptr;
  for (size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& c = result.getContact(i);
    if (!deepest || c.penetration_depth > deepest->penetration_depth) deepest = &c;
  }
  return Penetration{Vec3(deepest->pos), Vec3(deepest->normal), deepest->penetration_depth};
}

double MaxDisplacement(const CollisionMesh& mesh, const Pose& from, const Pose& to) {
  // A point c + u (|u| <= radius) moves by (to(c) - from(c)) + (R1 - R0) u, and
  // |(R1 - R0) u| <= |R1 R0^T - I| |u| = 2 sin(angle / 2) |u| for the relative rotation.
  const Vec3 c = mesh.centre();
  const double shift = (to.Apply(c) - from.Apply(c)).norm();
  const Eigen::Quaterniond turn = to.rotation.normalized() * from.rotation.normalized().conjugate();
  const double half_sine = std::min(1.0, turn.vec().norm());
  return shift + 2 * half_sine * mesh.radius();
}

namespace {

// The relative pose that takes the smaller mesh of a pair into the larger one's frame.
struct PairFrame {
  bool a_small;
  const CollisionMesh* small;
  const CollisionMesh* large;
  Eigen::Matrix3d r;
  Vec3 t;

  PairFrame(const CollisionMesh& a, const Pose& a_pose, const CollisionMesh& b, const Pose& b_pose)
      : a_small(a.vertices().size() <= b.vertices().size()),
        small(a_small ? &a : &b),
        large(a_small ? &b : &a) {
    const Pose to_large = (a_small ? b_pose : a_pose).Inverse() * (a_small ? a_pose : b_pose);
    r = to_large.rotation.toRotationMatrix();
    t = to_large.position;
  }
  Tri SmallTriangle(uint32_t index) const {
    const auto& tri = small->triangles()[index];
    const std::vector<Vec3>& v = small->vertices();
    return Tri{{r * v[tri[0]] + t, r * v[tri[1]] + t, r * v[tri[2]] + t}};
  }
  Tri LargeTriangle(uint32_t index) const {
    const auto& tri = large->triangles()[index];
    const std::vector<Vec3>& v = large->vertices();
    return Tri{{v[tri[0]], v[tri[1]], v[tri[2]]}};
  }
};

// Every triangle pair (index in a, index in b) whose boxes come within \p reach, and the
// smallest distance among them (+inf if none). The pairs left out are farther apart than
// \p reach.
double NearPairs(const TriangleBvh& a, const TriangleBvh& b, double reach,
                 std::vector<std::pair<uint32_t, uint32_t>>& out) {
  out.clear();
  double best = kInfinity;
  if (a.empty() || b.empty()) return best;
  const auto& na = a.nodes();
  const auto& nb = b.nodes();
  std::vector<std::pair<uint32_t, uint32_t>> stack{{0, 0}};
  while (!stack.empty()) {
    auto [ia, ib] = stack.back();
    stack.pop_back();
    const auto &x = na[ia], &y = nb[ib];
    if (!x.box.Inflated(reach).Overlaps(y.box)) continue;
    if (x.count && y.count) {
      for (uint32_t i = 0; i < x.count; ++i) {
        Tri ta = a.triangle(x.first + i);
        Box ba = TriangleBox(ta).Inflated(reach);
        for (uint32_t j = 0; j < y.count; ++j) {
          Tri tb = b.triangle(y.first + j);
          if (!ba.Overlaps(TriangleBox(tb))) continue;
          out.push_back({a.index(x.first + i), b.index(y.first + j)});
          best = std::min(best, TriangleDistanceBounded(ta, tb, best));
        }
      }
    } else if (y.count || (!x.count && (x.box.hi - x.box.lo).squaredNorm() >=
                                           (y.box.hi - y.box.lo).squaredNorm())) {
      stack.push_back({x.first, ib});
      stack.push_back({ia + 1, ib});
    } else {
      stack.push_back({ia, y.first});
      stack.push_back({ia, ib + 1});
    }
  }
  // Sorted, so that a re-measure walks the triangles in memory order.
  std::sort(out.begin(), out.end());
  return best;
}

}  // namespace

void PenetrationMemo::Rebuild(PairState& state, const CollisionMesh& a, const Pose& a_pose,
                              const CollisionMesh& b, const Pose& b_pose) {
  ++stats_.rebuilds;
  PairFrame frame(a, a_pose, b, b_pose);
  const std::vector<Vec3>& from = frame.small->vertices();
  scratch_.vertices.resize(from.size());
  for (size_t i = 0; i < from.size(); ++i) scratch_.vertices[i] = frame.r * from[i] + frame.t;
  frame.small->bvh().RefitInto(&scratch_.vertices, scratch_.bvh);
  state.reach = kReach;
  state.near_gap = NearPairs(scratch_.bvh, frame.large->bvh(), state.reach, state.near);
  state.built = true;
  state.a = state.a_near = a_pose;
  state.b = state.b_near = b_pose;
}

void PenetrationMemo::Remeasure(PairState& state, const CollisionMesh& a, const Pose& a_pose,
                                const CollisionMesh& b, const Pose& b_pose) {
  ++stats_.remeasures;
  PairFrame frame(a, a_pose, b, b_pose);
  double best = kInfinity;
  uint32_t last = UINT32_MAX;
  Tri small;
  for (auto [i, j] : state.near) {
    if (i != last) small = frame.SmallTriangle(i), last = i;
    best = std::min(best, TriangleDistanceBounded(small, frame.LargeTriangle(j), best));
    // Touching or crossing: the exact test decides, the remaining pairs do not matter.
    if (best <= kGapMargin) break;
  }
  state.near_gap = best;
  state.a_near = a_pose;
  state.b_near = b_pose;
}

std::optional<Penetration> PenetrationMemo::Query(uint64_t pair, const CollisionMesh& a,
                                                  const Pose& a_pose, const CollisionMesh& b,
                                                  const Pose& b_pose, size_t max_contacts) {
  ++stats_.queries;
  // Degenerate triangles have no normal, and the separating-axis test may then report
  // surfaces that do not meet as crossing: only the exact test gives its answer.
  if (a.has_degenerate_triangles() || b.has_degenerate_triangles()) {
    ++stats_.penetrations;
    return MeshPenetration(a, a_pose, b, b_pose, max_contacts);
  }
  PairState& state = pairs_[pair];
  // Surfaces that crossed at the last query usually still do: straight to the exact test.
  if (!state.crossed) {
    // The pairs left out of the near list were more than `reach` apart at the build; the near
    // pairs were at least `near_gap` apart at the last measure. Both bounds shrink by at most
    // how far the meshes have moved since.
    double moved = kInfinity;
    if (state.built)
      moved = MaxDisplacement(a, state.a, a_pose) + MaxDisplacement(b, state.b, b_pose);
    if (moved >= state.reach - kGapMargin) {
      Rebuild(state, a, a_pose, b, b_pose);
    } else {
      double moved_near =
          MaxDisplacement(a, state.a_near, a_pose) + MaxDisplacement(b, state.b_near, b_pose);
      if (moved_near < state.near_gap - kGapMargin) return std::nullopt;
      Remeasure(state, a, a_pose, b, b_pose);
    }
    if (state.near_gap > kGapMargin) return std::nullopt;
  }
  ++stats_.penetrations;
  std::optional<Penetration> p = MeshPenetration(a, a_pose, b, b_pose, max_contacts);
  state.crossed = p.has_value();
  return p;
}

}  // namespace tcc::collision
