// One mesh prepared for collision queries in its own frame (its tree built once), and the
// process-wide cache that hands out one prepared copy per mesh content.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "tcc/collision/triangle_bvh.h"
#include "tcc/model/part.h"

namespace tcc::collision {

/// A mesh's vertices and triangles (copied, so the source mesh may go away), the tree over
/// them and, built on first use, the tree of the penetration queries (MeshPenetration). Not
/// copyable or movable: the trees point into the arrays.
class CollisionMesh {
 public:
  explicit CollisionMesh(const model::Mesh& mesh);
  CollisionMesh(const CollisionMesh&) = delete;
  CollisionMesh& operator=(const CollisionMesh&) = delete;

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const Triangles& triangles() const { return triangles_; }
  const TriangleBvh& bvh() const { return bvh_; }
  /// The box around the triangles, and the largest distance of a vertex from its centre (how
  /// far a point of the mesh moves at most when the mesh turns about that centre).
  const Box& bounds() const { return bvh_.bounds(); }
  Vec3 centre() const {
    return bvh_.empty() ? Vec3::Zero() : Vec3((bounds().lo + bounds().hi) / 2);
  }
  double radius() const { return radius_; }
  /// Some triangle has (next to) no area, so no normal.
  bool has_degenerate_triangles() const { return degenerate_; }
  /// The content hash the cache keys on.
  uint64_t hash() const { return hash_; }
  bool SameContent(const model::Mesh& mesh) const;

  /// The penetration tree (private to the library's .cpp files; built on first use, once,
  /// also when several threads ask at the same time).
  struct PenetrationTree;
  const PenetrationTree& penetration_tree() const;

 private:
  std::vector<Vec3> vertices_;
  Triangles triangles_;
  TriangleBvh bvh_;
  double radius_ = 0;
  bool degenerate_ = false;
  uint64_t hash_ = 0;
  mutable std::once_flag penetration_once_;
  // A shared_ptr because PenetrationTree is incomplete here (its deleter comes with it).
  mutable std::shared_ptr<const PenetrationTree> penetration_;
};

/// The content hash of a mesh (vertices and triangles, bit for bit).
uint64_t MeshHash(const model::Mesh& mesh);

/// Prepared meshes by content: two parts (or the runtime and the geometry of one process)
/// with the same mesh share one CollisionMesh and its trees. Entries live as long as someone
/// holds them; the cache keeps no mesh alive on its own. Thread-safe (two threads asking for
/// the same new mesh at once may both build it; one copy is kept).
class MeshCache {
 public:
  /// The cache of the process.
  static MeshCache& Shared();

  /// The prepared mesh with \p mesh's content: the cached one if there is one, else a new one.
  std::shared_ptr<const CollisionMesh> Get(const model::Mesh& mesh);
  /// How many meshes were prepared (cache misses) so far.
  size_t builds() const;

 private:
  struct Entry {
    uint64_t hash;
    std::weak_ptr<const CollisionMesh> mesh;
  };
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
  size_t builds_ = 0;
};

}  // namespace tcc::collision
