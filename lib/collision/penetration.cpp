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

// The separating-axis test FCL runs on two triangles (Intersect::intersect_Triangle: both
// normals, the 9 edge-edge cross products, the 6 edge-normal cross products), with a margin:
// the axis along which the smaller mesh's triangle \p s lies beyond \p l by the most more
// than the rounding of the two computations (of the axis from the edges, and of the
// projections) could explain. Slack <= 0: the test may see them touch.
Certificate SatCertificate(const Tri& s, const Tri& l) {
  constexpr double kEps = 2.3e-16;  // a little more than one rounding of a double
  const Vec3 e[3] = {s.v[1] - s.v[0], s.v[2] - s.v[1], s.v[0] - s.v[2]};
  const Vec3 f[3] = {l.v[1] - l.v[0], l.v[2] - l.v[1], l.v[0] - l.v[2]};
  const Vec3 n = e[0].cross(e[1]), m = f[0].cross(f[1]);
  double scale = 0, extent = 0;
  for (int i = 0; i < 3; ++i) {
    scale = std::max({scale, s.v[i].cwiseAbs().maxCoeff(), l.v[i].cwiseAbs().maxCoeff()});
    extent = std::max({extent, (s.v[i] - s.v[0]).norm(), (l.v[i] - s.v[0]).norm()});
  }
  Certificate best{Vec3::Zero(), -kInfinity};
  auto test = [&](const Vec3& axis, double u_len, double v_len) {
    double len = axis.norm();
    if (!(len > 0)) return;
    // The axis is a cross product of vectors of lengths u_len and v_len whose ends carry
    // errors of about kEps * scale: its direction is off by up to that much over len, which
    // moves projections of points `extent` away by that times extent.
    double error = 64 * kEps * scale * (1 + (u_len + v_len) * extent / len);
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
  test(n, e[0].norm(), e[1].norm());
  test(m, f[0].norm(), f[1].norm());
  for (int i = 0; i < 3; ++i) {
    double ei = e[i].norm(), fi = f[i].norm();
    for (int j = 0; j < 3; ++j) test(e[i].cross(f[j]), ei, f[j].norm());
    test(e[i].cross(n), ei, n.norm());
    test(f[i].cross(m), fi, m.norm());
  }
  return best;
}

}  // namespace

// Certifies every triangle pair of the smaller mesh (placed in the larger one's frame in
// scratch_) and the larger one: node pairs far apart by their boxes, the others by FCL's
// axes. False (and no certificates) as soon as a triangle pair may touch.
bool PenetrationMemo::Certify(const TriangleBvh& s, const TriangleBvh& l,
                              std::vector<Certificate>& out) {
  ++stats_.rebuilds;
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
          if (c.slack <= kBoxGap / 2) c = SatCertificate(ts, tl);
          if (c.slack <= 0) return false;
          add(c);
        }
      }
    } else if (y.count || (!x.count && (x.box.hi - x.box.lo).squaredNorm() >=
                                           (y.box.hi - y.box.lo).squaredNorm())) {
      stack.push_back({x.first, il});
      stack.push_back({is + 1, il});
    } else {
      stack.push_back({is, y.first});
      stack.push_back({is, il + 1});
    }
  }
  out.clear();
  for (const auto& [axis, slack] : axes_) out.push_back({Vec3(axis.x, axis.y, axis.z), slack});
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
  PairState& state = pairs_[pair];
  // The smaller mesh in the frame of the larger one (both may move).
  const bool a_small = a.vertices().size() <= b.vertices().size();
  const CollisionMesh& small = a_small ? a : b;
  const CollisionMesh& large = a_small ? b : a;
  const Pose relative = (a_small ? b_pose : a_pose).Inverse() * (a_small ? a_pose : b_pose);
  // Surfaces that crossed at the last query usually still do: straight to the exact test.
  if (!state.crossed) {
    if (state.certified) {
      const Vec3 c = small.centre();
      const Vec3 shift = relative.Apply(c) - state.relative.Apply(c);
      const Eigen::Quaterniond turn =
          relative.rotation.normalized() * state.relative.rotation.normalized().conjugate();
      const double spin = 2 * std::min(1.0, turn.vec().norm()) * small.radius();
      bool holds = true;
      for (const Certificate& cert : state.certificates) {
        if (cert.slack + cert.axis.dot(shift) - spin <= 0) {
          holds = false;
          break;
        }
      }
      if (holds) return std::nullopt;
    }
    const Eigen::Matrix3d r = relative.rotation.toRotationMatrix();
    const std::vector<Vec3>& from = small.vertices();
    scratch_.vertices.resize(from.size());
    for (size_t i = 0; i < from.size(); ++i) scratch_.vertices[i] = r * from[i] + relative.position;
    small.bvh().RefitInto(&scratch_.vertices, scratch_.bvh);
    state.certified = Certify(scratch_.bvh, large.bvh(), state.certificates);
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
