// The default tool's volumes (spec/motion.md "The moving body"): a two-finger gripper's body
// and the wrist and flange behind it, as boxes in the tool frame. lib/motion plans transfers
// with them and the simulator collides them with the cell. The tool frame's z points
// into the part, so the volumes lie at negative z; they start 20 mm behind the tool centre
// point, which is at most 10 mm inside the part's top (task_context.cpp's grasp), so they
// clear the part they hold.
#include "tcc/collision/tool_volumes.h"

#include <algorithm>
#include <cmath>

namespace tcc::collision {

namespace {

// A box's surface in triangles no longer than about \p cell (m) on a side: small triangles
// keep the distance queries' trees tight (a query near one big triangle tests every
// triangle of the other mesh that is near any of it).
model::Mesh BoxMesh(const model::Vec3& lo, const model::Vec3& hi, double cell) {
  model::Mesh m;
  const model::Vec3 size = hi - lo;
  int n[3];
  for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(std::ceil(size[k] / cell)));
  // Each face: the axis it faces along, its side, and its two in-plane axes in an order whose
  // cross product points out of the box.
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      if (side == 0) std::swap(u, v);
      const uint32_t base = static_cast<uint32_t>(m.vertices.size());
      for (int i = 0; i <= n[u]; ++i) {
        for (int j = 0; j <= n[v]; ++j) {
          model::Vec3 p;
          p[axis] = side ? hi[axis] : lo[axis];
          p[u] = lo[u] + size[u] * i / n[u];
          p[v] = lo[v] + size[v] * j / n[v];
          m.vertices.push_back(p);
        }
      }
      auto at = [&](int i, int j) { return base + static_cast<uint32_t>(i * (n[v] + 1) + j); };
      for (int i = 0; i < n[u]; ++i) {
        for (int j = 0; j < n[v]; ++j) {
          m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
          m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
      }
    }
  }
  m.min = lo;
  m.max = hi;
  return m;
}

}  // namespace

const ToolVolumes& DefaultToolVolumes() {
  static const ToolVolumes volumes{
      BoxMesh(model::Vec3(-0.04, -0.015, -0.09), model::Vec3(0.04, 0.015, -0.02), 0.02),
      BoxMesh(model::Vec3(-0.035, -0.035, -0.19), model::Vec3(0.035, 0.035, -0.09), 0.02)};
  return volumes;
}

}  // namespace tcc::collision
