// The task contexts: skills selected before any rule base is read, the rule bases of the
// selected candidates only, and process parameters from the rule bases passed in.
#include "tcc/infer/task_context.h"

#include <catch2/catch.hpp>

#include "tcc/load/fuzzy.h"
#include "tcc/load/project_loader.h"

#include "../diag_capture.h"
#include "../load_in_memory.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {

// Two inserts with the standard selection rules: tight_a and tight_b get grasp_and_insert
// (clearance up to 0.5 mm, with the peg_in_hole rule base), loose gets grasp_and_place.
const char* kWorkflow = R"(tcc: 1
name: t
parts:
  plate: {fixed: true, features: {a: {}, b: {}, c: {}}}
  peg_a: {features: {shaft: {}}}
  peg_b: {features: {shaft: {}}}
  peg_c: {features: {shaft: {}}}
tasks:
  tight_a: {type: insert, peg: peg_a.shaft, hole: plate.a}
  tight_b: {type: insert, peg: peg_b.shaft, hole: plate.b}
  loose: {type: insert, peg: peg_c.shaft, hole: plate.c}
)";

model::GeometricValue Length(double v) {
  model::GeometricValue g;
  g.known = true;
  g.value = v;
  g.source = "test";
  return g;
}

model::TaskGeometry Insert(int task, double clearance) {
  model::TaskGeometry g;
  g.task = task;
  g.peg_diameter = Length(0.02);
  g.hole_diameter = Length(0.02 + clearance);
  g.clearance = Length(clearance);
  g.insertion_length = Length(0.03);
  g.approach_distance = Length(0.05);
  g.has_direction = true;
  return g;
}

struct Fixture {
  SourceManager sources;
  testing::DiagCapture diags;
  std::optional<model::Project> project;
  std::vector<model::TaskGeometry> geometry;

  Fixture() {
    project = testing::LoadInMemory(kWorkflow, sources, diags);
    REQUIRE(project);
    REQUIRE(diags.error_count() == 0);
    geometry = {Insert(0, 0.0001), Insert(1, 0.0002), Insert(2, 0.002)};
  }
};

}  // namespace

TEST_CASE("infer selects skills before any rule base is read", "[infer][context]") {
  Fixture f;
  size_t files = f.sources.file_count();
  infer::TaskContexts contexts = infer::SelectSkills(*f.project, f.geometry, f.diags);
  CHECK(f.sources.file_count() == files);
  CHECK(f.diags.error_count() == 0);
  CHECK(contexts.tasks.at("tight_a").context.skill == "grasp_and_insert");
  CHECK(contexts.tasks.at("tight_b").context.skill == "grasp_and_insert");
  CHECK(contexts.tasks.at("loose").context.skill == "grasp_and_place");
  CHECK(contexts.tasks.at("loose").candidate == 1);
  // The rule base of the selected candidates, once for both tasks; none for the loose fit.
  std::vector<const model::InferSpec*> specs = infer::RuleBasesToLoad(*f.project, contexts);
  REQUIRE(specs.size() == 1);
  CHECK(specs[0]->rulebase == "std:rulebases/peg_in_hole.fll");
  // No parameters yet: they need the rule base.
  CHECK(contexts.tasks.at("tight_a").context.skill_params.empty());
}

TEST_CASE("infer evaluates the rule bases it is given", "[infer][context]") {
  Fixture f;
  infer::TaskContexts contexts = infer::SelectSkills(*f.project, f.geometry, f.diags);
  infer::RuleBases rule_bases;
  for (const model::InferSpec* spec : infer::RuleBasesToLoad(*f.project, contexts))
    rule_bases[spec->rulebase] = load::LoadRuleBase(*spec, f.sources, f.diags);
  infer::InferParameters(*f.project, rule_bases, contexts, f.diags);
  CHECK(f.diags.error_count() == 0);
  const infer::TaskContextInfo& a = contexts.tasks.at("tight_a");
  REQUIRE(a.selection.inference);
  CHECK(a.selection.inference->rulebase == "std:rulebases/peg_in_hole.fll");
  CHECK(a.context.symbols.count("insertion_force"));
  CHECK(a.context.symbols.count("dither_amplitude"));
  CHECK_FALSE(a.context.skill_params.empty());
  CHECK_FALSE(contexts.tasks.at("loose").selection.inference);
}

TEST_CASE("infer leaves the skill's defaults when a rule base could not be read",
          "[infer][context]") {
  Fixture f;
  infer::TaskContexts contexts = infer::SelectSkills(*f.project, f.geometry, f.diags);
  infer::RuleBases rule_bases;
  rule_bases["std:rulebases/peg_in_hole.fll"] = std::nullopt;  // reported by lib/load
  infer::InferParameters(*f.project, rule_bases, contexts, f.diags);
  CHECK(f.diags.size() == 0);
  const infer::TaskContextInfo& a = contexts.tasks.at("tight_a");
  CHECK_FALSE(a.selection.inference);
  CHECK_FALSE(a.context.symbols.count("insertion_force"));
  CHECK(a.context.skill == "grasp_and_insert");
}
