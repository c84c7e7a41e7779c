#include "tcc/collision/triangle_bvh.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tcc::collision {

const Box TriangleBvh::kEmptyBox{};

double Box::DistanceSq(const Box& o) const {
  Vec3 gap = (o.lo - hi).cwiseMax(lo - o.hi).cwiseMax(Vec3::Zero());
  return gap.squaredNorm();
}

double Box::DistanceSq(const Vec3& p) const {
  Vec3 gap = (p - hi).cwiseMax(lo - p).cwiseMax(Vec3::Zero());
  return gap.squaredNorm();
}

namespace {

constexpr uint32_t kLeafSize = 4;

// Unscaled normal by the winding.
Vec3 RawNormal(const Tri& t) { return (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]); }

}  // namespace

TriangleBvh::TriangleBvh(const std::vector<Vec3>* vertices, const Triangles* triangles)
    : vertices_(vertices), triangles_(triangles) {
  if (triangles->empty()) return;
  std::vector<uint32_t> order(triangles->size());
  std::iota(order.begin(), order.end(), 0u);
  std::vector<Vec3> centroids(triangles->size());
  for (size_t i = 0; i < triangles->size(); ++i) {
    const auto& t = (*triangles)[i];
    centroids[i] = ((*vertices)[t[0]] + (*vertices)[t[1]] + (*vertices)[t[2]]) / 3.0;
  }
  nodes_.reserve(2 * triangles->size() / kLeafSize + 2);
  order_.reserve(triangles->size());
  Build(order, centroids, 0, static_cast<uint32_t>(order.size()));
}

uint32_t TriangleBvh::Build(std::vector<uint32_t>& order, const std::vector<Vec3>& centroids,
                            uint32_t begin, uint32_t end) {
  uint32_t index = static_cast<uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Box box, cbox;
  for (uint32_t i = begin; i < end; ++i) {
    const auto& t = (*triangles_)[order[i]];
    for (uint32_t v : t) box.Add((*vertices_)[v]);
    cbox.Add(centroids[order[i]]);
  }
  nodes_[index].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[index].first = static_cast<uint32_t>(order_.size());
    nodes_[index].count = end - begin;
    for (uint32_t i = begin; i < end; ++i) order_.push_back(order[i]);
    return index;
  }
  Vec3 extent = cbox.hi - cbox.lo;
  int axis;
  extent.maxCoeff(&axis);
  uint32_t mid = begin + (end - begin) / 2;
  // Ties broken by index keep the tree (and every query result) deterministic; identical
  // centroids still split by index.
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&](uint32_t x, uint32_t y) {
                     double cx = centroids[x][axis], cy = centroids[y][axis];
                     return cx < cy || (cx == cy && x < y);
                   });
  Build(order, centroids, begin, mid);
  uint32_t right = Build(order, centroids, mid, end);
  nodes_[index].first = right;
  return index;
}

void TriangleBvh::RefitInto(const std::vector<Vec3>* vertices, TriangleBvh& out) const {
  out.vertices_ = vertices;
  out.triangles_ = triangles_;
  out.order_ = order_;
  out.nodes_ = nodes_;
  // Children follow their parent in the node array: refit from the back.
  for (size_t i = out.nodes_.size(); i-- > 0;) {
    Node& n = out.nodes_[i];
    n.box = Box{};
    if (n.count) {
      for (uint32_t k = 0; k < n.count; ++k) {
        for (uint32_t v : (*triangles_)[order_[n.first + k]]) n.box.Add((*vertices)[v]);
      }
    } else {
      n.box.Add(out.nodes_[i + 1].box);
      n.box.Add(out.nodes_[n.first].box);
    }
  }
}

bool SurfacesIntersect(const TriangleBvh& a, const TriangleBvh& b, size_t* pairs) {
  bool hit = false;
  size_t tested = 0;
  ForEachNearPair(a, b, 0.0, [&](const Tri& ta, const Tri& tb) {
    ++tested;
    hit = TrianglesIntersect(ta, tb);
    return !hit;
  });
  if (pairs) *pairs += tested;
  return hit;
}

double SurfaceDistance(const TriangleBvh& a, const TriangleBvh& b, double max_distance,
                       size_t* pairs) {
  if (a.empty() || b.empty()) return kInfinity;
  double best = kInfinity;
  double limit_sq = max_distance * max_distance;
  const auto& na = a.nodes();
  const auto& nb = b.nodes();
  std::vector<std::pair<uint32_t, uint32_t>> stack{{0, 0}};
  size_t tested = 0;
  while (!stack.empty()) {
    auto [ia, ib] = stack.back();
    stack.pop_back();
    const auto &x = na[ia], &y = nb[ib];
    double bound = std::min(limit_sq, best * best);
    if (x.box.DistanceSq(y.box) > bound) continue;
    if (x.count && y.count) {
      for (uint32_t i = 0; i < x.count; ++i) {
        Tri ta = a.triangle(x.first + i);
        for (uint32_t j = 0; j < y.count; ++j) {
          ++tested;
          double d =
              TriangleDistanceBounded(ta, b.triangle(y.first + j), std::min(best, max_distance));
          if (d < best) best = d;
        }
      }
      if (best == 0) break;
    } else {
      PushChildPairs(x, y, ia, ib, &stack);
    }
  }
  if (pairs) *pairs += tested;
  return best <= max_distance ? best : kInfinity;
}

namespace {

// The first travel t within [lo_t, hi_t] at which box a, moved by t*dir, overlaps box b;
// false if it never does.
bool SweptOverlap(const Box& a, const Box& b, const Vec3& dir, double lo_t, double hi_t,
                  double* t0) {
  double enter = lo_t, leave = hi_t;
  for (int k = 0; k < 3; ++k) {
    double d = dir[k];
    if (std::abs(d) < 1e-15) {
      if (a.lo[k] > b.hi[k] || a.hi[k] < b.lo[k]) return false;
      continue;
    }
    double t_a = (b.lo[k] - a.hi[k]) / d, t_b = (b.hi[k] - a.lo[k]) / d;
    if (t_a > t_b) std::swap(t_a, t_b);
    enter = std::max(enter, t_a);
    leave = std::min(leave, t_b);
    if (enter > leave) return false;
  }
  *t0 = enter;
  return true;
}

}  // namespace

double SweepHit(const TriangleBvh& moving, const TriangleBvh& fixed, const Vec3& dir, double t_min,
                double t_max, size_t* pairs, int moving_facing, int fixed_facing) {
  if (moving.empty() || fixed.empty()) return kInfinity;
  // Boxes grow by a hair so that hits exactly on a box face are not pruned by rounding.
  double margin = 1e-9 * (1 + fixed.bounds().hi.cwiseAbs().maxCoeff() +
                          fixed.bounds().lo.cwiseAbs().maxCoeff());
  double best = kInfinity;
  const auto& na = moving.nodes();
  const auto& nb = fixed.nodes();
  // Depth first, the child pair whose boxes meet first visited first, so that the first
  // contact is found early and prunes everything that could only meet later.
  struct Item {
    double t0;
    uint32_t a, b;
  };
  std::vector<Item> stack;
  double t_root;
  if (!SweptOverlap(na[0].box, nb[0].box.Inflated(margin), dir, t_min, t_max, &t_root))
    return kInfinity;
  stack.push_back({t_root, 0, 0});
  size_t tested = 0;
  while (!stack.empty()) {
    Item item = stack.back();
    stack.pop_back();
    if (item.t0 >= best - 2 * margin) continue;  // cannot meet (noticeably) earlier
    const auto &x = na[item.a], &y = nb[item.b];
    if (x.count && y.count) {
      // Faces turned away from the motion (moving) or towards it (fixed) cannot be hit first.
      Tri tb[kLeafSize];
      Box bb[kLeafSize];
      uint32_t nb_used = 0;
      for (uint32_t j = 0; j < y.count; ++j) {
        Tri t = fixed.triangle(y.first + j);
        if (fixed_facing * RawNormal(t).dot(dir) > 0) continue;
        tb[nb_used] = t;
        bb[nb_used++] = TriangleBox(t).Inflated(margin);
      }
      for (uint32_t i = 0; i < x.count && nb_used; ++i) {
        Tri ta = moving.triangle(x.first + i);
        if (moving_facing * RawNormal(ta).dot(dir) < 0) continue;
        Box ba = TriangleBox(ta);
        for (uint32_t j = 0; j < nb_used; ++j) {
          double t0;
          if (!SweptOverlap(ba, bb[j], dir, t_min, std::min(t_max, best), &t0)) continue;
          ++tested;
          double t = TriangleSweepHit(ta, tb[j], dir, t_min, std::min(t_max, best));
          if (t < best) best = t;
        }
      }
      continue;
    }
    uint32_t c[2][2];
    if (y.count ||
        (!x.count && (x.box.hi - x.box.lo).squaredNorm() >= (y.box.hi - y.box.lo).squaredNorm())) {
      c[0][0] = item.a + 1, c[0][1] = item.b, c[1][0] = x.first, c[1][1] = item.b;
    } else {
      c[0][0] = item.a, c[0][1] = item.b + 1, c[1][0] = item.a, c[1][1] = y.first;
    }
    double t[2];
    bool ok[2];
    for (int k = 0; k < 2; ++k) {
      ok[k] = SweptOverlap(na[c[k][0]].box, nb[c[k][1]].box.Inflated(margin), dir, t_min,
                           std::min(t_max, best), &t[k]);
    }
    int first = ok[0] && ok[1] ? (t[1] < t[0] ? 1 : 0) : ok[0] ? 0 : 1;
    int second = 1 - first;
    if (ok[second]) stack.push_back({t[second], c[second][0], c[second][1]});
    if (ok[first]) stack.push_back({t[first], c[first][0], c[first][1]});
  }
  if (pairs) *pairs += tested;
  return best;
}

namespace {

bool RayBox(const Box& b, const Vec3& o, const Vec3& inv, double t_max) {
  double t0 = 0, t1 = t_max;
  for (int k = 0; k < 3; ++k) {
    double a = (b.lo[k] - o[k]) * inv[k], c = (b.hi[k] - o[k]) * inv[k];
    if (a > c) std::swap(a, c);
    // NaN (0 * inf) when the origin lies on a slab of a zero-direction axis: treat as inside.
    if (!(a <= c)) continue;
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1 * (1 + 1e-12) + 1e-15) return false;
  }
  return true;
}

template <typename OnHit>
void ForEachRayHit(const TriangleBvh& mesh, const Vec3& origin, const Vec3& dir, double t_max,
                   OnHit&& on_hit) {
  if (mesh.empty()) return;
  Vec3 inv(1.0 / dir.x(), 1.0 / dir.y(), 1.0 / dir.z());
  double margin =
      1e-9 * (1 + mesh.bounds().hi.cwiseAbs().maxCoeff() + mesh.bounds().lo.cwiseAbs().maxCoeff());
  std::vector<uint32_t> stack{0};
  const auto& nodes = mesh.nodes();
  while (!stack.empty()) {
    uint32_t i = stack.back();
    stack.pop_back();
    const auto& n = nodes[i];
    if (!RayBox(n.box.Inflated(margin), origin, inv, t_max)) continue;
    if (n.count) {
      for (uint32_t k = 0; k < n.count; ++k) {
        double t = RayTriangle(origin, dir, mesh.triangle(n.first + k));
        if (t < kInfinity && t <= t_max) t_max = on_hit(t, t_max);
      }
    } else {
      stack.push_back(n.first);
      stack.push_back(i + 1);
    }
  }
}

}  // namespace

double RayHit(const TriangleBvh& mesh, const Vec3& origin, const Vec3& dir, double t_max) {
  double best = kInfinity;
  ForEachRayHit(mesh, origin, dir, t_max, [&](double t, double limit) {
    best = std::min(best, t);
    return std::min(limit, best);
  });
  return best;
}

bool ContainsPoint(const TriangleBvh& mesh, const Vec3& p) {
  if (mesh.empty() || mesh.bounds().DistanceSq(p) > 0) return false;
  // Directions with no simple ratios, so that rays rarely run through edges of CAD meshes.
  static const Vec3 kDirs[3] = {Vec3(0.5257311121, 0.6180339887, 0.5848790709).normalized(),
                                Vec3(-0.7071067812, 0.3090169944, 0.6360098248).normalized(),
                                Vec3(0.2679491924, -0.8660254038, -0.4226182617).normalized()};
  int inside = 0;
  for (const Vec3& d : kDirs) {
    int crossings = 0;
    ForEachRayHit(mesh, p, d, kInfinity, [&](double t, double limit) {
      if (t > 0) ++crossings;
      return limit;
    });
    inside += crossings % 2;
  }
  return inside >= 2;
}

double PointDistance(const TriangleBvh& mesh, const Vec3& p) {
  if (mesh.empty()) return kInfinity;
  double best = kInfinity;
  std::vector<uint32_t> stack{0};
  const auto& nodes = mesh.nodes();
  while (!stack.empty()) {
    uint32_t i = stack.back();
    stack.pop_back();
    const auto& n = nodes[i];
    if (n.box.DistanceSq(p) >= best) continue;
    if (n.count) {
      for (uint32_t k = 0; k < n.count; ++k)
        best = std::min(best, PointTriangleDistanceSq(p, mesh.triangle(n.first + k)));
    } else {
      // Nearer child last, so it is popped first.
      double dl = nodes[i + 1].box.DistanceSq(p), dr = nodes[n.first].box.DistanceSq(p);
      if (dl < dr) {
        stack.push_back(n.first);
        stack.push_back(i + 1);
      } else {
        stack.push_back(i + 1);
        stack.push_back(n.first);
      }
    }
  }
  return std::sqrt(best);
}

}  // namespace tcc::collision
