#include <cmath>
#include <memory>

#include <catch2/catch.hpp>

#include "tcc/collision/broad_phase.h"
#include "tcc/collision/collision_mesh.h"
#include "tcc/collision/penetration.h"
#include "tcc/collision/triangle_bvh.h"

#include "../test_meshes.h"

using namespace tcc;
using collision::CollisionMesh;
using collision::MeshCache;
using model::Pose;
using model::Vec3;
using testing::At;
using testing::MakeBox;
using testing::MakeCylinder;
using testing::MakePlateWithHole;

namespace {

constexpr double mm = 1e-3;

Pose Turned(const Pose& p, const Vec3& axis, double degrees) {
  return Pose{p.position, Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180, axis))};
}

// A 10 mm cube: x, y in [-5, 5] mm, z in [0, 10] mm.
model::Mesh Cube() { return MakeBox(10 * mm, 10 * mm, 10 * mm); }

}  // namespace

TEST_CASE("a closed cube contains the points inside it and no point outside", "[collision]") {
  CollisionMesh cube(Cube());
  const collision::TriangleBvh& bvh = cube.bvh();
  CHECK(collision::ContainsPoint(bvh, Vec3(0, 0, 5 * mm)));
  CHECK(collision::ContainsPoint(bvh, Vec3(4.9 * mm, -4.9 * mm, 0.1 * mm)));  // near a corner
  CHECK(collision::ContainsPoint(bvh, Vec3(0, 4.99 * mm, 9.99 * mm)));        // near an edge
  CHECK_FALSE(collision::ContainsPoint(bvh, Vec3(0, 0, 10.1 * mm)));          // just above
  CHECK_FALSE(collision::ContainsPoint(bvh, Vec3(6 * mm, 0, 5 * mm)));  // beside, in the box's slab
  CHECK_FALSE(collision::ContainsPoint(bvh, Vec3(20 * mm, 20 * mm, 20 * mm)));
  // The surface is 5 mm from the centre, 0.1 mm from a point near the top face.
  CHECK(collision::PointDistance(bvh, Vec3(0, 0, 5 * mm)) == Approx(5 * mm));
  CHECK(collision::PointDistance(bvh, Vec3(0, 0, 10.1 * mm)) == Approx(0.1 * mm));
}

TEST_CASE("the distance between two separated boxes is their gap", "[collision]") {
  CollisionMesh a(Cube()), b(Cube());
  collision::PlacedScratch scratch;
  // b's near face at x = 8 mm, a's far face at x = 5 mm.
  CHECK(collision::PlacedDistance(a, At(0, 0, 0), b, At(13 * mm, 0, 0), 10 * mm, scratch) ==
        Approx(3 * mm));
  // Placement is relative: both moved, and the order swapped, give the same gap.
  CHECK(collision::PlacedDistance(b, At(0.1, 0.2, 0.3 + 13 * mm), a, At(0.1, 0.2, 0.3), 10 * mm,
                                  scratch) == Approx(3 * mm));
  // Turned 45 degrees about z, b's edge reaches 5 sqrt(2) mm towards a.
  CHECK(collision::PlacedDistance(a, At(0, 0, 0), b, Turned(At(13 * mm, 0, 0), Vec3::UnitZ(), 45),
                                  10 * mm, scratch) == Approx((8 - 5 * std::sqrt(2.0)) * mm));
  // Farther than asked: +inf; touching: 0.
  CHECK(
      std::isinf(collision::PlacedDistance(a, At(0, 0, 0), b, At(13 * mm, 0, 0), 2 * mm, scratch)));
  CHECK(collision::PlacedDistance(a, At(0, 0, 0), b, At(10 * mm, 0, 0), 1 * mm, scratch) == 0);
}

TEST_CASE("two overlapping boxes penetrate by their overlap", "[collision]") {
  CollisionMesh a(Cube()), b(Cube());
  // b is 1 mm lower than resting on a: its bottom face (z = 9 mm) is 1 mm inside a.
  auto p = collision::MeshPenetration(a, At(0, 0, 0), b, At(0, 0, 9 * mm));
  REQUIRE(p);
  CHECK(p->depth == Approx(1 * mm));
  CHECK(std::abs(p->normal.z()) == Approx(1.0));
  CHECK(p->point.z() == Approx(9 * mm).margin(1 * mm));
  // Apart by 1 mm: nothing.
  CHECK_FALSE(collision::MeshPenetration(a, At(0, 0, 0), b, At(0, 0, 11 * mm)));
}

TEST_CASE("the cache gives one prepared mesh per mesh content", "[collision]") {
  MeshCache cache;
  model::Mesh cube = Cube();
  std::shared_ptr<const CollisionMesh> first = cache.Get(cube);
  std::shared_ptr<const CollisionMesh> again = cache.Get(cube);
  model::Mesh copy = cube;  // another mesh object with the same content
  std::shared_ptr<const CollisionMesh> same_content = cache.Get(copy);
  CHECK(first.get() == again.get());
  CHECK(first.get() == same_content.get());
  CHECK(&first->bvh() == &same_content->bvh());
  CHECK(cache.builds() == 1);

  model::Mesh moved = cube;
  moved.vertices[0].x() += 1e-9;  // one vertex differs in its last digits: another mesh
  std::shared_ptr<const CollisionMesh> other = cache.Get(moved);
  CHECK(other.get() != first.get());
  CHECK(cache.builds() == 2);

  // The cache holds no mesh alive: once nobody does, the next request builds it again.
  first.reset(), again.reset(), same_content.reset();
  CHECK(cache.Get(cube)->SameContent(cube));
  CHECK(cache.builds() == 3);
}

TEST_CASE("the cached mesh keeps its own copy of the arrays", "[collision]") {
  std::shared_ptr<const CollisionMesh> prepared;
  {
    model::Mesh temporary = MakeCylinder(5 * mm, 20 * mm);
    prepared = MeshCache::Shared().Get(temporary);
  }
  CHECK(collision::ContainsPoint(prepared->bvh(), Vec3(0, 0, 10 * mm)));
  CHECK(prepared->radius() == Approx(std::hypot(5 * mm, 10 * mm)));
}

TEST_CASE("the penetration memo answers exactly as the penetration test", "[collision]") {
  // A peg lowered into a plate's hole with 0.05 mm clearance, then off its axis into the wall,
  // then turning: the memo must give the same contact (bit for bit) at every step, and skip
  // the exact test where the surfaces are certified apart.
  CollisionMesh plate(MakePlateWithHole(40 * mm, 10 * mm, 5 * mm, 10 * mm));
  CollisionMesh peg(MakeCylinder(4.95 * mm, 20 * mm));
  collision::PenetrationMemo memo;
  size_t contacts = 0;
  auto step = [&](const Pose& peg_pose) {
    auto expected = collision::MeshPenetration(peg, peg_pose, plate, At(0, 0, 0));
    auto got = memo.Query(7, peg, peg_pose, plate, At(0, 0, 0));
    REQUIRE(got.has_value() == expected.has_value());
    if (!got) return;
    ++contacts;
    CHECK(got->point == expected->point);
    CHECK(got->normal == expected->normal);
    CHECK(got->depth == expected->depth);
  };
  for (int i = 0; i <= 300; ++i) step(At(0, 0, (25 - 0.1 * i) * mm));   // down the bore
  for (int i = 0; i <= 100; ++i) step(At(0.002 * i * mm, 0, -5 * mm));  // sideways into the wall
  for (int i = 0; i <= 100; ++i) {
    // Off the hole's axis, 0.2 mm above the top face, tilting its rim down onto it.
    step(Turned(At(3 * mm, 0, 10.2 * mm), Vec3::UnitY(), 0.05 * i));
  }
  CHECK(contacts > 0);
  const auto& stats = memo.stats();
  CHECK(stats.queries == 503);
  CHECK(stats.penetrations < stats.queries / 2);
}

TEST_CASE("a turned mesh moves no point farther than the displacement bound", "[collision]") {
  CollisionMesh cube(Cube());
  Pose from = At(0.1, 0, 0), to = Turned(At(0.1, 0.001, 0), Vec3(1, 1, 0).normalized(), 30);
  double bound = collision::MaxDisplacement(cube, from, to);
  double worst = 0;
  for (const Vec3& v : cube.vertices())
    worst = std::max(worst, (to.Apply(v) - from.Apply(v)).norm());
  CHECK(worst <= bound);
  CHECK(bound <= 1.5 * worst);
  CHECK(collision::MaxDisplacement(cube, from, from) == 0);
}

TEST_CASE("the broad phase finds the boxes that overlap", "[collision]") {
  using collision::Box;
  std::vector<Box> boxes = {Box{Vec3(0, 0, 0), Vec3(1, 1, 1)},
                            Box{Vec3(0.5, 0.5, 0.5), Vec3(2, 2, 2)},
                            Box{Vec3(3, 3, 3), Vec3(4, 4, 4)}, Box{}};
  collision::BroadPhase broad(boxes);
  CHECK(broad.OverlappingPairs() == std::vector<std::pair<int, int>>{{0, 1}});
  CHECK(broad.Query(Box{Vec3(1.5, 1.5, 1.5), Vec3(3.5, 3.5, 3.5)}) == std::vector<int>{1, 2});
  CHECK(broad.Query(Box{}).empty());
}
