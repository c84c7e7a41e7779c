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

namespace {

// A skill that calls another (a nested block), with an action block around the call.
const char* kBlocks = R"yaml(tcc: 1
name: t
skills:
  inner:
    params:
      goal: {type: pose, set: primary}
      size: {type: string, set: primary}
      approach: {type: scalar, unit: m, default: 20 mm}
      lift: {type: scalar, unit: m, default: "2 * approach", max: 100 mm}
      torque: {type: scalar, unit: N*m, derive: {table: iso_metric_screws, key: size}}
      result: {type: pose, output: true}
    states:
      move:
        call: move_cartesian
        args: {goal: "along_z(goal, lift)"}
        exits: {reached: drive, collision: failed, timeout: failed}
      drive:
        call: screw_in
        args: {task_frame: goal, torque: torque}
        exits: {tightened: look, timeout: failed}
      look:
        call: recognize
        args: {part: a, result: result}
        exits: {found: done, not_found: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
  outer:
    params:
      where: {type: pose, set: primary, teach: true}
      found: {type: pose, output: true}
      grip: {type: string, default: close}
      approach: {type: scalar, unit: m, default: 30 mm}
    states:
      go:
        call: inner
        args: {goal: where, size: M4, approach: approach, result: found}
        exit: [{call: gripper, args: {action: grip}}]
        monitors:
          - {event: slow, kind: timeout, seconds: "2 * 3 s"}
          - {event: far, kind: condition, expr: "norm(xyz(tcp) - xyz(where)) > 50 mm"}
        preconditions: [gripper_closed]
        postconditions: [{condition: "holding == \"\"", outcome: still_holding, after: success}]
        exits: {success: ask, failure: failed, slow: failed, far: failed, precondition_failed: failed,
                still_holding: failed}
      ask:
        call: wait_user
        args: {message: "ok?"}
        default: continue
        exits: {continue: done, repeat: go}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts: {a: {}}
)yaml";

const bundle::State* StateOf(const bundle::Fsm& fsm, const std::string& name) {
  const bundle::State* s = fsm.FindState(name);
  REQUIRE(s);
  return s;
}

}  // namespace

TEST_CASE("action blocks: a state's exit calls, monitors, conditions and dialog default",
          "[resolve][blocks]") {
  auto r = Resolve(std::string(kBlocks) + "tasks:\n  t: {type: hold, part: a, skill: outer}\n");
  CHECK(r->checked);
  r->diags.ExpectNoMore();
  REQUIRE(r->program.instances.size() == 1);
  REQUIRE(r->program.instances[0].fsm);
  const bundle::Fsm& fsm = *r->program.instances[0].fsm;
  const bundle::State* go = StateOf(fsm, "go");
  REQUIRE(go->exit_calls.size() == 1);
  CHECK(go->exit_calls[0].call == "gripper");
  CHECK(go->exit_calls[0].args.at("action").text == "close");  // the string parameter's value
  REQUIRE(go->monitors.size() == 2);
  CHECK(go->monitors[0].kind == bundle::Monitor::Kind::kTimeout);
  CHECK(go->monitors[0].seconds == Approx(6));
  CHECK(go->monitors[1].kind == bundle::Monitor::Kind::kCondition);
  CHECK(go->monitors[1].condition.expr_text.find("where") != std::string::npos);
  REQUIRE(go->preconditions.size() == 1);
  CHECK(go->preconditions[0].outcome == "precondition_failed");
  CHECK(go->preconditions[0].expr.expr_text == "gripper_closed");
  REQUIRE(go->postconditions.size() == 1);
  CHECK(go->postconditions[0].outcome == "still_holding");
  CHECK(go->postconditions[0].after == std::vector<std::string>{"success"});
  const bundle::State* ask = StateOf(fsm, "ask");
  CHECK(ask->kind == bundle::State::Kind::kDialog);
  CHECK(ask->choices == std::vector<std::string>{"continue", "repeat", "abort"});
  CHECK(ask->dialog_default == "continue");
}

TEST_CASE("action blocks: a state that calls a skill nests its state machine, arguments bound",
          "[resolve][blocks]") {
  auto r = Resolve(std::string(kBlocks) + "tasks:\n  t: {type: hold, part: a, skill: outer}\n");
  r->diags.ExpectNoMore();
  REQUIRE(r->program.instances[0].fsm);
  const bundle::State* go = StateOf(*r->program.instances[0].fsm, "go");
  CHECK(go->kind == bundle::State::Kind::kBlock);
  REQUIRE(go->fsm);
  CHECK(go->fsm->initial == "move");
  // `where` is taught at run time: what is left reads the task's parameter, with the callee's
  // defaults folded in (lift = 2 * approach, approach bound to the caller's 30 mm).
  const bundle::BValue& goal = StateOf(*go->fsm, "move")->config.at("goal");
  REQUIRE(goal.is_expr());
  CHECK(goal.expr_text.find("where") != std::string::npos);
  CHECK(goal.expr_text.find("goal") == std::string::npos);
  CHECK(goal.expr_text.find("0.06") != std::string::npos);
  // The derived torque comes from the table row the bound size names.
  const bundle::BValue& torque = StateOf(*go->fsm, "drive")->config.at("torque");
  REQUIRE(torque.constant);
  const model::Table* table = r->project->FindTable("iso_metric_screws");
  REQUIRE(table);
  CHECK(torque.constant->s == Approx(table->FindRow("M4")->values.at("torque")));
  // The callee's output writes the caller's parameter it names.
  CHECK(StateOf(*go->fsm, "look")->config.at("result").constant->str == "found");
  // The block's outcomes are the callee's final outcomes.
  const bundle::Transition* t = r->program.instances[0].fsm->FindTransition("go", "success");
  REQUIRE(t);
  CHECK(t->to == "ask");
}

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

TEST_CASE("action blocks: errors in calls of skills and in exit calls", "[resolve][blocks]") {
  const std::string task = "tasks:\n  t: {type: hold, part: a, skill: outer}\n";
  SECTION("a missing primary parameter, an unknown one") {
    auto r =
        Resolve(Replaced(kBlocks, "{goal: where, size: M4,", "{gaol: where, size: M4,") + task);
    CHECK_FALSE(r->checked);
    r->diags.Expect(DiagCode::kCommandArgMismatch, "no parameter 'gaol'");
    r->diags.Expect(DiagCode::kCommandArgMismatch, "without its primary parameter 'goal'");
  }
  SECTION("a bound value outside the callee's range") {
    auto r = Resolve(
        Replaced(kBlocks, "{goal: where, size: M4,", "{goal: where, lift: 150 mm, size: M4,") +
        task);
    r->diags.Expect(DiagCode::kParamOutOfRange, "'lift' of skill 'inner'");
  }
  SECTION("an exit call's action from a parameter must be open or close") {
    auto r = Resolve(std::string(kBlocks) +
                     "tasks:\n  t: {type: hold, part: a, skill: outer, params: {grip: hold}}\n");
    r->diags.Expect(DiagCode::kSecondaryOverride, "'grip'");
    r->diags.Expect(DiagCode::kExitCallInvalid, "action 'hold'");
  }
  SECTION("a skill that calls itself") {
    auto r = Resolve(Replaced(kBlocks, "call: recognize\n        args: {part: a, result: result}",
                              "call: outer\n        args: {found: result}") +
                     task);
    CHECK_FALSE(r->checked);
    r->diags.Expect(DiagCode::kSkillCallCycle, "inner -> outer -> inner");
    r->diags.TakeAll();
  }
}
