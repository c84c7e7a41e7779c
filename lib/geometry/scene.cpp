// The scene: every part's collision geometry in the assembled state, and the deformed copy of
// one part at a time that overlap checks and sweeps use.
#include "scene.h"

#include <cmath>

#include "tcc/support/strings.h"

#include "parallel.h"

namespace tcc::geometry {

using model::Part;

std::string FormatVector(const Vec3& v) {
  std::vector<std::string> parts;
  for (int i = 0; i < 3; ++i) parts.push_back(FormatDouble(std::round(v[i] * 1e9) / 1e9 + 0.0));
  return "[" + Join(parts, ", ") + "]";
}

std::string FormatMm(double metres) { return FormatSignificant(metres * 1000, 3) + " mm"; }

Scene BuildScene(const model::Project& project, const std::vector<model::TaskMotion>& motions,
                 unsigned threads) {
  Scene scene;
  scene.project = &project;
  size_t n = project.parts.size();
  scene.parts.resize(n);
  scene.boxes.resize(n);
  scene.placing_motion.assign(n, -1);
  // Instances of a model master are placed by the workflow's skill nodes (a screw a
  // sub-workflow fastens), which the precedence analysis does not order: they are left out
  // unless they are fixed or a task assembles them, with or without an assembled pose (the
  // runner checks that pose when the run ends, spec/runtime.md "Goals"). Other parts default
  // to the identity pose (spec/format.md).
  std::vector<bool> placed(n, false);
  for (const model::TaskMotion& m : motions) {
    if (m.moving_part >= 0 && m.moving_part < static_cast<int>(n)) placed[m.moving_part] = true;
  }
  for (size_t i = 0; i < n; ++i) {
    const Part& part = project.parts[i];
    placed[i] = placed[i] || part.fixed || part.master.empty();
  }
  ParallelFor(n, threads, [&](size_t i, unsigned) {
    const Part& part = project.parts[i];
    if (!placed[i] || !part.mesh || part.mesh->mesh_index < 0) return;
    const model::Mesh& mesh = project.meshes[part.mesh->mesh_index];
    if (mesh.triangles.empty()) return;
    scene.parts[i] = MakeSolidMesh(mesh, part.pose);
    scene.boxes[i] = scene.parts[i]->bvh.bounds();
  });
  for (size_t m = 0; m < motions.size(); ++m) {
    int p = motions[m].moving_part;
    if (p >= 0 && p < static_cast<int>(n))
      scene.placing_motion[p] = static_cast<int>(m);  // the last one wins
  }
  return scene;
}

Deformation MotionDeformation(const Scene& scene, const model::TaskMotion& motion, double shrink) {
  Deformation d;
  d.mesh = scene.parts[motion.moving_part].get();
  d.shrink = shrink;
  if (motion.peg.valid && motion.hole.valid && motion.target_part >= 0 &&
      scene.parts[motion.target_part]) {
    d.peg = &motion.peg;
    d.hole = &motion.hole;
    d.moving_holds_hole = motion.moving_holds_hole;
    d.inner_radius = HoleInnerRadius(
        *scene.parts[motion.moving_holds_hole ? motion.moving_part : motion.target_part],
        motion.hole);
  }
  return d;
}

void DeformedPart::Prepare(const Scene& scene, int p, const Deformation& deformation,
                           double tolerance) {
  part = p;
  Deformation d = deformation;
  if (!scene.parts[p]->solid) d.shrink = 0;
  min_travel = scene.parts[p]->solid ? 0 : tolerance;
  d.ApplyAll(vertices);
  interferes.clear();
  scene.parts[p]->bvh.RefitInto(&vertices, bvh);
}

bool DeformedPart::Interferes(const Scene& scene, int b, size_t* pairs) const {
  auto known = interferes.find(b);
  if (known != interferes.end()) return known->second;
  bool crossing = false;
  size_t tested = 0;
  ForEachNearPair(bvh, scene.parts[b]->bvh, 0.0, [&](const Tri& ta, const Tri& tb) {
    ++tested;
    crossing = TrianglesIntersect(ta, tb);
    return !crossing;
  });
  if (pairs) *pairs += tested;
  interferes[b] = crossing;
  return crossing;
}

}  // namespace tcc::geometry
