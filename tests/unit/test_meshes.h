// Closed, outward-oriented test meshes (metres, part-local): boxes, cylinders and a square
// plate with one round hole, built like examples/generator/meshes.py.
#pragma once

#include <cmath>

#include "tcc/model/part.h"
#include "tcc/model/pose.h"

namespace tcc::testing {

using model::Mesh;
using model::Vec3;

inline void AddTri(Mesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& outward) {
  auto index = [&](const Vec3& p) {
    for (size_t i = 0; i < m.vertices.size(); ++i) {
      if (m.vertices[i] == p) return static_cast<uint32_t>(i);
    }
    m.vertices.push_back(p);
    return static_cast<uint32_t>(m.vertices.size() - 1);
  };
  Vec3 n = (b - a).cross(c - a);
  if (n.dot(outward) < 0)
    m.triangles.push_back({index(a), index(c), index(b)});
  else
    m.triangles.push_back({index(a), index(b), index(c)});
}

inline void AddQuad(Mesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                    const Vec3& outward) {
  AddTri(m, a, b, c, outward);
  AddTri(m, a, c, d, outward);
}

inline void Finish(Mesh& m) {
  m.min = m.max = m.vertices[0];
  for (const Vec3& v : m.vertices) {
    m.min = m.min.cwiseMin(v);
    m.max = m.max.cwiseMax(v);
  }
}

// Points on a circle, starting at the same angle for every radius so that a peg's polygon is
// the hole's polygon scaled (as CAD tessellations of coaxial circles usually are).
inline Vec3 CirclePoint(double r, int i, int n, double z) {
  double a = -0.75 * M_PI + 2 * M_PI * (i % n) / n;
  return Vec3(r * std::cos(a), r * std::sin(a), z);
}

// Point i of n spaced evenly along the perimeter of the s x s square, from its lower-left corner.
inline Vec3 SquarePoint(double s, int i, int n, double z) {
  int k = n / 4, side = (i % n) / k, j = (i % n) % k;
  double t = static_cast<double>(j) / k, h = s / 2;
  Vec3 c[4] = {Vec3(-h, -h, z), Vec3(h, -h, z), Vec3(h, h, z), Vec3(-h, h, z)};
  return c[side] + (c[(side + 1) % 4] - c[side]) * t;
}

inline Mesh MakeBox(double sx, double sy, double sz) {
  Mesh m;
  double x = sx / 2, y = sy / 2;
  Vec3 p[8];
  for (int i = 0; i < 8; ++i) p[i] = Vec3(i & 1 ? x : -x, i & 2 ? y : -y, i & 4 ? sz : 0);
  AddQuad(m, p[0], p[1], p[3], p[2], -Vec3::UnitZ());
  AddQuad(m, p[4], p[5], p[7], p[6], Vec3::UnitZ());
  AddQuad(m, p[0], p[1], p[5], p[4], -Vec3::UnitY());
  AddQuad(m, p[2], p[3], p[7], p[6], Vec3::UnitY());
  AddQuad(m, p[0], p[2], p[6], p[4], -Vec3::UnitX());
  AddQuad(m, p[1], p[3], p[7], p[5], Vec3::UnitX());
  Finish(m);
  return m;
}

/// A cylinder on the z axis from z = 0 to h.
inline Mesh MakeCylinder(double r, double h, int n = 64) {
  Mesh m;
  Vec3 c0(0, 0, 0), c1(0, 0, h);
  for (int i = 0; i < n; ++i) {
    Vec3 a = CirclePoint(r, i, n, 0), b = CirclePoint(r, i + 1, n, 0);
    Vec3 c = CirclePoint(r, i + 1, n, h), d = CirclePoint(r, i, n, h);
    AddTri(m, c0, a, b, -Vec3::UnitZ());
    AddTri(m, c1, d, c, Vec3::UnitZ());
    Vec3 out = (a + b) / 2;
    out.z() = 0;
    AddQuad(m, a, b, c, d, out);
  }
  Finish(m);
  return m;
}

/// A square plate (side s, z from 0 to t) with a round hole of radius r on the z axis from the
/// top face, `depth` deep (a through hole when depth >= t).
inline Mesh MakePlateWithHole(double s, double t, double r, double depth, int n = 64) {
  Mesh m;
  bool through = depth >= t;
  double bottom = through ? 0 : t - depth;
  for (int i = 0; i < n; ++i) {
    // Top ring, and bottom ring or bottom fan.
    AddQuad(m, CirclePoint(r, i, n, t), SquarePoint(s, i, n, t), SquarePoint(s, i + 1, n, t),
            CirclePoint(r, i + 1, n, t), Vec3::UnitZ());
    if (through) {
      AddQuad(m, CirclePoint(r, i, n, 0), SquarePoint(s, i, n, 0), SquarePoint(s, i + 1, n, 0),
              CirclePoint(r, i + 1, n, 0), -Vec3::UnitZ());
    } else {
      AddTri(m, Vec3(0, 0, 0), SquarePoint(s, i, n, 0), SquarePoint(s, i + 1, n, 0),
             -Vec3::UnitZ());
      AddTri(m, Vec3(0, 0, bottom), CirclePoint(r, i, n, bottom), CirclePoint(r, i + 1, n, bottom),
             Vec3::UnitZ());
    }
    // The hole wall faces the axis; the outer wall faces out.
    Vec3 a = CirclePoint(r, i, n, t), b = CirclePoint(r, i + 1, n, t);
    Vec3 in = -(a + b) / 2;
    in.z() = 0;
    AddQuad(m, a, b, CirclePoint(r, i + 1, n, bottom), CirclePoint(r, i, n, bottom), in);
    Vec3 p = SquarePoint(s, i, n, 0), q = SquarePoint(s, i + 1, n, 0);
    Vec3 out = (p + q) / 2;
    out.z() = 0;
    AddQuad(m, p, q, SquarePoint(s, i + 1, n, t), SquarePoint(s, i, n, t), out);
  }
  Finish(m);
  return m;
}

/// A pose at (x, y, z), not turned: where the tests put their meshes.
inline model::Pose At(double x, double y, double z) {
  return model::Pose{Vec3(x, y, z), Eigen::Quaterniond::Identity()};
}

}  // namespace tcc::testing
