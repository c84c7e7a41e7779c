// CollisionMesh (what does not need FCL; the penetration tree is in penetration.cpp) and the
// content-keyed cache.
#include "tcc/collision/collision_mesh.h"

#include <algorithm>
#include <cstring>

namespace tcc::collision {

namespace {

// FNV-1a over the raw bytes: the key only has to tell meshes apart (equal hashes are compared
// in full before a mesh is shared), and it is cheap next to building a tree.
uint64_t Fnv1a(const void* data, size_t size, uint64_t h) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

uint64_t MeshHash(const model::Mesh& mesh) {
  uint64_t h = 14695981039346656037ull;
  h = Fnv1a(mesh.vertices.data(), mesh.vertices.size() * sizeof(Vec3), h);
  h = Fnv1a(mesh.triangles.data(), mesh.triangles.size() * sizeof(mesh.triangles[0]), h);
  const uint64_t vertices = mesh.vertices.size(), triangles = mesh.triangles.size();
  h = Fnv1a(&vertices, sizeof(vertices), h);
  return Fnv1a(&triangles, sizeof(triangles), h);
}

CollisionMesh::CollisionMesh(const model::Mesh& mesh)
    : vertices_(mesh.vertices), triangles_(mesh.triangles), hash_(MeshHash(mesh)) {
  bvh_ = TriangleBvh(&vertices_, &triangles_);
  Vec3 c = centre();
  for (const Vec3& v : vertices_) radius_ = std::max(radius_, (v - c).norm());
  // The loader's criterion (area below 1e-12 of the squared diagonal), doubled for rounding.
  double diag = (bounds().hi - bounds().lo).norm();
  for (const auto& t : triangles_) {
    const Vec3 &p = vertices_[t[0]], &q = vertices_[t[1]], &r = vertices_[t[2]];
    if ((q - p).cross(r - p).norm() <= 4e-12 * diag * diag) degenerate_ = true;
  }
}

bool CollisionMesh::SameContent(const model::Mesh& mesh) const {
  // Bit for bit, as the hash (and as the trees see the numbers).
  return mesh.vertices.size() == vertices_.size() && mesh.triangles.size() == triangles_.size() &&
         std::memcmp(mesh.vertices.data(), vertices_.data(), vertices_.size() * sizeof(Vec3)) ==
             0 &&
         std::memcmp(mesh.triangles.data(), triangles_.data(),
                     triangles_.size() * sizeof(triangles_[0])) == 0;
}

MeshCache& MeshCache::Shared() {
  static MeshCache cache;
  return cache;
}

std::shared_ptr<const CollisionMesh> MeshCache::Get(const model::Mesh& mesh) {
  uint64_t hash = MeshHash(mesh);
  auto find = [&]() -> std::shared_ptr<const CollisionMesh> {
    for (const Entry& e : entries_) {
      if (e.hash != hash) continue;
      std::shared_ptr<const CollisionMesh> m = e.mesh.lock();
      if (m && m->SameContent(mesh)) return m;
    }
    return nullptr;
  };
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto m = find()) return m;
  }
  // Built outside the lock, so that threads preparing different meshes do not wait for each
  // other; a copy another thread stored meanwhile wins.
  auto built = std::make_shared<const CollisionMesh>(mesh);
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto m = find()) return m;
  ++builds_;
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [](const Entry& e) { return e.mesh.expired(); }),
                 entries_.end());
  entries_.push_back({hash, built});
  return built;
}

size_t MeshCache::builds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return builds_;
}

}  // namespace tcc::collision
