// A bounding-volume hierarchy of axis-aligned boxes over one mesh's triangles in the cell
// frame, and the queries on it: surface distance, translational sweeps, rays, containment.
// The tree stores triangle indices only; the vertices stay in the mesh (and a deformed copy of
// a mesh reuses the tree with its boxes refitted).
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "tcc/collision/primitives.h"

namespace tcc::collision {

using Triangles = std::vector<std::array<uint32_t, 3>>;

struct Box {
  Vec3 lo = Vec3::Constant(kInfinity), hi = Vec3::Constant(-kInfinity);

  void Add(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void Add(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool empty() const { return !(lo.x() <= hi.x()); }
  Box Inflated(double r) const { return Box{lo.array() - r, hi.array() + r}; }
  /// The box swept by translating this one by t*dir for t in [0, length].
  Box Swept(const Vec3& dir, double length) const {
    Box b = *this;
    b.Add(Box{lo + dir * length, hi + dir * length});
    return b;
  }
  bool Overlaps(const Box& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
  double DistanceSq(const Box& o) const;
  double DistanceSq(const Vec3& p) const;
};

inline Box TriangleBox(const Tri& t) {
  Box b;
  for (const Vec3& v : t.v) b.Add(v);
  return b;
}

class TriangleBvh {
 public:
  TriangleBvh() = default;
  /// Builds the tree (median splits along the widest axis, up to 4 triangles per leaf). The
  /// arrays must outlive the tree and stay where they are.
  TriangleBvh(const std::vector<Vec3>* vertices, const Triangles* triangles);

  bool empty() const { return order_.empty(); }
  size_t size() const { return order_.size(); }
  const Box& bounds() const { return nodes_.empty() ? kEmptyBox : nodes_[0].box; }
  /// The triangle in tree slot \p slot, and its index in the mesh.
  Tri triangle(uint32_t slot) const {
    const auto& t = (*triangles_)[order_[slot]];
    const std::vector<Vec3>& v = *vertices_;
    return Tri{{v[t[0]], v[t[1]], v[t[2]]}};
  }
  uint32_t index(uint32_t slot) const { return order_[slot]; }

  struct Node {
    Box box;
    uint32_t first = 0;  // first slot (leaf) or right child (inner); left child = index + 1
    uint32_t count = 0;  // > 0: leaf with this many triangles
  };
  const std::vector<Node>& nodes() const { return nodes_; }

  /// The same tree over other positions of the same mesh's vertices (\p vertices, e.g. shrunk),
  /// written to \p out (whose memory is reused): the boxes are refitted, the topology kept.
  void RefitInto(const std::vector<Vec3>* vertices, TriangleBvh& out) const;

 private:
  uint32_t Build(std::vector<uint32_t>& order, const std::vector<Vec3>& centroids, uint32_t begin,
                 uint32_t end);

  static const Box kEmptyBox;
  const std::vector<Vec3>* vertices_ = nullptr;
  const Triangles* triangles_ = nullptr;
  std::vector<uint32_t> order_;  // tree slot -> triangle index
  std::vector<Node> nodes_;
};

/// The smallest distance between the two surfaces if it is at most \p max_distance, else +inf.
/// \p pairs (if given) counts the triangle pairs tested.
double SurfaceDistance(const TriangleBvh& a, const TriangleBvh& b, double max_distance,
                       size_t* pairs = nullptr);

/// Whether the two surfaces touch or cross anywhere.
bool SurfacesIntersect(const TriangleBvh& a, const TriangleBvh& b, size_t* pairs = nullptr);

/// Visits every triangle pair whose boxes overlap (inflated by \p margin); \p visit(ta, tb)
/// returns false to stop.
template <typename Visit>
void ForEachNearPair(const TriangleBvh& a, const TriangleBvh& b, double margin, Visit&& visit);

/// The first travel t in [t_min, t_max] at which \p moving, translated by t*dir (unit), touches
/// \p fixed; +inf if it never does. With a facing sign (+1: the winding normals point out of the
/// solid, -1: into it; 0: not a solid) only the moving part's faces that face the motion (or are
/// parallel to it) and the fixed part's faces that face back are tested: the first contact of two
/// solids that start apart is always between such faces.
double SweepHit(const TriangleBvh& moving, const TriangleBvh& fixed, const Vec3& dir, double t_min,
                double t_max, size_t* pairs = nullptr, int moving_facing = 0, int fixed_facing = 0);

/// The first t >= 0 at which origin + t*dir meets the surface, or +inf.
double RayHit(const TriangleBvh& mesh, const Vec3& origin, const Vec3& dir,
              double t_max = kInfinity);

/// Inside the closed surface (parity of crossings, majority of three rays).
bool ContainsPoint(const TriangleBvh& mesh, const Vec3& p);

/// The distance from \p p to the surface.
double PointDistance(const TriangleBvh& mesh, const Vec3& p);

// ---- template implementation

/// One step down a simultaneous descent of two trees from the node pair (ia, ib), neither
/// pair a leaf pair: the larger inner node is split (a leaf never is), and both child pairs
/// are pushed.
inline void PushChildPairs(const TriangleBvh::Node& x, const TriangleBvh::Node& y, uint32_t ia,
                           uint32_t ib, std::vector<std::pair<uint32_t, uint32_t>>* stack) {
  if (y.count ||
      (!x.count && (x.box.hi - x.box.lo).squaredNorm() >= (y.box.hi - y.box.lo).squaredNorm())) {
    stack->push_back({x.first, ib});
    stack->push_back({ia + 1, ib});
  } else {
    stack->push_back({ia, y.first});
    stack->push_back({ia, ib + 1});
  }
}

template <typename Visit>
void ForEachNearPair(const TriangleBvh& a, const TriangleBvh& b, double margin, Visit&& visit) {
  if (a.empty() || b.empty()) return;
  const auto& na = a.nodes();
  const auto& nb = b.nodes();
  std::vector<std::pair<uint32_t, uint32_t>> stack{{0, 0}};
  while (!stack.empty()) {
    auto [ia, ib] = stack.back();
    stack.pop_back();
    const auto &x = na[ia], &y = nb[ib];
    if (!x.box.Inflated(margin).Overlaps(y.box)) continue;
    if (x.count && y.count) {
      Tri tb[8];
      Box bb[8];
      for (uint32_t j = 0; j < y.count; ++j) {
        tb[j] = b.triangle(y.first + j);
        bb[j] = TriangleBox(tb[j]);
      }
      for (uint32_t i = 0; i < x.count; ++i) {
        Tri ta = a.triangle(x.first + i);
        Box ba = TriangleBox(ta).Inflated(margin);
        for (uint32_t j = 0; j < y.count; ++j) {
          if (!ba.Overlaps(bb[j])) continue;
          if (!visit(ta, tb[j])) return;
        }
      }
    } else {
      PushChildPairs(x, y, ia, ib, &stack);
    }
  }
}

}  // namespace tcc::collision
