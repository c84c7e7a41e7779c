// Exact tests between triangles, segments, points and rays (the leaves of every BVH query).
#pragma once

#include <limits>

#include "tcc/model/pose.h"

namespace tcc::collision {

using model::Vec3;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Tri {
  Vec3 v[3];
};

/// Squared distance from \p p to triangle \p t.
double PointTriangleDistanceSq(const Vec3& p, const Tri& t);

/// Squared distance between segments [p0,p1] and [q0,q1].
double SegmentSegmentDistanceSq(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

/// Distance between two triangles; 0 when they touch or cross.
double TriangleDistance(const Tri& a, const Tri& b);

/// Whether two triangles touch or cross (cheap plane rejections first).
bool TrianglesIntersect(const Tri& a, const Tri& b);

/// TriangleDistance, or any value >= \p bound when the distance is at least \p bound (a plane
/// separates them by that much).
double TriangleDistanceBounded(const Tri& a, const Tri& b, double bound);

/// The ray parameter t >= 0 at which origin + t*dir meets triangle \p t (inclusive of edges),
/// or +inf. Rays parallel to the triangle's plane never meet it.
double RayTriangle(const Vec3& origin, const Vec3& dir, const Tri& t);

/// The first travel in [t_min, t_max] at which triangle \p a, translated by t*dir (unit),
/// touches triangle \p b, or +inf. Exact for translations: the first contact of two triangles
/// is a vertex of one on the other (6 ray tests) or an edge of one on an edge of the other
/// (9 tests). Configurations that only slide (a vertex moving in a triangle's plane, two edges
/// coplanar with the motion) are not contacts.
double TriangleSweepHit(const Tri& a, const Tri& b, const Vec3& dir, double t_min, double t_max);

}  // namespace tcc::collision
