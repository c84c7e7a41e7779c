// Action blocks written in YAML (spec/skills.md "Action blocks"), compiled by tcc and run in the
// simulator: a state's own monitor fires and ends it on its outcome, a skill that calls another
// runs it as a nested block whose outer monitor preempts it inside-out, and the enclosing
// blocks' observers stay on while a transition's calls run.
#include <cmath>
#include <filesystem>

#include <catch2/catch.hpp>

#include "tcc/pipeline/compile.h"

#include "run_util.h"

using namespace tcc::runtime;        // NOLINT(google-build-using-namespace): test file
using namespace tcc::runtime::test;  // NOLINT(google-build-using-namespace): test file

namespace {

namespace fs = std::filesystem;

// The skill library of the cases: `touch` moves to a goal (its exit handler opens the
// gripper); `outer` calls it under a time budget (its exit handler closes the gripper), then
// moves 100 mm away from the target until a condition monitor sees it 20 mm away.
const char* kSkills = R"yaml(tcc: 1
name: blocks
skills:
  touch:
    params:
      goal: {type: pose, set: primary}
      speed: {type: scalar, unit: m/s, default: 0.05 m/s}
    states:
      move:
        call: move_cartesian
        args: {goal: goal, speed: speed}
        exit: [{call: gripper, args: {action: open}}]
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
  outer:
    params:
      target: {type: pose, set: primary}
      budget: {type: scalar, unit: s, default: 30 s}
      speed: {type: scalar, unit: m/s, default: 0.05 m/s}
    states:
      go:
        call: touch
        args: {goal: target, speed: speed}
        monitors:
          - {event: too_slow, kind: timeout, seconds: budget}
        exit: [{call: gripper, args: {action: close}}]
        exits: {success: away, failure: failed, too_slow: done}
      away:
        call: move_cartesian
        args: {goal: "along_z(target, -100 mm)", speed: 0.05 m/s}
        monitors:
          - {event: moved, kind: condition, expr: "norm(xyz(tcp) - xyz(target)) > 20 mm"}
        postconditions:
          - {condition: "gripper_closed", outcome: not_closed, after: [moved]}
        exits: {moved: done, reached: failed, collision: failed, timeout: failed, not_closed: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
  grip_inside:
    params:
      goal: {type: pose, set: primary}
    states:
      move:
        call: move_cartesian
        args: {goal: goal}
        exits:
          reached: {to: after, calls: [{call: gripper, args: {action: close}}]}
          collision: failed
          timeout: failed
      after:
        call: move_cartesian
        args: {goal: "along_z(goal, -50 mm)"}
        exits: {reached: done, collision: failed, timeout: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
  watch_grip:
    params:
      target: {type: pose, set: primary}
    states:
      go:
        call: grip_inside
        args: {goal: target}
        monitors: [{event: gripped, kind: gripper, state: closed}]
        exits: {gripped: done, success: done, failure: failed}
      done: {kind: final}
      failed: {kind: final, outcome: failure}
parts:
  a: {fixed: true}
)yaml";

// The target: 100 mm beside and below the robot's home (0.3, 0, 0.4), the tool pointing down.
const char* kTarget = "{position: [0.3 m, 0.1 m, 0.3 m], rpy: [180 deg, 0, 0]}";

// Compiles the skills with one task and runs it with --auto; \p overridden: the secondary
// parameters the task sets (each a note).
std::unique_ptr<Run> CompileAndRun(const std::string& task,
                                   const std::vector<std::string>& overridden = {}) {
  static int counter = 0;
  fs::path dir = fs::temp_directory_path() /
                 ("tcc_blocks_" + std::to_string(getpid()) + "_" + std::to_string(counter++));
  fs::create_directories(dir);
  std::string yaml = std::string(kSkills) + "tasks:\n  t: " + task + "\n";
  std::string workflow = (dir / "workflow.yaml").string();
  FILE* f = std::fopen(workflow.c_str(), "w");
  std::fputs(yaml.c_str(), f);
  std::fclose(f);
  tcc::pipeline::CompileOptions options;
  options.output_dir = (dir / "out").string();
  options.emit = {"bundle"};
  tcc::SourceManager sources;
  tcc::testing::DiagCapture diags;
  tcc::pipeline::RunCompile(workflow, options, sources, diags);
  for (const tcc::Diagnostic& d : diags.Sorted()) {
    if (d.severity >= tcc::Severity::kError) UNSCOPED_INFO(d.message);
  }
  REQUIRE_FALSE(diags.has_errors());
  for (const std::string& p : overridden)
    diags.Expect(tcc::DiagCode::kSecondaryOverride, "'" + p + "'");
  return RunBundle((dir / "out" / "bundle.json").string());
}

// Where the tool ended: the last sample's position.
Eigen::Vector3d LastTcp(const Run& run) {
  std::vector<const Event*> samples = run.Of("sample");
  REQUIRE_FALSE(samples.empty());
  const std::vector<double>& p = samples.back()->vector.at("pose");
  return {p[0], p[1], p[2]};
}

const Eigen::Vector3d kTargetXyz(0.3, 0.1, 0.3);

}  // namespace

TEST_CASE("blocks: a monitor written in YAML fires and ends its state on its own outcome",
          "[runtime][blocks]") {
  auto run = CompileAndRun(std::string("{type: hold, part: a, skill: outer, params: {target: ") +
                           kTarget + "}}");
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  // The nested skill ran to its end: the tool got to the target.
  CHECK(run->OutcomeOf("t/go/move") == "reached");
  CHECK(run->OutcomeOf("t/go") == "success");
  // The condition observer stopped the 100 mm move once the tool was 20 mm from the target
  // (the exit handler decelerates it within a few mm); the postcondition held.
  CHECK(run->OutcomeOf("t/away") == "moved");
  REQUIRE(run->Of("observer", "t/away").size() == 1);
  CHECK(run->Of("observer", "t/away").front()->Get("kind") == "condition");
  double away = (LastTcp(*run) - kTargetXyz).norm();
  CHECK(away > 0.02);
  CHECK(away < 0.03);
}

TEST_CASE("blocks: a called skill is a nested block; an outer monitor preempts it inside-out",
          "[runtime][blocks]") {
  auto run = CompileAndRun(std::string("{type: hold, part: a, skill: outer, params: {budget: 1 "
                                       "s, speed: 0.01 m/s, target: ") +
                               kTarget + "}}",
                           {"budget", "speed"});
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  std::vector<std::string> lines = run->Lines({"observer", "preempt", "exit_handler", "exit"});
  std::vector<std::string> expected = {"observer t/go too_slow", "preempt t/go/move",
                                       "exit_handler t/go/move", "exit t/go/move preempted",
                                       "exit_handler t/go",      "exit t/go too_slow"};
  REQUIRE(lines.size() >= expected.size());
  CHECK(std::vector<std::string>(lines.begin(), lines.begin() + 6) == expected);
  // Each exit handler ran its own call, the inner one first.
  std::vector<const Event*> calls = run->Of("call");
  REQUIRE(calls.size() == 2);
  CHECK(calls[0]->Get("path") == "t/go/move");
  CHECK(calls[1]->Get("path") == "t/go");
  CHECK(calls[0]->t < calls[1]->t);
  // The 1 s budget stopped the 0.01 m/s move about 10 mm from home, far from the target.
  CHECK(run->Of("observer", "t/go").front()->t == Approx(1.0).margin(1e-9));
  Eigen::Vector3d home(0.3, 0, 0.4);
  CHECK((LastTcp(*run) - home).norm() < 0.015);
  CHECK((LastTcp(*run) - kTargetXyz).norm() > 0.1);
}

TEST_CASE("blocks: an enclosing block's observers stay on while a transition's calls run",
          "[runtime][blocks]") {
  auto run = CompileAndRun(
      std::string("{type: hold, part: a, skill: watch_grip, params: {target: ") + kTarget + "}}");
  REQUIRE(run->loaded);
  CHECK(run->result.success);
  // The gripper closed during the transition move -> after: the outer observer fired then, so
  // 'after' was never entered and the block ended on the observer's event.
  CHECK(run->OutcomeOf("t/go/move") == "reached");
  CHECK(run->Of("enter", "t/go/after").empty());
  CHECK(run->OutcomeOf("t/go") == "gripped");
  REQUIRE(run->Of("call").size() == 1);
  CHECK(run->Of("call").front()->Get("result") == "preempted");
  // The tool stayed at the target, where the transition was.
  CHECK((LastTcp(*run) - kTargetXyz).norm() < 1e-3);
}
