// Queries between two placed meshes (each a CollisionMesh at a pose in the cell frame): the
// distance between their surfaces, and the penetration contact a contact simulation turns
// into forces; plus a per-pair memo that makes the same queries cheap step after step.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tcc/collision/collision_mesh.h"
#include "tcc/model/pose.h"

namespace tcc::collision {

using model::Pose;

/// Reusable memory for the placed queries (one per thread).
struct PlacedScratch {
  std::vector<Vec3> vertices;
  TriangleBvh bvh;
};

/// The smallest distance between the surfaces of \p a at \p a_pose and \p b at \p b_pose if it
/// is at most \p max_distance, else +inf; 0 when they touch or cross. The smaller mesh is
/// placed in the larger one's frame and its tree refitted there (O(its size)), so the cached
/// trees are used as they are.
double PlacedDistance(const CollisionMesh& a, const Pose& a_pose, const CollisionMesh& b,
                      const Pose& b_pose, double max_distance, PlacedScratch& scratch);

/// The deepest of the triangle contacts of two placed surfaces that cross.
struct Penetration {
  Vec3 point = Vec3::Zero();   // cell frame
  Vec3 normal = Vec3::Zero();  // unit, from a into b
  double depth = 0;            // may be 0 for surfaces that only touch
};

/// The penetration of \p a and \p b: of the first \p max_contacts crossing triangle pairs
/// found, the deepest (ties: the first found); nullopt when no triangles cross. The exact
/// triangle tests on the cached penetration trees of the two meshes.
std::optional<Penetration> MeshPenetration(const CollisionMesh& a, const Pose& a_pose,
                                           const CollisionMesh& b, const Pose& b_pose,
                                           size_t max_contacts = 8);

/// MeshPenetration for pairs that are asked again and again while their poses change a
/// little (a simulation's moving part against its neighbours). The result is always the one
/// MeshPenetration gives, but the exact test runs only when the surfaces may touch: per pair,
/// the memo keeps certificates that every triangle pair is apart (an axis along which one part
/// lies beyond the other, by a slack), and while the relative motion since has not used up any
/// slack the answer is "no penetration" at the cost of one dot product per distinct axis.
class PenetrationMemo {
 public:
  struct Stats {
    size_t queries = 0;       // Query calls
    size_t penetrations = 0;  // exact MeshPenetration tests run
    size_t rebuilds = 0;      // certificates built (a tree traversal)
  };

  /// MeshPenetration(a, a_pose, b, b_pose, max_contacts); \p pair names the pair (the caller's
  /// choice; the same pair must always be the same two meshes in the same order).
  std::optional<Penetration> Query(uint64_t pair, const CollisionMesh& a, const Pose& a_pose,
                                   const CollisionMesh& b, const Pose& b_pose,
                                   size_t max_contacts = 8);
  const Stats& stats() const { return stats_; }

  /// An axis along which parts of the two meshes are apart.
  struct Certificate {
    Vec3 axis;     // unit, in the larger mesh's frame
    double slack;  // by how much more than required the smaller mesh's part lies beyond
  };

 private:
  struct PairState {
    bool certified = false;  // the certificates hold at `relative`
    Pose relative;           // the smaller mesh in the larger one's frame
    std::vector<Certificate> certificates;
    bool steady_turn = false;  // some certificates hold only while the pair does not turn
    bool crossed = false;      // the last exact test found a penetration
  };
  struct AxisKey {
    double x, y, z;
    bool operator==(const AxisKey& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct AxisHash {
    size_t operator()(const AxisKey& k) const {
      return std::hash<double>()(k.x) ^ (std::hash<double>()(k.y) * 31) ^
             (std::hash<double>()(k.z) * 961);
    }
  };
  bool Certify(const TriangleBvh& s, const TriangleBvh& l, double scale, PairState& state);
  bool Holds(const PairState& state, const CollisionMesh& small, const Pose& relative) const;

  std::unordered_map<uint64_t, PairState> pairs_;
  PlacedScratch scratch_;
  std::unordered_map<AxisKey, double, AxisHash> axes_;
  std::vector<std::pair<uint32_t, uint32_t>> stack_;
  Stats stats_;
};

/// How far any point of \p mesh moves at most when the mesh goes from pose \p from to \p to.
double MaxDisplacement(const CollisionMesh& mesh, const Pose& from, const Pose& to);

}  // namespace tcc::collision
