// The anchoring keys of a workflow (ontology, layout, templates, world) on examples/kitting, and
// located errors in world files.
#include "tcc/load/world.h"

#include <catch2/catch.hpp>

#include "tcc/load/project_loader.h"

#include "../diag_capture.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {

const std::string kKitting = std::string(TCC_SOURCE_DIR) + "/examples/kitting/";

}  // namespace

TEST_CASE("kitting: the workflow reads ontology, layout, templates and world", "[load][anchor]") {
  SourceManager sources;
  testing::DiagCapture diags;
  load::LoadOptions options;
  std::optional<model::Project> project =
      load::LoadProject(kKitting + "workflow.yaml", options, sources, diags);
  REQUIRE(project);
  REQUIRE(diags.error_count() == 0);
  CHECK(project->ontology.nodes.size() == 7);
  CHECK(project->ontology.IsA(project->ontology.Find("hdmi"), project->ontology.Find("connector")));
  REQUIRE(project->templates.size() == 3);
  const model::PartTemplate& rj45 = project->templates[0];
  CHECK(rj45.location.kind == model::Location::Kind::kArea);
  CHECK(rj45.location.layout_name == "bench");
  CHECK(rj45.location.size.x() == Approx(0.4));
  REQUIRE(rj45.goal);
  CHECK(rj45.goal->clearance == Approx(0.005));
  CHECK(project->world.size() > 0);
  CHECK(project->world.find("world_complete.yaml") != std::string::npos);
}

TEST_CASE("world files: malformed entries are located errors", "[load][anchor]") {
  InMemoryFileSystem fs;
  fs.Add("w.yaml",
         "tcc: 1\nperceived:\n  a: {type: rj45}\n  b: {type: x, pose: {position: [1, 2]}}\n"
         "  1c: {type: y, pose: {}}\n");
  SourceManager sources;
  testing::DiagCapture diags;
  std::optional<model::WorldModel> w = load::LoadWorldFile("w.yaml", {}, sources, diags, &fs);
  CHECK_FALSE(w);
  CHECK(diags.error_count() == 3);
  for (const Diagnostic& d : diags.TakeAll()) CHECK(d.loc.line > 0);
}
