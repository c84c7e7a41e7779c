#include "cell_checker.h"

#include <algorithm>
#include <array>

namespace tcc::motion {

namespace {

using model::Pose;
using model::Vec3;

// The eight corners of \p box placed at \p pose.
std::array<Vec3, 8> Corners(const collision::Box& box, const Pose& pose) {
  std::array<Vec3, 8> out;
  for (int i = 0; i < 8; ++i) {
    out[i] = pose.Apply(Vec3((i & 1) ? box.hi.x() : box.lo.x(), (i & 2) ? box.hi.y() : box.lo.y(),
                             (i & 4) ? box.hi.z() : box.lo.z()));
  }
  return out;
}

collision::Box PlacedBox(const collision::Box& local, const Pose& pose) {
  collision::Box out;
  for (const Vec3& c : Corners(local, pose)) out.Add(c);
  return out;
}

// The distance from a point to a box (0 inside).
double BoxDistance(const collision::Box& b, const Vec3& p) {
  Vec3 d = (b.lo - p).cwiseMax(p - b.hi).cwiseMax(Vec3::Zero());
  return d.norm();
}

// Whether \p a (at \p a_pose) lies inside the closed surface \p b: when their surfaces are
// apart, one vertex of a tells.
bool Inside(const collision::CollisionMesh& a, const Pose& a_pose,
            const collision::CollisionMesh& b, const Pose& b_pose) {
  if (a.vertices().empty() || b.bvh().empty()) return false;
  const Vec3 p = b_pose.Inverse().Apply(a_pose.Apply(a.vertices().front()));
  if ((p.array() < b.bounds().lo.array()).any()) return false;
  if ((p.array() > b.bounds().hi.array()).any()) return false;
  return collision::ContainsPoint(b.bvh(), p);
}

}  // namespace

CellChecker::CellChecker(const TransferProblem& problem, double margin)
    : table_(problem.table_height), margin_(margin) {
  for (const BodyPiece& b : problem.body) {
    if (!b.mesh || b.mesh->triangles.empty()) continue;
    Piece& p = pieces_.emplace_back();
    p.name = b.name;
    p.mesh = collision::MeshCache::Shared().Get(*b.mesh);
    p.in_tool = b.in_tool;
    for (const Vec3& c : Corners(p.mesh->bounds(), b.in_tool)) {
      p.corners.push_back(c);
      radius_ = std::max(radius_, c.norm());
    }
  }
  for (const Obstacle& o : problem.obstacles) {
    if (!o.mesh || o.mesh->triangles.empty()) continue;
    Placed& p = obstacles_.emplace_back();
    p.name = o.name;
    p.mesh = collision::MeshCache::Shared().Get(*o.mesh);
    p.pose = o.pose;
    p.box = PlacedBox(p.mesh->bounds(), o.pose);
    obstacle_bounds_.Add(p.box);
    p.box = p.box.Inflated(margin);
  }
}

bool CellChecker::AboveTable(const Piece& p, const Pose& pose) const {
  const double floor = table_ + margin_;
  // The box's corners bound the mesh from below; only a box that dips under the floor needs
  // the vertices themselves.
  double lowest = std::numeric_limits<double>::infinity();
  for (const Vec3& c : p.corners) lowest = std::min(lowest, pose.Apply(c).z());
  if (lowest > floor) return true;
  const Pose placed = pose * p.in_tool;
  const Eigen::Matrix3d r = placed.rotation.toRotationMatrix();
  const double dz = placed.position.z();
  for (const Vec3& v : p.mesh->vertices()) {
    if (r.row(2).dot(v) + dz <= floor) return false;
  }
  return true;
}

double CellChecker::ClearanceBound(const Pose& tool, double cap) const {
  double clearance = cap;
  for (const Piece& p : pieces_) {
    // The box's corners are below every point of the mesh.
    for (const Vec3& c : p.corners) clearance = std::min(clearance, tool.Apply(c).z() - table_);
    const Vec3 centre = (tool * p.in_tool).Apply(p.mesh->centre());
    // o.box is inflated by the margin: the distance to the box itself is at least the
    // distance to it plus the margin.
    for (const Placed& o : obstacles_)
      clearance = std::min(clearance, BoxDistance(o.box, centre) + margin_ - p.mesh->radius());
  }
  return std::max(0.0, clearance);
}

bool CellChecker::Valid(const Pose& tool, std::vector<std::string>* hits) {
  ++checks_;
  bool valid = true;
  for (const Piece& p : pieces_) {
    if (!AboveTable(p, tool)) {
      if (!hits) return false;
      valid = false;
      hits->push_back("the table");
    }
    const Pose placed = tool * p.in_tool;
    const Vec3 centre = placed.Apply(p.mesh->centre());
    for (const Placed& o : obstacles_) {
      if (BoxDistance(o.box, centre) > p.mesh->radius()) continue;
      double d = collision::PlacedDistance(*p.mesh, placed, *o.mesh, o.pose, margin_, scratch_);
      // Apart surfaces may still be one inside the other (a body that starts in a part).
      if (d <= margin_ || Inside(*p.mesh, placed, *o.mesh, o.pose) ||
          Inside(*o.mesh, o.pose, *p.mesh, placed)) {
        if (!hits) return false;
        valid = false;
        hits->push_back(o.name);
      }
    }
  }
  if (hits) {
    std::sort(hits->begin(), hits->end());
    hits->erase(std::unique(hits->begin(), hits->end()), hits->end());
  }
  return valid;
}

double BodyBottom(const std::vector<BodyPiece>& body, const Pose& tool) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const BodyPiece& b : body) {
    if (!b.mesh) continue;
    const Pose placed = tool * b.in_tool;
    for (const Vec3& v : b.mesh->vertices) lowest = std::min(lowest, placed.Apply(v).z());
  }
  return lowest;
}

}  // namespace tcc::motion
