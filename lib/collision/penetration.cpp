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

// Certificates: a unit axis (in the larger mesh's frame) along which a part of the smaller
// mesh lies beyond a part of the larger one, and by how much more than required (the slack).
// After the smaller mesh moves relative to the larger by a centre shift dc and a rotation by
// angle theta, each of its points has moved along the axis by at least axis.dc - 2 sin(theta/2)
// radius, so the slack shrinks by at most that.
using Certificate = PenetrationMemo::Certificate;

// Node pairs whose boxes are this far apart along an axis are certified by the boxes (and
// must stay half as far apart): far enough that FCL's triangle test cannot see them touch
// whatever its rounding. Closer pairs are certified triangle pair by triangle pair, along the
// axes FCL's test uses itself.
constexpr double kBoxGap = 2e-4;

// The best of the six box axes: +e_k when the smaller mesh's box lies above the other's.
Certificate BoxCertificate(const Box& s, const Box& l) {
  Certificate best{Vec3::Zero(), -kInfinity};
  for (int k = 0; k < 3; ++k) {
    double above = s.lo[k] - l.hi[k], below = l.lo[k] - s.hi[k];
    if (above > best.slack) best = {Vec3::Unit(k), above};
    if (below > best.slack) best = {-Vec3::Unit(k), below};
  }
  best.slack -= kBoxGap / 2;
  return best;
}

// Rotations this small (rad) leave a pair's triangle certificates in force: FCL's axes are
// cross products of the triangles' edges, which turn with the mesh, and a turn this small
// moves them no more than rounding does.
constexpr double kSteadyTurn = 1e-14;

// A triangle pair whose face normals certify it by this much is not tried on the other axes.
constexpr double kEnoughSlack = 1e-5;

// The separating-axis test FCL runs on two triangles (Intersect::intersect_Triangle: both
// normals, the 9 edge-edge cross products, the 6 edge-normal cross products), with a margin:
// the axis along which the smaller mesh's triangle \p s lies beyond \p l by the most more than
// the rounding of the two computations could explain. \p scale bounds the coordinates either
// computation sees. Slack <= 0: FCL's test may see them touch.
Certificate SatCertificate(const Tri& s, const Tri& l, double scale) {
  constexpr double kEps = 2.3e-16;  // a little more than one rounding of a double
  const Vec3 e[3] = {s.v[1] - s.v[0], s.v[2] - s.v[1], s.v[0] - s.v[2]};
  const Vec3 f[3] = {l.v[1] - l.v[0], l.v[2] - l.v[1], l.v[0] - l.v[2]};
  const Vec3 n = e[0].cross(e[1]), m = f[0].cross(f[1]);
  const double le[3] = {e[0].norm(), e[1].norm(), e[2].norm()};
  const double lf[3] = {f[0].norm(), f[1].norm(), f[2].norm()};
  double extent = 0;  // FCL projects the vertices relative to the first one
  for (int i = 0; i < 3; ++i) {
    extent = std::max({extent, (s.v[i] - s.v[0]).norm(), (l.v[i] - s.v[0]).norm()});
  }
  // What one vertex may be off by in either computation: the transforms' rounding, and the
  // edges of a mesh that turned by up to kSteadyTurn.
  const double vertex_error = 64 * kEps * scale + kSteadyTurn * extent;
  Certificate best{Vec3::Zero(), -kInfinity};
  // \p sensitivity: how much the axis changes per unit of vertex error (for u x v with edge
  // errors du, dv: |du| |v| + |u| |dv|). The axis direction is then off by up to
  // vertex_error * sensitivity / |axis|, which moves a projection `extent` away by that much
  // times extent.
  auto test = [&](const Vec3& axis, double sensitivity) {
    double len = axis.norm();
    if (!(len > 0)) return;
    double error = vertex_error * (2 + sensitivity * extent / len);
    Vec3 u = axis / len;
    double s_lo = kInfinity, s_hi = -kInfinity, l_lo = kInfinity, l_hi = -kInfinity;
    for (int i = 0; i < 3; ++i) {
      double ps = u.dot(s.v[i]), pl = u.dot(l.v[i]);
      s_lo = std::min(s_lo, ps), s_hi = std::max(s_hi, ps);
      l_lo = std::min(l_lo, pl), l_hi = std::max(l_hi, pl);
    }
    if (s_lo - l_hi - error > best.slack) best = {u, s_lo - l_hi - error};
    if (l_lo - s_hi - error > best.slack) best = {-u, l_lo - s_hi - error};
  };
  // Edges are differences of two vertices (twice the vertex error); a normal n = e0 x e1
  // changes by 2 (|e0| + |e1|) per unit of vertex error.
  const double dn = 2 * (le[0] + le[1]), dm = 2 * (lf[0] + lf[1]);
  test(n, dn);
  test(m, dm);
  // A normal with this much slack lasts long enough; the 15 other axes cost 90% of the test.
  if (best.slack > kEnoughSlack) return best;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) test(e[i].cross(f[j]), 2 * (le[i] + lf[j]));
    test(e[i].cross(n), 2 * n.norm() + le[i] * dn);
    test(f[i].cross(m), 2 * m.norm() + lf[i] * dm);
  }
  return best;
}

}  // namespace

// Certifies every triangle pair of the smaller mesh (placed in the larger one's frame in
// scratch_) and the larger one: node pairs far apart by their boxes, the others by FCL's
// axes. False (and no certificates) as soon as a triangle pair may touch.
bool PenetrationMemo::Certify(const TriangleBvh& s, const TriangleBvh& l, double scale,
                              PairState& state) {
  ++stats_.rebuilds;
  state.steady_turn = false;
  // One certificate per distinct axis (the smallest slack): meshes of planar faces give few.
  axes_.clear();
  auto add = [&](const Certificate& c) {
    auto [it, fresh] = axes_.try_emplace(AxisKey{c.axis.x(), c.axis.y(), c.axis.z()}, c.slack);
    if (!fresh) it->second = std::min(it->second, c.slack);
  };
  const auto& ns = s.nodes();
  const auto& nl = l.nodes();
  std::vector<std::pair<uint32_t, uint32_t>>& stack = stack_;
  stack.assign(1, {0, 0});
  while (!stack.empty()) {
    auto [is, il] = stack.back();
    stack.pop_back();
    const auto &x = ns[is], &y = nl[il];
    Certificate box = BoxCertificate(x.box, y.box);
    if (box.slack > kBoxGap / 2) {
      add(box);
      continue;
    }
    if (x.count && y.count) {
      for (uint32_t i = 0; i < x.count; ++i) {
        Tri ts = s.triangle(x.first + i);
        Box bs = TriangleBox(ts);
        for (uint32_t j = 0; j < y.count; ++j) {
          Tri tl = l.triangle(y.first + j);
          Certificate c = BoxCertificate(bs, TriangleBox(tl));
          if (c.slack <= kBoxGap / 2) {
            c = SatCertificate(ts, tl, scale);
            state.steady_turn = true;
          }
          if (c.slack <= 0) return false;
          add(c);
        }
      }
    } else {
      PushChildPairs(x, y, is, il, &stack);
    }
  }
  state.certificates.clear();
  for (const auto& [axis, slack] : axes_) {
    state.certificates.push_back({Vec3(axis.x, axis.y, axis.z), slack});
  }
  return true;
}

bool PenetrationMemo::Holds(const PairState& state, const CollisionMesh& small,
                            const Pose& relative) const {
  const Vec3 c = small.centre();
  const Vec3 shift = relative.Apply(c) - state.relative.Apply(c);
  const Eigen::Quaterniond turn =
      relative.rotation.normalized() * state.relative.rotation.normalized().conjugate();
  const double half_sine = std::min(1.0, turn.vec().norm());
  if (state.steady_turn && 2 * half_sine > kSteadyTurn) return false;
  const double spin = 2 * half_sine * small.radius();
  for (const Certificate& cert : state.certificates) {
    if (cert.slack + cert.axis.dot(shift) - spin <= 0) return false;
  }
  return true;
}

std::optional<Penetration> PenetrationMemo::Query(uint64_t pair, const CollisionMesh& a,
                                                  const Pose& a_pose, const CollisionMesh& b,
                                                  const Pose& b_pose, size_t max_contacts) {
  ++stats_.queries;
  // Degenerate triangles have no normal, and FCL's separating-axis test may then report
  // surfaces that do not meet as crossing: only the exact test gives its answer.
  if (a.has_degenerate_triangles() || b.has_degenerate_triangles()) {
    ++stats_.penetrations;
    return MeshPenetration(a, a_pose, b, b_pose, max_contacts);
  }
  if (a.bvh().empty() || b.bvh().empty()) return std::nullopt;
  PairState& state = pairs_[pair];
  // The smaller mesh in the frame of the larger one (both may move).
  const bool a_small = a.vertices().size() <= b.vertices().size();
  const CollisionMesh& small = a_small ? a : b;
  const CollisionMesh& large = a_small ? b : a;
  const Pose relative = (a_small ? b_pose : a_pose).Inverse() * (a_small ? a_pose : b_pose);
  // Surfaces that crossed at the last query usually still do: straight to the exact test.
  if (!state.crossed) {
    if (state.certified && Holds(state, small, relative)) return std::nullopt;
    const Eigen::Matrix3d r = relative.rotation.toRotationMatrix();
    const std::vector<Vec3>& from = small.vertices();
    scratch_.vertices.resize(from.size());
    for (size_t i = 0; i < from.size(); ++i) scratch_.vertices[i] = r * from[i] + relative.position;
    small.bvh().RefitInto(&scratch_.vertices, scratch_.bvh);
    // Every coordinate either computation sees is within this of the origin.
    const double scale =
        small.bounds().lo.cwiseAbs().cwiseMax(small.bounds().hi.cwiseAbs()).norm() +
        large.bounds().lo.cwiseAbs().cwiseMax(large.bounds().hi.cwiseAbs()).norm() +
        relative.position.norm() + a_pose.position.norm() + b_pose.position.norm();
    state.certified = Certify(scratch_.bvh, large.bvh(), scale, state);
    state.relative = relative;
    if (state.certified) return std::nullopt;
  }
  state.certified = false;
  ++stats_.penetrations;
  std::optional<Penetration> p = MeshPenetration(a, a_pose, b, b_pose, max_contacts);
  state.crossed = p.has_value();
  return p;
}

}  // namespace tcc::collision
