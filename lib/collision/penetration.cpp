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
constexpr double kGapMargin = 1e-7;
// The distance queries look this far: a pair farther apart skips the exact test until one of
// them has moved this much. Larger costs more per distance query (fewer tree nodes pruned).
constexpr double kGapCap = 2e-3;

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
  if (state.apart) {
    double moved = MaxDisplacement(a, state.a, a_pose) + MaxDisplacement(b, state.b, b_pose);
    if (moved < state.gap - kGapMargin) return std::nullopt;
    state.apart = false;
  }
  // Surfaces that crossed at the last query usually still do: straight to the exact test.
  if (!state.crossed) {
    ++stats_.distances;
    double gap = std::min(PlacedDistance(a, a_pose, b, b_pose, kGapCap, scratch_), kGapCap);
    if (gap > kGapMargin) {
      state.apart = true;
      state.gap = gap;
      state.a = a_pose;
      state.b = b_pose;
      return std::nullopt;
    }
  }
  ++stats_.penetrations;
  std::optional<Penetration> p = MeshPenetration(a, a_pose, b, b_pose, max_contacts);
  state.crossed = p.has_value();
  return p;
}

}  // namespace tcc::collision
