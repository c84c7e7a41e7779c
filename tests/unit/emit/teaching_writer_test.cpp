// The teachingPlugin writer and the tcc YAML writer on skills an import never produces: tcc
// state names, decisions and merges, poses written as YAML, model-bound feature frames.
#include "tcc/emit/teaching_writer.h"

#include <catch2/catch.hpp>

#include "tcc/emit/skill_yaml.h"

#include "../diag_capture.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {

model::ControllerProfile Profile() {
  model::ControllerProfile p;
  p.name = "teaching_dual_arm";
  model::CommandSignature grip;
  grip.name = "moveGripper";
  grip.display_name = "Gripper";
  for (const char* a : {"width", "tm", "gripperID"})
    grip.args.push_back(model::CommandArg{a, "double", 1, false, {}});
  p.commands.push_back(grip);
  return p;
}

model::ExprText Text(std::string t) {
  model::ExprText e;
  e.text = std::move(t);
  return e;
}

model::SkillNode Node(std::string name, model::SkillNode::Kind kind) {
  model::SkillNode n;
  n.name = std::move(name);
  n.kind = kind;
  return n;
}

model::SkillTransition Edge(std::string from, std::string to, std::string on = "") {
  model::SkillTransition t;
  t.from = std::move(from);
  t.to = std::move(to);
  t.on = std::move(on);
  return t;
}

// start -> open -> check -(true)-> join, -(false)-> open2 -> join -> done
model::Skill Sample() {
  using K = model::SkillNode::Kind;
  model::Skill s;
  s.name = "retry_open";
  s.description = "open the hand\nthen check";
  s.teaching_dialect = true;
  model::ModelInstance cap;
  cap.name = "cap";
  cap.master = "cap_master";
  cap.kind = "ee";
  s.models.push_back(cap);
  model::ParamDecl top;
  top.name = "topF";
  top.type.kind = model::ValueKind::kPose;
  top.model = "cap";
  top.model_frame = "top";
  top.default_value = Text("[0, 0, 0.01, 0, 0, 0]");
  s.params.push_back(top);
  model::ParamDecl grasp;
  grasp.name = "graspF";
  grasp.type.kind = model::ValueKind::kPose;
  model::ExprText lit = Text("pose(...)");
  lit.literal =
      model::Value::MakePose(model::Pose::FromRpy(model::Vec3(0, 0, 0.18), 0, -M_PI / 2, 0));
  grasp.default_value = lit;
  s.params.push_back(grasp);
  s.nodes = {Node("start", K::kInitial), Node("open", K::kCall),  Node("check", K::kDecision),
             Node("open2", K::kCall),    Node("join", K::kMerge), Node("done", K::kFinal)};
  for (int i : {1, 3}) {
    s.nodes[i].call = "moveGripper";
    s.nodes[i].args = {
        {"tm", Text("0.2"), {}}, {"width", Text("0.08"), {}}, {"gripperID", Text("0"), {}}};
  }
  s.nodes[2].condition = Text("_RESULT == 0");
  s.transitions = {Edge("start", "open"),         Edge("open", "check"),
                   Edge("check", "join", "true"), Edge("check", "open2", "false"),
                   Edge("open2", "join"),         Edge("join", "done")};
  return s;
}

std::vector<model::ModelMaster> Masters() {
  model::ModelMaster m;
  m.name = "cap_master";
  m.file = "cap.wrl";
  for (const char* f : {"bottom", "top"}) {
    model::MasterFrame fr;
    fr.name = f;
    fr.value = Text("origin");
    m.frames.push_back(fr);
  }
  return {m};
}

}  // namespace

TEST_CASE("export: ids, positions, ports, frames and poses of a tcc-written skill",
          "[emit][teaching]") {
  model::Skill s = Sample();
  testing::DiagCapture diags;
  std::optional<std::string> out = emit::WriteTeachingTasks({&s}, Masters(), Profile(), diags);
  REQUIRE(out);
  CHECK(diags.size() == 0);
  const std::string& y = *out;
  CHECK(y.find("- taskName: \"retry_open\"\n  comment: \"open the hand|then check\"\n") == 0);
  CHECK(y.find("    type: E.E.\n") != std::string::npos);
  // States get ids 1..6 in order and the generator's grid of positions, four a row.
  CHECK(y.find("  - id: 5\n    type: 6\n    pos:\n    - 0\n    - 140\n") != std::string::npos);
  // Arguments in the signature's order, whatever order the skill gives them in.
  CHECK(y.find("    - name: \"width\"\n      value: \"0.08\"\n    - name: \"tm\"\n") !=
        std::string::npos);
  CHECK(y.find("    disp_name: \"Gripper\"\n") != std::string::npos);
  // Port 0 of a decision is true, 1 false; the second entry of a merge is port 1.
  CHECK(y.find("  - source_id: 3\n    target_id: 5\n  - source_id: 3\n    target_id: 4\n    "
               "source_index: 1\n") != std::string::npos);
  CHECK(y.find("  - source_id: 4\n    target_id: 5\n    target_index: 1\n") != std::string::npos);
  // A frame bound to the master's second feature; a pose written in YAML in degrees.
  CHECK(y.find("    model_name: cap\n    model_param_id: 1\n") != std::string::npos);
  CHECK(y.find("    - 0.18\n    - 0\n    - -90\n    - 0\n") != std::string::npos);
  CHECK(y.find("  model_master:\n  - name: \"cap_master\"\n    file_name: \"cap.wrl\"\n    "
               "features:\n") != std::string::npos);
  CHECK(y.substr(y.size() - 2) == "\n\n");
}

TEST_CASE("export: what the plugin cannot express is an error", "[emit][teaching]") {
  model::Skill s = Sample();
  s.transitions.push_back(Edge("open2", "done", "timeout"));
  s.params[0].type.kind = model::ValueKind::kVec3;
  testing::DiagCapture diags;
  CHECK_FALSE(emit::WriteTeachingTasks({&s}, Masters(), Profile(), diags));
  CHECK(diags.error_count() == 2);
  diags.Expect(DiagCode::kTeachingExportUnsupported, "fires on 'timeout'");
  diags.Expect(DiagCode::kTeachingExportUnsupported, "plugin parameters are int, double or frame");
  s = Sample();
  s.teaching_dialect = false;
  testing::DiagCapture d2;
  CHECK_FALSE(emit::WriteTeachingTasks({&s}, Masters(), Profile(), d2));
  CHECK(d2.error_count() == 1);
  d2.Expect(DiagCode::kTeachingExportUnsupported, "is written in tcc's own dialect");
}

TEST_CASE("tcc YAML: transitions on their states, numbers as written", "[emit][teaching]") {
  model::Skill s = Sample();
  s.models[0].pose = Text("[0.4480, -0, 1e-3, 0, 0, 90]");
  emit::SkillYamlOptions o;
  o.header = {"made by a test"};
  o.project_name = "p";
  o.controller = "teaching_dual_arm";
  std::string y = emit::WriteSkillYaml({s}, Masters(), o);
  CHECK(y.find("# made by a test\ntcc: 1\nname: p\ncell: {controller: teaching_dual_arm}\n") == 0);
  CHECK(y.find("cap: {master: cap_master, kind: ee, pose: [0.4480, -0, 1e-3, 0, 0, 90]}") !=
        std::string::npos);
  CHECK(y.find("description: \"open the hand\\nthen check\"") != std::string::npos);
  CHECK(y.find("      check: {kind: decision, condition: \"_RESULT == 0\", then: join, else: "
               "open2}\n") != std::string::npos);
  CHECK(y.find("      join: {kind: merge, next: done}\n") != std::string::npos);
  CHECK(y.find("frame: top") != std::string::npos);
  CHECK(y.find("    frames:\n      bottom: \"origin\"\n      top: \"origin\"\n") !=
        std::string::npos);
}
