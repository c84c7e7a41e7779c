// The algorithms are the textbook ones (Ericson, "Real-Time Collision Detection", 5.1 and 5.3;
// Moeller and Trumbore 1997 for rays), written for doubles with inclusive edge tolerances.
#include "tcc/collision/primitives.h"

#include <algorithm>
#include <cmath>

namespace tcc::collision {

namespace {

// Barycentric slack: hits on an edge or vertex count (a conservative sweep).
constexpr double kBaryEps = 1e-9;

}  // namespace

double PointTriangleDistanceSq(const Vec3& p, const Tri& t) {
  const Vec3 &a = t.v[0], &b = t.v[1], &c = t.v[2];
  Vec3 ab = b - a, ac = c - a, ap = p - a;
  double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  Vec3 bp = p - b;
  double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    double v = d1 / (d1 - d3);
    return (p - (a + v * ab)).squaredNorm();
  }
  Vec3 cp = p - c;
  double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    double w = d2 / (d2 - d6);
    return (p - (a + w * ac)).squaredNorm();
  }
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (p - (b + w * (c - b))).squaredNorm();
  }
  double denom = va + vb + vc;
  if (denom <= 0) {  // degenerate triangle: fall back to its edges
    return std::min({SegmentSegmentDistanceSq(p, p, a, b), SegmentSegmentDistanceSq(p, p, b, c),
                     SegmentSegmentDistanceSq(p, p, c, a)});
  }
  double v = vb / denom, w = vc / denom;
  return (p - (a + ab * v + ac * w)).squaredNorm();
}

double SegmentSegmentDistanceSq(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  constexpr double kTiny = 1e-300;
  if (a <= kTiny && e <= kTiny) return r.squaredNorm();
  if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      double b = d1.dot(d2);
      double denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + d1 * s) - (q0 + d2 * t)).squaredNorm();
}

namespace {

// Does segment [p, q] cross or touch triangle t?
bool SegmentHitsTriangle(const Vec3& p, const Vec3& q, const Tri& t) {
  Vec3 d = q - p;
  double len = d.norm();
  if (len <= 0) return false;
  double hit = RayTriangle(p, d / len, t);
  return hit <= len * (1 + 1e-12);
}

}  // namespace

double TriangleDistance(const Tri& a, const Tri& b) {
  for (int i = 0; i < 3; ++i) {
    if (SegmentHitsTriangle(a.v[i], a.v[(i + 1) % 3], b)) return 0;
    if (SegmentHitsTriangle(b.v[i], b.v[(i + 1) % 3], a)) return 0;
  }
  double best = kInfinity;
  for (int i = 0; i < 3; ++i) {
    best = std::min(best, PointTriangleDistanceSq(a.v[i], b));
    best = std::min(best, PointTriangleDistanceSq(b.v[i], a));
    for (int j = 0; j < 3; ++j) {
      best = std::min(best,
                      SegmentSegmentDistanceSq(a.v[i], a.v[(i + 1) % 3], b.v[j], b.v[(j + 1) % 3]));
    }
  }
  return std::sqrt(best);
}

namespace {

// Signed distances of b's vertices from a's plane (unit normal); false for a degenerate a.
bool PlaneDistances(const Tri& a, const Tri& b, double (&d)[3]) {
  Vec3 n = (a.v[1] - a.v[0]).cross(a.v[2] - a.v[0]);
  double len = n.norm();
  if (len <= 0) return false;
  n /= len;
  for (int i = 0; i < 3; ++i) d[i] = n.dot(b.v[i] - a.v[0]);
  return true;
}

// The smallest gap a plane of one triangle proves between them (0 if neither separates).
double PlaneGap(const Tri& a, const Tri& b) {
  double gap = 0, d[3];
  if (PlaneDistances(a, b, d)) {
    double lo = std::min({d[0], d[1], d[2]}), hi = std::max({d[0], d[1], d[2]});
    gap = std::max({gap, lo, -hi});
  }
  if (PlaneDistances(b, a, d)) {
    double lo = std::min({d[0], d[1], d[2]}), hi = std::max({d[0], d[1], d[2]});
    gap = std::max({gap, lo, -hi});
  }
  return gap;
}

}  // namespace

bool TrianglesIntersect(const Tri& a, const Tri& b) {
  if (PlaneGap(a, b) > 0) return false;
  for (int i = 0; i < 3; ++i) {
    if (SegmentHitsTriangle(a.v[i], a.v[(i + 1) % 3], b)) return true;
    if (SegmentHitsTriangle(b.v[i], b.v[(i + 1) % 3], a)) return true;
  }
  // Coplanar triangles (the segment tests see no crossing): touching if a vertex of one lies
  // in the other.
  for (int i = 0; i < 3; ++i) {
    if (PointTriangleDistanceSq(a.v[i], b) == 0 || PointTriangleDistanceSq(b.v[i], a) == 0)
      return true;
  }
  return false;
}

double TriangleDistanceBounded(const Tri& a, const Tri& b, double bound) {
  double gap = PlaneGap(a, b);
  if (gap >= bound) return gap;
  return TriangleDistance(a, b);
}

double RayTriangle(const Vec3& origin, const Vec3& dir, const Tri& t) {
  Vec3 e1 = t.v[1] - t.v[0], e2 = t.v[2] - t.v[0];
  Vec3 p = dir.cross(e2);
  double det = e1.dot(p);
  // Parallel to the plane (relative test: det = dir . (e2 x e1) = |n| cos).
  double area2 = e1.cross(e2).norm();
  if (area2 <= 0 || std::abs(det) <= 1e-12 * area2) return kInfinity;
  double inv = 1.0 / det;
  Vec3 s = origin - t.v[0];
  double u = s.dot(p) * inv;
  if (u < -kBaryEps || u > 1 + kBaryEps) return kInfinity;
  Vec3 q = s.cross(e1);
  double v = dir.dot(q) * inv;
  if (v < -kBaryEps || u + v > 1 + kBaryEps) return kInfinity;
  double hit = e2.dot(q) * inv;
  return hit >= 0 ? hit : kInfinity;
}

namespace {

// Edge p0 + u*ea, translated by t*dir, meets edge q0 + w*eb: solve u*ea - w*eb + t*dir = q0 - p0.
double EdgeEdgeHit(const Vec3& p0, const Vec3& ea, const Vec3& q0, const Vec3& eb,
                   const Vec3& dir) {
  Vec3 c2 = -eb;
  Vec3 c2x3 = c2.cross(dir);
  double det = ea.dot(c2x3);
  // Edges coplanar with the motion (or parallel): sliding, not a crossing.
  double scale = ea.norm() * eb.norm();
  if (scale <= 0 || std::abs(det) <= 1e-12 * scale) return kInfinity;
  Vec3 s = q0 - p0;
  double inv = 1.0 / det;
  double u = s.dot(c2x3) * inv;
  if (u < -kBaryEps || u > 1 + kBaryEps) return kInfinity;
  double w = ea.dot(s.cross(dir)) * inv;
  if (w < -kBaryEps || w > 1 + kBaryEps) return kInfinity;
  double t = ea.dot(c2.cross(s)) * inv;
  return t;
}

}  // namespace

namespace {

// True if the three points, each moved by t * shift for t in [0, 1] (shift = dir * t_max
// projected on the plane's normal), stay strictly on one side of the plane through p0 with
// normal n: then nothing on that side can meet the plane's triangle.
bool OneSide(const Vec3& n, const Vec3& p0, const Vec3 (&pts)[3], double shift) {
  double lo = kInfinity, hi = -kInfinity;
  for (const Vec3& p : pts) {
    double d = n.dot(p - p0);
    lo = std::min({lo, d, d + shift});
    hi = std::max({hi, d, d + shift});
  }
  return lo > 0 || hi < 0;
}

}  // namespace

double TriangleSweepHit(const Tri& a, const Tri& b, const Vec3& dir, double t_min, double t_max) {
  // Cheap rejections first: the swept triangle a on one side of b's plane, or b on one side of
  // the plane of a as it moves (most pairs in a sliding fit end here).
  Vec3 na = (a.v[1] - a.v[0]).cross(a.v[2] - a.v[0]);
  Vec3 nb = (b.v[1] - b.v[0]).cross(b.v[2] - b.v[0]);
  if (OneSide(nb, b.v[0], a.v, nb.dot(dir) * t_max)) return kInfinity;
  if (OneSide(na, a.v[0], b.v, -na.dot(dir) * t_max)) return kInfinity;
  double best = kInfinity;
  auto consider = [&](double t) {
    if (t >= t_min && t <= t_max && t < best) best = t;
  };
  Vec3 back = -dir;
  for (int i = 0; i < 3; ++i) {
    consider(RayTriangle(a.v[i], dir, b));
    consider(RayTriangle(b.v[i], back, a));
  }
  for (int i = 0; i < 3; ++i) {
    Vec3 ea = a.v[(i + 1) % 3] - a.v[i];
    for (int j = 0; j < 3; ++j) {
      consider(EdgeEdgeHit(a.v[i], ea, b.v[j], b.v[(j + 1) % 3] - b.v[j], dir));
    }
  }
  return best;
}

}  // namespace tcc::collision
