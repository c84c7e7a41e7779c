#include "tcc/load/project_loader.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "../diag_capture.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {
struct Run {
  SourceManager sm;
  testing::DiagCapture diags;
  std::optional<model::Project> project;
};

std::unique_ptr<Run> LoadFrom(const InMemoryFileSystem& fs, const std::string& entry) {
  auto r = std::make_unique<Run>();
  load::LoadOptions o;
  o.file_system = &fs;
  o.load_prelude = false;  // these tests are about the project's own files
  r->project = load::LoadProject(entry, o, r->sm, r->diags);
  return r;
}

const char* kWorkflow = R"(tcc: 1
name: demo
import: lib/common.yaml
parts:
  rotor:
    features:
      shaft: {type: cylinder, axis: [0, 0, 1], radius: 30.5 mm, center: [0, 0, 0], parameterrange: [0, 6.283185, 0 mm, 192 mm]}
    start: {position: [0, 250 mm, 0]}
tasks:
  insert_rotor: {type: insert, peg: rotor.shaft, hole: housing.bore, direction: [0, 0, -1]}
  place_lid: {type: place, part: lid.bottom, onto: housing.top, after: insert_rotor}
cell:
  controller: sim
  agents:
    robot: {can: [insert, place], durations: {insert: [20 s, 30 s]}}
    human: {}
)";

const char* kCommon = R"(tcc: 1
parts:
  housing:
    fixed: true
    pose: {position: [0, 0, 10 mm], rpy: [0, 0, 90 deg]}
    features:
      bore: {type: cylinder, axis: [0, 0, -1], radius: 30.55 mm, center: [0, 0, 0]}
      top: {type: plane, axis: [0, 0, 1], position: [0, 0, 200 mm], frame: {position: [0, 0, 200 mm]}}
  lid:
    features:
      bottom: {type: plane, axis: [0, 0, -1], position: [0, 0, 0]}
)";
}  // namespace

TEST_CASE("a project with an import loads completely", "[load]") {
  InMemoryFileSystem fs;
  fs.Add("p/workflow.yaml", kWorkflow);
  fs.Add("p/lib/common.yaml", kCommon);
  auto r = LoadFrom(fs, "p/workflow.yaml");
  REQUIRE(r->project);
  const model::Project& p = *r->project;
  CHECK(p.name == "demo");
  CHECK(p.files.size() == 2);
  REQUIRE(p.parts.size() == 3);
  CHECK(p.parts[0].name == "housing");  // imports are read first
  CHECK(p.parts[0].fixed);
  CHECK(p.parts[0].pose.position.z() == Approx(0.01));
  CHECK(p.parts[2].name == "rotor");
  CHECK(p.parts[2].features[0].primitive.radius == Approx(0.0305));
  CHECK(p.parts[2].features[0].primitive.parameter_range[3] == Approx(0.192));
  REQUIRE(p.parts[2].start);
  CHECK(p.parts[2].start->position.y() == Approx(0.25));
  REQUIRE(p.tasks.size() == 2);
  CHECK(p.tasks[0].type == model::TaskType::kInsert);
  CHECK(p.tasks[0].moving.part_index == 2);
  CHECK(p.tasks[0].target->part_index == 0);
  CHECK(p.tasks[0].directions[0].vector.z() == Approx(-1));
  REQUIRE(p.tasks[1].after.size() == 1);
  CHECK(p.tasks[1].after[0].task_index == 0);
  CHECK(p.cell.controller == "sim");
  REQUIRE(p.cell.agents.size() == 2);
  CHECK(p.cell.agents[0].durations.at("insert").hi == Approx(30));
  CHECK(p.cell.agents[1].kind == model::Agent::Kind::kHuman);
  // Every entity knows where it came from.
  CHECK(r->sm.path(p.parts[0].loc.file) == "p/lib/common.yaml");
  CHECK(p.tasks[1].after[0].loc.line == 11);
}

TEST_CASE("references that leave the project folder are never read", "[load]") {
  InMemoryFileSystem fs;
  fs.Add("p/workflow.yaml", "tcc: 1\nname: x\nparts:\n  a: {cad: ../secret.json}\n");
  fs.Add("secret.json", "{}");
  auto r = LoadFrom(fs, "p/workflow.yaml");
  REQUIRE(r->project);
  r->diags.Expect(DiagCode::kPathEscapesProject, "'../secret.json'");
  CHECK(r->sm.Find("secret.json") == kNoFile);
}

TEST_CASE("a symbolic link out of the project is refused", "[load]") {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "tcc_symlink_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "proj");
  std::ofstream(dir / "outside.json") << "{}";
  fs::create_symlink(dir / "outside.json", dir / "proj" / "part.json");
  std::ofstream(dir / "proj" / "workflow.yaml")
      << "tcc: 1\nname: x\nparts:\n  a: {cad: part.json}\n";
  SourceManager sm;
  testing::DiagCapture diags;
  auto project =
      load::LoadProject((dir / "proj" / "workflow.yaml").string(), load::LoadOptions{}, sm, diags);
  REQUIRE(project);
  diags.Expect(DiagCode::kPathEscapesProject, "'part.json'");
  fs::remove_all(dir);
}

TEST_CASE("diamond imports are read once; cycles are reported", "[load]") {
  InMemoryFileSystem fs;
  fs.Add("w.yaml", "tcc: 1\nname: x\nimport: [a.yaml, b.yaml]\n");
  fs.Add("a.yaml", "tcc: 1\nimport: c.yaml\n");
  fs.Add("b.yaml", "tcc: 1\nimport: c.yaml\n");
  fs.Add("c.yaml", "tcc: 1\nparts:\n  only: {fixed: true}\n");
  auto r = LoadFrom(fs, "w.yaml");
  REQUIRE(r->project);
  r->diags.ExpectNoMore();
  CHECK(r->project->parts.size() == 1);
  fs.Add("c.yaml", "tcc: 1\nimport: a.yaml\n");
  auto r2 = LoadFrom(fs, "w.yaml");
  r2->diags.Expect(DiagCode::kImportCycle, "'c.yaml' imports 'a.yaml'");
}

TEST_CASE("an unreadable entry file is fatal; a broken one yields no project", "[load]") {
  InMemoryFileSystem fs;
  auto r = LoadFrom(fs, "nope.yaml");
  CHECK_FALSE(r->project);
  CHECK(r->diags.has_fatal());
  CHECK(r->diags.Expect(DiagCode::kInputUnreadable, "'nope.yaml'").severity == Severity::kFatal);
  fs.Add("bad.yaml", "tcc: [\n");
  auto r2 = LoadFrom(fs, "bad.yaml");
  CHECK_FALSE(r2->project);
  r2->diags.Expect(DiagCode::kYamlSyntax);
}

TEST_CASE("the mesh unit defaults to mm, glTF to metres", "[load]") {
  InMemoryFileSystem fs;
  fs.Add("w.yaml",
         "tcc: 1\nname: x\nparts:\n  a: {mesh: a.glb}\n  b: {mesh: {file: b.stl, unit: in}}\n");
  load::LoadOptions o;
  o.file_system = &fs;
  o.load_meshes = false;
  SourceManager sm;
  testing::DiagCapture diags;
  auto p = load::LoadProject("w.yaml", o, sm, diags);
  REQUIRE(p);
  CHECK(p->parts[0].mesh->scale == 1);
  CHECK(p->parts[1].mesh->scale == Approx(0.0254));
}

TEST_CASE("a skill state's action block: exit calls, monitors, conditions, a dialog default",
          "[load][blocks]") {
  InMemoryFileSystem fs;
  fs.Add("w.yaml", R"yaml(tcc: 1
name: blocks
skills:
  s:
    params: {goal: {type: pose, set: primary}}
    states:
      go:
        call: move_cartesian
        args: {goal: goal}
        exit: [{call: gripper, args: {action: open}}]
        monitors: [{event: slow, kind: timeout, seconds: 2 s}]
        preconditions: ["gripper_closed", {condition: "holding != \"\"", outcome: empty}]
        postconditions: [{condition: "true", outcome: bad, after: [reached, timeout]}]
        exits: {reached: ask, slow: ask}
      ask:
        call: wait_user
        args: {message: "go on?"}
        default: continue
        exits: {continue: done}
      done:
        kind: final
        monitors: []
)yaml");
  auto r = LoadFrom(fs, "w.yaml");
  REQUIRE(r->project);
  // Only a state with an activity is an action block.
  r->diags.Expect(DiagCode::kInvalidValue, "'monitors' belongs to a state with an activity");
  r->diags.ExpectNoMore();
  const model::Skill* s = r->project->FindSkill("s");
  REQUIRE(s);
  const model::SkillNode* go = s->FindNode("go");
  REQUIRE(go);
  REQUIRE(go->exit_calls.size() == 1);
  CHECK(go->exit_calls[0].call == "gripper");
  CHECK(go->exit_calls[0].loc.line == 10);
  REQUIRE(go->monitors.size() == 1);
  CHECK(go->monitors[0].event == "slow");
  CHECK(go->monitors[0].kind == "timeout");
  CHECK(go->monitors[0].kind_loc.line == 11);
  REQUIRE(go->monitors[0].args.size() == 1);
  CHECK(go->monitors[0].args[0].name == "seconds");
  REQUIRE(go->preconditions.size() == 2);
  CHECK(go->preconditions[0].expr.text == "gripper_closed");
  CHECK(go->preconditions[0].outcome.empty());
  CHECK(go->preconditions[1].outcome == "empty");
  REQUIRE(go->postconditions.size() == 1);
  CHECK(go->postconditions[0].after == std::vector<std::string>{"reached", "timeout"});
  const model::SkillNode* ask = s->FindNode("ask");
  REQUIRE(ask);
  CHECK(ask->dialog_default == "continue");
  CHECK(ask->dialog_default_loc.line == 18);
}
