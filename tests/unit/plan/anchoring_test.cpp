// Anchoring on examples/kitting and on in-memory workflows: the world files read by lib/load,
// the anchoring, and the anchored project copy (perceived poses as start poses).
#include <catch2/catch.hpp>

#include "tcc/load/project_loader.h"
#include "tcc/load/world.h"
#include "tcc/plan/anchor.h"

#include "../diag_capture.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {

const std::string kKitting = std::string(TCC_SOURCE_DIR) + "/examples/kitting/";

std::optional<model::Project> LoadKitting(SourceManager& sources, DiagnosticEngine& diags) {
  load::LoadOptions options;
  return load::LoadProject(kKitting + "workflow.yaml", options, sources, diags);
}

struct Anchored {
  model::WorldModel world;
  model::Anchoring anchoring;
};

// The world file \p path, else the workflow's `world:`, and the project's templates anchored
// to it.
std::optional<Anchored> AnchorTo(const model::Project& project, const std::string& path,
                                 SourceManager& sources, DiagnosticEngine& diags) {
  std::optional<model::WorldModel> world =
      path.empty() ? load::LoadWorldFile(project.world, project.world_loc, sources, diags)
                   : load::LoadWorldFile(path, {}, sources, diags);
  if (!world) return std::nullopt;
  std::optional<model::Anchoring> anchoring = plan::Anchor(project, *world, diags);
  if (!anchoring) return std::nullopt;
  return Anchored{std::move(*world), std::move(*anchoring)};
}

}  // namespace

TEST_CASE("kitting: anchoring and the anchored project", "[plan][anchor]") {
  SourceManager sources;
  testing::DiagCapture diags;
  std::optional<model::Project> project = LoadKitting(sources, diags);
  REQUIRE(project);
  std::optional<Anchored> anchored = AnchorTo(*project, "", sources, diags);
  REQUIRE(anchored);
  REQUIRE(anchored->anchoring.complete);
  CHECK(diags.error_count() == 0);
  // The nearer RJ45 (conn_4) wins over conn_1; the USB-A outside the bench is not used.
  auto perceived = [&](int i) {
    return anchored->world.parts[anchored->anchoring.templates[i].perceived].name;
  };
  CHECK(perceived(0) == "conn_4");
  CHECK(perceived(1) == "conn_3");
  CHECK(perceived(2) == "conn_2");

  model::Project applied = plan::ApplyAnchoring(*project, anchored->world, anchored->anchoring);
  const model::Part& part = applied.parts[applied.FindPart("rj45")];
  REQUIRE(part.start);
  CHECK(part.start->position.x() == Approx(0.32));
  CHECK(part.start->position.y() == Approx(0.01));
  CHECK(part.start_loc.line > 0);
  // Goal poses lie inside the kit area, at the tray's top.
  CHECK(part.pose.position.z() == Approx(0.01));
  CHECK(std::abs(part.pose.position.x() + 0.2) < 0.06);
  // The original is untouched.
  CHECK_FALSE(project->parts[project->FindPart("rj45")].start);
}

TEST_CASE("kitting: the world without the USB-A connector", "[plan][anchor]") {
  SourceManager sources;
  testing::DiagCapture diags;
  std::optional<model::Project> project = LoadKitting(sources, diags);
  REQUIRE(project);
  std::optional<Anchored> anchored =
      AnchorTo(*project, kKitting + "world_missing.yaml", sources, diags);
  REQUIRE(anchored);
  CHECK_FALSE(anchored->anchoring.complete);
  CHECK(anchored->anchoring.unserved == std::vector<int>{1});
  CHECK(diags.error_count() == 1);
  diags.Expect(DiagCode::kAnchorIncomplete, "cannot be served");
}

TEST_CASE("inline regions, precise poses and volumes", "[plan][anchor]") {
  InMemoryFileSystem fs;
  fs.Add("p/workflow.yaml",
         "tcc: 1\nname: x\nworld: w.yaml\n"
         "ontology:\n  gear: {red: , blue: {}}\n  box: []\n"
         "templates:\n"
         "  g1: {type: gear, location: {position: [1, 0, 0]}, goal: {position: [0, 0, 1]}}\n"
         "  g2: {type: red, location: {volume: {center: [0, 0, 0.5], size: [1, 1, 1]}},"
         " goal: {area: {center: [5, 5, 0], size: [0.1, 0.1]}}, footprint: [20 mm, 30 mm]}\n"
         "parts:\n  g1: {}\n  g2: {}\n");
  fs.Add("p/w.yaml",
         "tcc: 1\nperceived:\n"
         "  a: {type: red, pose: {position: [0.9, 0, 0]}}\n"
         "  b: {type: red, pose: {position: [0.1, 0, 0.2]}}\n"
         "  c: {type: blue, pose: {position: [3, 0, 0]}}\n");
  load::LoadOptions options;
  options.file_system = &fs;
  options.load_prelude = false;
  SourceManager sources;
  testing::DiagCapture diags;
  std::optional<model::Project> project =
      load::LoadProject("p/workflow.yaml", options, sources, diags);
  REQUIRE(project);
  REQUIRE(diags.error_count() == 0);
  CHECK(project->ontology.nodes.size() == 4);
  CHECK(project->templates[1].location.kind == model::Location::Kind::kVolume);
  CHECK(project->world == "p/w.yaml");
  std::optional<model::WorldModel> world =
      load::LoadWorldFile(project->world, project->world_loc, sources, diags, &fs);
  REQUIRE(world);
  std::optional<model::Anchoring> a = plan::Anchor(*project, *world, diags);
  REQUIRE(a);
  REQUIRE(a->complete);
  // g1 (any gear, at a precise pose: any distance) takes c or a; g2 (red, in the volume) can
  // take a or b; the least total distance is g1 = a (0.1), g2 = b (~0.5099).
  CHECK(world->parts[a->templates[0].perceived].name == "a");
  CHECK(world->parts[a->templates[1].perceived].name == "b");
  REQUIRE(a->templates[0].goal);
  CHECK(a->templates[0].goal->position.z() == Approx(1));
  REQUIRE(a->templates[1].goal);
  CHECK(a->templates[1].goal->position.x() == Approx(5 - 0.05 + 0.01));
  CHECK(a->templates[1].footprint.y == Approx(0.03));
}
