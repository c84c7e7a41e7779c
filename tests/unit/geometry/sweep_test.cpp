#include <cmath>

#include <catch2/catch.hpp>

#include "tcc/geometry/assembly.h"
#include "tcc/support/diagnostic_engine.h"

#include "../diag_capture.h"
#include "../test_meshes.h"

using namespace tcc;
using geometry::SweepQuery;
using geometry::SweepTravel;
using model::Pose;
using model::Vec3;
using testing::At;
using testing::MakeBox;
using testing::MakeCylinder;
using testing::MakePlateWithHole;

namespace {

constexpr double mm = 1e-3;

// A peg of radius r standing in a hole of radius R on the z axis (plate top at z = 10 mm).
struct Fit {
  model::TaskMotion motion;
  Fit(double r, double R, double peg_bottom, double peg_length, double plate_t, double hole_depth) {
    motion.peg = {true, Vec3(0, 0, peg_bottom), Vec3::UnitZ(), r, 0, peg_length};
    motion.hole = {true, Vec3(0, 0, plate_t - hole_depth), Vec3::UnitZ(), R, 0, hole_depth};
  }
};

double Sweep(const model::Mesh& moving, const Pose& mp, const model::Mesh& fixed, const Pose& fp,
             const Vec3& dir, double length, const model::TaskMotion* fit = nullptr) {
  SweepQuery q;
  q.moving = &moving;
  q.moving_pose = mp;
  q.fixed = &fixed;
  q.fixed_pose = fp;
  q.removal = dir;
  q.length = length;
  q.fit = fit;
  return SweepTravel(q);
}

}  // namespace

TEST_CASE("a peg slides out of a through hole both ways") {
  model::Mesh plate = MakePlateWithHole(40 * mm, 10 * mm, 5 * mm, 10 * mm);
  model::Mesh peg = MakeCylinder(4.98 * mm, 40 * mm);
  Fit fit(4.98 * mm, 5 * mm, -5 * mm, 40 * mm, 10 * mm, 10 * mm);
  CHECK(std::isinf(
      Sweep(peg, At(0, 0, -5 * mm), plate, At(0, 0, 0), Vec3::UnitZ(), 100 * mm, &fit.motion)));
  CHECK(std::isinf(
      Sweep(peg, At(0, 0, -5 * mm), plate, At(0, 0, 0), -Vec3::UnitZ(), 100 * mm, &fit.motion)));
  // Without the fit it still slides: the tessellations are coaxial and 0.02 mm apart.
  CHECK(std::isinf(Sweep(peg, At(0, 0, -5 * mm), plate, At(0, 0, 0), Vec3::UnitZ(), 100 * mm)));
}

TEST_CASE("a peg in a blind hole leaves only upwards") {
  model::Mesh plate = MakePlateWithHole(40 * mm, 10 * mm, 5 * mm, 8 * mm);
  model::Mesh peg = MakeCylinder(4.98 * mm, 30 * mm);
  Fit fit(4.98 * mm, 5 * mm, 2 * mm, 30 * mm, 10 * mm, 8 * mm);
  Pose seated = At(0, 0, 2 * mm);  // resting on the hole's bottom
  CHECK(std::isinf(Sweep(peg, seated, plate, At(0, 0, 0), Vec3::UnitZ(), 80 * mm, &fit.motion)));
  double down = Sweep(peg, seated, plate, At(0, 0, 0), -Vec3::UnitZ(), 80 * mm, &fit.motion);
  CHECK(down < 0.1 * mm);
}

TEST_CASE("a lid above the hole blocks the peg after the gap") {
  model::Mesh plate = MakePlateWithHole(40 * mm, 10 * mm, 5 * mm, 8 * mm);
  model::Mesh peg = MakeCylinder(4.98 * mm, 30 * mm);
  model::Mesh lid = MakeBox(40 * mm, 40 * mm, 5 * mm);
  Pose seated = At(0, 0, 2 * mm);  // top at 32 mm
  double t = Sweep(peg, seated, lid, At(0, 0, 40 * mm), Vec3::UnitZ(), 80 * mm);
  CHECK(t == Approx(8 * mm).margin(0.05 * mm));
  // The lid is beyond a short sweep.
  CHECK(std::isinf(Sweep(peg, seated, lid, At(0, 0, 40 * mm), Vec3::UnitZ(), 5 * mm)));
  // A lid that lies to the side does not block.
  CHECK(std::isinf(Sweep(peg, seated, lid, At(60 * mm, 0, 40 * mm), Vec3::UnitZ(), 80 * mm)));
}

TEST_CASE("from the side the hole wall blocks at once, a neighbour after the gap") {
  model::Mesh plate = MakePlateWithHole(40 * mm, 10 * mm, 5 * mm, 8 * mm);
  model::Mesh peg = MakeCylinder(4.98 * mm, 30 * mm);
  Fit fit(4.98 * mm, 5 * mm, 2 * mm, 30 * mm, 10 * mm, 8 * mm);
  CHECK(Sweep(peg, At(0, 0, 2 * mm), plate, At(0, 0, 0), Vec3::UnitX(), 80 * mm, &fit.motion) <
        0.1 * mm);
  model::Mesh block = MakeBox(10 * mm, 10 * mm, 10 * mm);
  double t = Sweep(peg, At(0, 0, 0), block, At(20 * mm, 0, 0), Vec3::UnitX(), 80 * mm);
  CHECK(t == Approx(20 * mm - 5 * mm - 4.98 * mm).margin(0.05 * mm));
  CHECK(std::isinf(Sweep(peg, At(0, 0, 0), block, At(20 * mm, 0, 0), -Vec3::UnitX(), 80 * mm)));
}

TEST_CASE("a tight fit with mismatched tessellations is free only as the task's own fit") {
  // 0.01 mm diametral clearance, but the hole is a 16-gon (its edges 0.096 mm inside the
  // radius) and the peg a 48-gon whose vertices lie on its true radius: the meshes interfere.
  model::Mesh plate = MakePlateWithHole(40 * mm, 10 * mm, 5 * mm, 8 * mm, 16);
  model::Mesh peg = MakeCylinder(4.995 * mm, 30 * mm, 48);
  Fit fit(4.995 * mm, 5 * mm, 2 * mm, 30 * mm, 10 * mm, 8 * mm);
  Pose seated = At(0, 0, 2 * mm);
  CHECK(Sweep(peg, seated, plate, At(0, 0, 0), Vec3::UnitZ(), 80 * mm) < 0.1 * mm);
  CHECK(std::isinf(Sweep(peg, seated, plate, At(0, 0, 0), Vec3::UnitZ(), 80 * mm, &fit.motion)));
  // The intended fit does not hide a real obstacle: the blind bottom still blocks.
  CHECK(Sweep(peg, seated, plate, At(0, 0, 0), -Vec3::UnitZ(), 80 * mm, &fit.motion) < 0.1 * mm);
}

TEST_CASE("a part resting on a face leaves along the normal and is blocked into it") {
  model::Mesh base = MakeBox(100 * mm, 100 * mm, 20 * mm);
  model::Mesh lid = MakeBox(50 * mm, 50 * mm, 10 * mm);
  Pose on_top = At(0, 0, 20 * mm);
  CHECK(std::isinf(Sweep(lid, on_top, base, At(0, 0, 0), Vec3::UnitZ(), 50 * mm)));
  CHECK(Sweep(lid, on_top, base, At(0, 0, 0), -Vec3::UnitZ(), 50 * mm) < 0.1 * mm);
  // Sliding along the face it rests on is free.
  CHECK(std::isinf(Sweep(lid, on_top, base, At(0, 0, 0), Vec3::UnitX(), 50 * mm)));
  // Flush side by side, sliding up along the shared wall is free.
  model::Mesh other = MakeBox(50 * mm, 50 * mm, 20 * mm);
  CHECK(std::isinf(Sweep(other, At(75 * mm, 0, 0), base, At(0, 0, 0), Vec3::UnitZ(), 50 * mm)));
}

TEST_CASE("a diagonal sweep hits a thin wall it would jump over with coarse steps") {
  model::Mesh wall = MakeBox(0.5 * mm, 100 * mm, 100 * mm);
  model::Mesh cube = MakeBox(10 * mm, 10 * mm, 10 * mm);
  Vec3 dir = Vec3(1, 0, 0.2).normalized();
  double t = Sweep(cube, At(0, 0, 10 * mm), wall, At(30 * mm, 0, 0), dir, 100 * mm);
  CHECK(t == Approx((30 - 0.25 - 5) * mm / dir.x()).margin(0.05 * mm));
}

TEST_CASE("mesh distance sees the clearance of a fit") {
  model::Mesh plate = MakePlateWithHole(40 * mm, 10 * mm, 5 * mm, 10 * mm);
  model::Mesh peg = MakeCylinder(4.95 * mm, 40 * mm);
  double d = geometry::MeshDistance(peg, At(0, 0, -5 * mm), plate, At(0, 0, 0), 1 * mm);
  CHECK(d == Approx(0.05 * mm * std::cos(M_PI / 64)).margin(1e-7));
  CHECK(std::isinf(geometry::MeshDistance(peg, At(0, 0, -5 * mm), plate, At(0, 0, 0), 0.01 * mm)));
}

namespace {

// plate (fixed, a blind hole at the origin), peg in the hole, lid above the peg.
model::Project PegUnderLid() {
  model::Project p;
  p.meshes.push_back(MakePlateWithHole(40 * mm, 10 * mm, 5 * mm, 8 * mm));
  p.meshes.push_back(MakeCylinder(4.98 * mm, 30 * mm));
  p.meshes.push_back(MakeBox(40 * mm, 40 * mm, 5 * mm));
  const char* names[] = {"plate", "peg", "lid"};
  Pose poses[] = {At(0, 0, 0), At(0, 0, 2 * mm), At(0, 0, 32 * mm)};
  for (int i = 0; i < 3; ++i) {
    model::Part part;
    part.name = names[i];
    part.mesh = model::MeshRef{};
    part.mesh->mesh_index = i;
    part.pose = poses[i];
    part.fixed = i == 0;
    p.parts.push_back(part);
  }
  return p;
}

model::TaskMotion PegMotion(std::vector<Vec3> assembly) {
  Fit fit(4.98 * mm, 5 * mm, 2 * mm, 30 * mm, 10 * mm, 8 * mm);
  model::TaskMotion m = fit.motion;
  m.task = 0;
  m.moving_part = 1;
  m.target_part = 0;
  m.sweep_length = 8 * mm + 50 * mm;
  for (const Vec3& a : assembly) {
    model::DirectionCandidate c;
    c.assembly = a;
    m.candidates.push_back(c);
  }
  return m;
}

}  // namespace

TEST_CASE(
    "AnalyzeAssembly: the lid blocks the peg; contacts; the wrong sign of the axis is rejected") {
  model::Project p = PegUnderLid();
  model::Task task;
  task.name = "insert_peg";
  p.tasks.push_back(task);
  // The first candidate points the wrong way (out through the hole's bottom).
  std::vector<model::TaskMotion> motions{PegMotion({Vec3::UnitZ(), -Vec3::UnitZ()})};
  model::TaskMotion lid;
  lid.task = 0;
  lid.moving_part = 2;
  lid.candidates.push_back({});
  lid.candidates[0].assembly = -Vec3::UnitZ();
  lid.sweep_length = 50 * mm;
  motions.push_back(lid);
  testing::DiagCapture diags;
  model::GeometryFacts facts =
      geometry::AnalyzeAssembly(p, motions, geometry::GeometryOptions{}, diags);
  CHECK(diags.size() == 0);
  CHECK(facts.overlaps.empty());
  // plate-peg (touching at the hole's bottom), peg-lid (touching the peg's top).
  REQUIRE(facts.contacts.size() == 2);
  CHECK(facts.contacts[0].a == 0);
  CHECK(facts.contacts[0].b == 1);
  CHECK(facts.contacts[1].a == 1);
  CHECK(facts.contacts[1].b == 2);
  const model::TaskSweepFacts& peg = facts.tasks[0];
  REQUIRE(peg.sweeps.size() == 2);
  CHECK_FALSE(peg.sweeps[0].feasible);  // into the hole's bottom: blocked by the plate
  CHECK(peg.sweeps[0].blocking == std::vector<int>{0});
  CHECK(peg.chosen == 1);
  CHECK(peg.chosen_sweep()->blocking == std::vector<int>{2});  // out of the hole: the lid
  CHECK(peg.chosen_sweep()->blocked_at[0] == Approx(0).margin(1e-6));
  const model::TaskSweepFacts& lid_facts = facts.tasks[1];
  REQUIRE(lid_facts.chosen == 0);
  CHECK(lid_facts.chosen_sweep()->blocking.empty());
}

TEST_CASE("AnalyzeAssembly: a part blocked by a fixed part along every direction is an error") {
  model::Project p = PegUnderLid();
  model::Task task;
  task.name = "insert_peg";
  p.tasks.push_back(task);
  p.parts[2].fixed = true;  // the lid cannot be taken away
  std::vector<model::TaskMotion> motions{PegMotion({-Vec3::UnitZ()})};
  testing::DiagCapture diags;
  model::GeometryFacts facts =
      geometry::AnalyzeAssembly(p, motions, geometry::GeometryOptions{}, diags);
  CHECK(facts.tasks[0].chosen < 0);
  REQUIRE(diags.size() == 1);
  CHECK(diags.Sorted()[0].code == DiagCode::kNoFeasibleDirection);
  diags.Expect(DiagCode::kNoFeasibleDirection, "task 'insert_peg' cannot be done");
}

TEST_CASE("AnalyzeAssembly: overlapping parts are an error with the depth") {
  model::Project p = PegUnderLid();
  p.parts[2].pose = At(0, 0, 30 * mm);  // the lid 2 mm into the peg
  testing::DiagCapture diags;
  model::GeometryFacts facts = geometry::AnalyzeAssembly(p, {}, geometry::GeometryOptions{}, diags);
  REQUIRE(facts.overlaps.size() == 1);
  CHECK(facts.overlaps[0].a == 1);
  CHECK(facts.overlaps[0].b == 2);
  CHECK(facts.overlaps[0].depth == Approx(2 * mm).margin(0.05 * mm));
  CHECK(diags.error_count() == 1);
  diags.Expect(DiagCode::kPartsOverlap, "parts 'peg' and 'lid' overlap");
}
