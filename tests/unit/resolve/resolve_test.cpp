#include "tcc/resolve/resolve.h"

#include <catch2/catch.hpp>

#include "tcc/load/project_loader.h"
#include "tcc/model/expr_lang.h"

#include "../diag_capture.h"
#include "../load_in_memory.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {

struct Run {
  SourceManager sm;
  testing::DiagCapture diags;
  std::optional<model::Project> project;
  model::ResolvedProgram program;
  bool checked = false;

  const model::ResolvedParam* Param(const std::string& instance, const std::string& name) const {
    for (const auto& i : program.instances) {
      if (i.path == instance) return i.Find(name);
    }
    return nullptr;
  }
};

std::unique_ptr<Run> Resolve(const std::string& yaml,
                             std::map<std::string, model::TaskContext> contexts = {}) {
  auto r = std::make_unique<Run>();
  r->project = testing::LoadInMemory(yaml, r->sm, r->diags);
  REQUIRE(r->project);
  resolve::ResolveOptions ro;
  r->checked = resolve::CheckProgram(*r->project, ro, r->diags);
  r->program = resolve::ResolveProgram(*r->project, contexts, ro, r->diags);
  return r;
}

const char* kSkill = R"(tcc: 1
name: t
skills:
  s:
    params:
      goal: {type: pose, set: primary}
      size: {type: string, set: primary}
      torque: {type: scalar, unit: N*m, derive: {table: iso_metric_screws, key: size}}
      speed: {type: scalar, unit: m/s, default: 0.1 m/s, max: 1 m/s}
      gain: {type: scalar, set: internal, default: 2}
      seen: {type: pose, output: true}
    states:
      go:
        call: move_cartesian
        args: {goal: goal, speed: speed}
        exits: {reached: done, collision: done, timeout: done}
      done: {kind: final}
)";

}  // namespace

TEST_CASE("resolution: explicit > flow > table > inference > default", "[resolve]") {
  std::string yaml = std::string(kSkill) + R"(
parts: {a: {}}
tasks:
  t1: {type: hold, part: a, skill: s, params: {size: M4, speed: 0.2 m/s}}
workflow:
  params:
    where: {type: pose, value: {position: [0, 0, 10 mm]}}
    tq: {type: scalar, unit: N*m, value: 1.5 N*m}
  nodes:
    begin: {kind: initial, next: n}
    n: {task: t1, bind: {goal: where, torque: tq, speed: where}, next: end}
    end: {kind: final}
)";
  auto r = Resolve(yaml);
  // speed is both given and bound (to a pose!): the explicit value wins, the binding is still
  // checked.
  r->diags.Expect(DiagCode::kBindingTypeMismatch, "speed");
  r->diags.Expect(DiagCode::kSecondaryOverride, "'speed'");
  CHECK(r->Param("n", "speed")->source == "explicit");
  CHECK(r->Param("n", "speed")->value->s == Approx(0.2));
  CHECK(r->Param("n", "goal")->source == "flow:where");
  CHECK(r->Param("n", "goal")->value->pose.position.z() == Approx(0.01));
  CHECK(r->Param("n", "torque")->source == "flow:tq");  // flow beats the table
  CHECK(r->Param("n", "gain")->source == "default");
  CHECK(r->Param("n", "seen")->state == model::ResolvedParam::State::kRuntime);
}

TEST_CASE("resolution: tables, inference and teaching", "[resolve]") {
  std::string yaml = std::string(kSkill) + R"(
parts: {a: {}}
tasks:
  t1: {type: hold, part: a, skill: s, params: {size: M6}}
)";
  model::TaskContext ctx;
  ctx.skill = "s";
  ctx.symbols["target"] =
      model::ContextValue{model::Value::MakePose(model::Pose{}), "cad:a.json#features/top"};
  ctx.skill_params.push_back(
      model::Argument{"goal", model::ExprText{"target", {}, std::nullopt, false}, {}});
  model::ParseInto(&ctx.skill_params.back().value);  // as lib/load does for every text
  auto r = Resolve(yaml, {{"t1", ctx}});
  CHECK_FALSE(r->diags.has_errors());
  CHECK(r->Param("t1", "torque")->source == "table:iso_metric_screws M6");
  CHECK(r->Param("t1", "torque")->value->s == Approx(9.9));
  CHECK(r->Param("t1", "goal")->source == "cad:a.json#features/top");
}

TEST_CASE("resolution: a missing primary parameter is an error unless it is taught", "[resolve]") {
  std::string yaml =
      std::string(kSkill) +
      "\nparts: {a: {}}\ntasks:\n  t1: {type: hold, part: a, skill: s, params: {size: M4}}\n";
  auto r = Resolve(yaml);
  r->diags.Expect(DiagCode::kMissingPrimaryParam, "goal");
  std::string taught = yaml;
  taught.replace(taught.find("goal: {type: pose, set: primary}"), 32,
                 "goal: {type: pose, set: primary, teach: true}");
  auto r2 = Resolve(taught);
  r2->diags.ExpectNoMore();  // no kMissingPrimaryParam, nor anything else
  CHECK(r2->Param("t1", "goal")->state == model::ResolvedParam::State::kTaught);
}

TEST_CASE("resolution: a recognised pose reaches later readers as a run-time value", "[resolve]") {
  std::string yaml = std::string(kSkill) + R"(
parts: {a: {}}
tasks:
  look: {type: hold, part: a, skill: s, params: {size: M4, goal: {position: [0, 0, 0]}}}
  use: {type: hold, part: a, skill: s, params: {size: M4}}
workflow:
  params:
    found: {type: pose}
  nodes:
    begin: {kind: initial, next: a1}
    a1: {task: look, bind: {seen: found}, next: a2}
    a2: {task: use, bind: {goal: found}, next: end}
    end: {kind: final}
)";
  auto r = Resolve(yaml);
  CHECK_FALSE(r->diags.has_errors());
  const model::ResolvedParam* g = r->Param("a2", "goal");
  REQUIRE(g);
  CHECK(g->state == model::ResolvedParam::State::kRuntime);
  CHECK(g->expr == "found");
  REQUIRE(r->program.flow.size() == 1);
  CHECK(r->program.flow[0].runtime);
  CHECK(r->program.flow[0].writers == std::vector<std::string>{"a1.seen"});
}

TEST_CASE("checks: teachingPlugin validity rules on a workflow", "[resolve]") {
  std::string yaml = std::string(kSkill) + R"(
parts: {a: {}}
tasks:
  t1: {type: hold, part: a, skill: s, params: {size: M4, goal: {position: [0, 0, 0]}}}
workflow:
  nodes:
    i1: {kind: initial, next: n}
    i2: {kind: initial, next: n}
    n: {task: t1, next: d}
    d: {kind: decision, condition: "_RESULT == 0", then: end}
    end: {kind: final, next: n}
)";
  auto r = Resolve(yaml);
  CHECK_FALSE(r->checked);
  r->diags.Expect(DiagCode::kInitialNode);
  r->diags.Expect(DiagCode::kDecisionExits);
  r->diags.Expect(DiagCode::kFinalNodeExit);
  r->diags.Expect(DiagCode::kImplicitMerge);
  r->diags.Expect(DiagCode::kUnreachableNode, "'i2'");
}

TEST_CASE("checks: the standard library is clean", "[resolve]") {
  auto r = Resolve("tcc: 1\nname: empty\n");
  CHECK(r->checked);
  r->diags.ExpectNoMore();
  CHECK(r->project->FindSkill("grasp_and_insert"));
  CHECK(r->project->FindProfile("ur"));
}
