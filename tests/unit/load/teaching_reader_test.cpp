// The teachingPlugin task reader: every field of both formats lands where spec/teaching.md
// says, numbers keep their text, and problems are located.
#include <catch2/catch.hpp>

#include "tcc/load/document.h"
#include "tcc/load/project_loader.h"
#include "tcc/load/teaching.h"
#include "tcc/support/file_system.h"

#include "../diag_capture.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

namespace {

struct Imported {
  SourceManager sources;
  testing::DiagCapture diags;
  std::optional<model::Project> library;
  std::optional<load::TeachingImport> result;
};

std::unique_ptr<Imported> Import(const std::string& text) {
  auto r = std::make_unique<Imported>();
  // The shipped profiles, from the standard library.
  InMemoryFileSystem fs;
  fs.Add("lib.yaml", "tcc: 1\nname: lib\n");
  load::LoadOptions lo;
  lo.file_system = &fs;
  r->library = load::LoadProject("lib.yaml", lo, r->sources, r->diags);
  REQUIRE(r->library);
  const model::ControllerProfile* profile = r->library->FindProfile("teaching_dual_arm");
  REQUIRE(profile);
  FileId f = r->sources.AddBuffer("task.yaml", text);
  std::optional<model::Node> root = load::ParseYaml(r->sources, f, r->diags);
  REQUIRE(root);
  load::TeachingReadOptions options;
  options.profile = profile;
  r->result = load::ReadTeachingTasks(*root, options, r->diags);
  return r;
}

// Every diagnostic as "TCCnnnn line: message", consumed: the tests check the whole list.
std::vector<std::string> Messages(testing::DiagCapture& diags) {
  std::vector<std::string> out;
  for (const auto& d : diags.TakeAll())
    out.push_back(FormatDiagCode(d.code) + " " + std::to_string(d.loc.line) + ": " + d.message);
  return out;
}

const model::SkillTransition* FindTransition(const model::Skill& s, const std::string& from,
                                             const std::string& on) {
  for (const auto& t : s.transitions) {
    if (t.from == from && t.on == on) return &t;
  }
  return nullptr;
}

const char* kCurrent = R"yaml(- taskName: "check and place"
  comment: "line one|line two"
  initialize: "a|b"
  models:
  - {name: "bottle", master_name: "bottle master", type: Work, pos: [0.4, 0.2, 0.872, 0, 0, 90.0], hide: true}
  - {name: "table", master_name: "table", type: Env., pos: [0, 0, 0.7, 0, 0, 0]}
  - {name: "hand", master_name: "table", type: E.E., pos: [0, 0, 0, 0, 0, 0]}
  states:
  - {id: 1, type: 1, pos: [0, 0]}
  - id: 2
    type: 5
    pos: [120.5, -3]
    cmd_name: "moveGripper"
    disp_name: "Open"
    arguments:
    - {name: "width", value: "(finger + 0.04)"}
    - {name: "tm", value: "0.2"}
    - {name: "gripperID", value: "handID"}
    model_actions:
    - {action: "attach", model: "bottle", target: "handID"}
    - {action: "detach", model: "bottle"}
  - {id: 7, type: 3, condition: "_RESULT == 0 || handID == 1|", pos: [240, 0]}
  - {id: 8, type: 6, pos: [360, 0]}
  - {id: 9, type: 2, pos: [480, 0]}
  transactions:
  - {source_id: 1, target_id: 2}
  - {source_id: 2, target_id: 7}
  - {source_id: 7, target_id: 8, source_index: 1}
  - {source_id: 7, target_id: 8, target_index: 1}
  - {source_id: 8, target_id: 9}
  parameters:
  - {param_type: 3, name: "capF", disp_name: "cap", values: [0, 0, 0.095, 0, 0, 0], model_name: bottle, model_param_id: 1, hide: false}
  - {param_type: 3, name: "bottleF", disp_name: "bottleF", values: [0.4, 0.2, 0.872, 0, 0, 90.0], model_name: bottle, model_param_id: -1, hide: true}
  - {param_type: 2, name: "finger", disp_name: "finger", units: "m", values: [0.0130], hide: false}
  - {param_type: 1, name: "handID", disp_name: "hand (0 = left)", values: 0, hide: false}
  files: [{name: "a.mp4"}]
  images: [{name: "b.png"}, {name: "c d.png"}]
  model_master:
  - name: "bottle master"
    file_name: "greentea350hrp.wrl"
    image_file_name: "greentea350.jpg"
    features:
    - {name: "bottom", value: "origin"}
    - {name: "cap_frame", value: "origin + [0, 0, 0.095, 0, 0, 0]"}
  - {name: "table", file_name: "table.wrl"}
)yaml";

}  // namespace

TEST_CASE("current format: every field lands in the skill", "[load][teaching]") {
  auto r = Import(kCurrent);
  REQUIRE(r->result);
  // The master name with a space is the one normalisation of this file.
  std::vector<std::string> msgs = Messages(r->diags);
  REQUIRE(msgs.size() == 1);
  CAPTURE(msgs[0]);
  CHECK(msgs[0].rfind("TCC0959 39:", 0) == 0);
  REQUIRE(r->result->skills.size() == 1);
  const model::Skill& s = r->result->skills[0];
  CHECK(s.name == "check_and_place");
  CHECK(s.display_name == "check and place");
  CHECK(s.description == "line one\nline two");
  CHECK(s.initialize == "a\nb");
  CHECK(s.teaching_dialect);
  CHECK(r->result->tasks[0].format == load::TeachingFormat::kCurrent);

  REQUIRE(s.models.size() == 3);
  CHECK(s.models[0].master == "bottle_master");
  CHECK(s.models[0].kind == "work");
  CHECK(s.models[0].hidden);
  CHECK(s.models[0].pose.text == "[0.4, 0.2, 0.872, 0, 0, 90.0]");  // as written
  CHECK(s.models[1].kind == "env");
  CHECK(s.models[2].kind == "ee");

  REQUIRE(s.params.size() == 4);
  CHECK(s.params[0].type.kind == model::ValueKind::kPose);
  CHECK(s.params[0].model == "bottle");
  CHECK(s.params[0].model_frame == "cap_frame");  // model_param_id 1 counts from 0
  CHECK(s.params[0].display_name == "cap");
  CHECK(s.params[1].model_frame.empty());
  CHECK(s.params[1].hidden);
  CHECK(s.params[1].display_name.empty());  // the same as the name
  CHECK(s.params[2].type.kind == model::ValueKind::kScalar);
  CHECK(s.params[2].unit == "m");
  CHECK(s.params[2].default_value->text == "0.0130");  // one-element list, text kept
  CHECK(s.params[3].type.kind == model::ValueKind::kInt);
  CHECK(s.params[3].default_value->text == "0");

  REQUIRE(s.nodes.size() == 5);
  CHECK(s.nodes[0].name == "s1");
  CHECK(s.nodes[0].kind == model::SkillNode::Kind::kInitial);
  const model::SkillNode& open = s.nodes[1];
  CHECK(open.call == "moveGripper");
  CHECK(open.display_name == "Open");
  CHECK(open.layout == std::vector<double>{120.5, -3});
  REQUIRE(open.args.size() == 3);
  CHECK(open.args[0].name == "width");
  CHECK(open.args[0].value.text == "(finger + 0.04)");
  CHECK(open.args[2].name == "gripperID");
  REQUIRE(open.model_actions.size() == 2);
  CHECK(open.model_actions[0].kind == model::ModelAction::Kind::kAttach);
  CHECK(open.model_actions[0].target.text == "handID");
  CHECK(open.model_actions[1].kind == model::ModelAction::Kind::kDetach);
  CHECK(open.model_actions[1].target.empty());
  CHECK(s.nodes[2].kind == model::SkillNode::Kind::kDecision);
  CHECK(s.nodes[2].condition.text == "_RESULT == 0 || handID == 1\n");  // '||' stays an operator
  CHECK(s.nodes[3].kind == model::SkillNode::Kind::kMerge);
  CHECK(s.nodes[4].kind == model::SkillNode::Kind::kFinal);

  // "transactions" (the plugin's misspelling); decision port 0 is true, 1 false.
  REQUIRE(s.transitions.size() == 5);
  CHECK(FindTransition(s, "s7", "false")->to == "s8");
  CHECK(FindTransition(s, "s7", "true")->to == "s8");
  CHECK(FindTransition(s, "s2", "")->to == "s7");

  REQUIRE(s.files.size() == 1);
  CHECK(s.images[1].name == "c d.png");
  REQUIRE(r->result->masters.size() == 2);
  const model::ModelMaster& m = r->result->masters[0];
  CHECK(m.name == "bottle_master");
  CHECK(m.file == "greentea350hrp.wrl");
  CHECK(m.image == "greentea350.jpg");
  REQUIRE(m.frames.size() == 2);
  CHECK(m.frames[1].value.text == "origin + [0, 0, 0.095, 0, 0, 0]");
}

TEST_CASE("2017 format: rname, pos_x..rot_z, elem_num, values text, seq", "[load][teaching]") {
  auto r = Import(R"yaml(-
  taskName: "move (old)"
  comment: ""
  models:
    - {name: "pet bottle", rname: "cover", type: Work, file_name: "greentea350hrp.wrl",
       pos_x: 0.35, pos_y: 0, pos_z: 0.872, rot_x: 0, rot_y: -0, rot_z: 90}
    - {name: "other bottle", rname: "cover2", type: Env., file_name: "greentea350hrp.wrl",
       pos_x: 0.5, pos_y: 0, pos_z: 0.872, rot_x: 0, rot_y: 0, rot_z: 0}
  states:
    - {id: 189, type: 1, condition: "", pos_x: 47.9402326, pos_y: 52.6}
    - id: 190
      type: 5
      cmd_name: "moveArm"
      condition: ""
      pos_x: 84
      pos_y: 96
      model_actions: [{action: "attach", model: "cover", target: "handID"}]
      arguments:
        - {seq: 3, name: "tm", value: "1.0"}
        - {seq: 1, name: "xyz", value: "xyz(parts_poseG)"}
        - {seq: 4, name: "armID", value: "handID"}
        - {seq: 2, name: "rpy", value: "rpy(parts_poseG)"}
    - {id: 199, type: 2, pos_x: 298, pos_y: 482}
  transitions:
    - {source_id: 189, target_id: 190}
    - {source_id: 190, target_id: 199}
  parameters:
    - {name: "sub-object pos", rname: "parts_poseG", type: 1, model_name: "cover", units: "", elem_num: 6, elem_type: "",
       values: "0.3500, 0.0000, 0.8720, 0.0000, 0.0000, 0.0000"}
    - {name: "hand", rname: "handID", type: 0, model_name: "", units: "", elem_num: 1, elem_type: "int", values: "1"}
    - {name: "distance", rname: "dist", type: 0, model_name: "", units: "", elem_num: 1, elem_type: 0, values: "0.0600"}
  files: []
  images: []
)yaml");
  REQUIRE(r->result);
  CHECK(Messages(r->diags).empty());
  const model::Skill& s = r->result->skills[0];
  CHECK(r->result->tasks[0].format == load::TeachingFormat::kLegacy2017);
  CHECK(s.name == "move_old");
  REQUIRE(s.models.size() == 2);
  CHECK(s.models[0].name == "cover");
  CHECK(s.models[0].pose.text == "[0.35, 0, 0.872, 0, -0, 90]");
  // One master per VRML file, named after the first model that uses it.
  REQUIRE(r->result->masters.size() == 1);
  CHECK(r->result->masters[0].name == "pet_bottle");
  CHECK(s.models[1].master == "pet_bottle");
  CHECK(s.models[1].kind == "env");
  REQUIRE(s.params.size() == 3);
  CHECK(s.params[0].name == "parts_poseG");
  CHECK(s.params[0].display_name == "sub-object pos");
  CHECK(s.params[0].model == "cover");
  CHECK(s.params[0].default_value->text == "[0.3500, 0.0000, 0.8720, 0.0000, 0.0000, 0.0000]");
  CHECK(s.params[1].type.kind == model::ValueKind::kInt);
  CHECK(s.params[2].type.kind == model::ValueKind::kScalar);
  CHECK(s.params[2].default_value->text == "0.0600");
  const model::SkillNode& arm = s.nodes[1];
  REQUIRE(arm.args.size() == 4);
  CHECK(arm.args[0].name == "xyz");  // sorted by seq
  CHECK(arm.args[1].value.text == "rpy(parts_poseG)");
  CHECK(arm.args[3].name == "armID");
  CHECK(arm.layout == std::vector<double>{84, 96});
  CHECK(s.nodes[0].layout == std::vector<double>{47.9402326, 52.6});
}

TEST_CASE("positional arguments take the profile's names", "[load][teaching]") {
  auto r = Import(R"yaml(- taskName: "t"
  states:
  - {id: 1, type: 5, pos: [0, 0], cmd_name: "moveHead", disp_name: "Head",
     arguments: [{name: "a", value: "[0, 10]"}, {name: "tm", value: "1"}]}
)yaml");
  REQUIRE(r->result);
  std::vector<std::string> msgs = Messages(r->diags);
  REQUIRE(msgs.size() == 1);
  CAPTURE(msgs[0]);
  CHECK(msgs[0].rfind("TCC0951 4:", 0) == 0);
  CHECK(r->result->skills[0].nodes[0].args[0].name == "angles");
}

TEST_CASE("tasks of one file share masters and get unique skill names", "[load][teaching]") {
  auto r = Import(R"yaml(- taskName: "pick"
  models: [{name: "b", master_name: "bottle", type: Work, pos: [0, 0, 0, 0, 0, 0]}]
  model_master: [{name: "bottle", file_name: "b.wrl"}]
- taskName: "pick"
  models: [{name: "b", master_name: "bottle", type: Work, pos: [1, 0, 0, 0, 0, 0]}]
  model_master: [{name: "bottle", file_name: "b.wrl"}]
- taskName: "9 lives"
)yaml");
  REQUIRE(r->result);
  CHECK(Messages(r->diags).empty());
  REQUIRE(r->result->skills.size() == 3);
  CHECK(r->result->skills[0].name == "pick");
  CHECK(r->result->skills[1].name == "pick_2");
  CHECK(r->result->skills[2].name == "t_9_lives");
  CHECK(r->result->masters.size() == 1);
}

TEST_CASE("problems are located and stop nothing else", "[load][teaching]") {
  auto r = Import(R"yaml(- taskName: "t"
  models: [{name: "b", master_name: "b", type: Work, pos: [0, 0, 0]}]
  states:
  - {id: 1, type: 1, pos: [0, 0]}
  - {id: 2, type: 5, pos: [0, 0], cmd_name: "fly", arguments: []}
  - {id: 3, type: 2, pos: [0, 0]}
  transitions:
  - {source_id: 1, target_id: 2}
  - {source_id: 1, target_id: 3}
  model_master: [{name: "b", file_name: "b.wrl"}]
)yaml");
  REQUIRE(r->result);
  std::vector<std::string> msgs = Messages(r->diags);
  REQUIRE(msgs.size() == 3);
  CHECK(msgs[0].rfind("TCC0954 2:", 0) == 0);  // pos has 3 numbers
  CHECK(msgs[1].rfind("TCC0907 5:", 0) ==
        0);  // no command 'fly'; its transition is not reported again
  CHECK(msgs[2].rfind("TCC0959 10:", 0) == 0);  // the master is now unused
  CHECK(r->diags.error_count() == 2);
}

TEST_CASE("not a task list", "[load][teaching]") {
  auto r = Import("flowName: capping\n");
  CHECK_FALSE(r->result);
  REQUIRE(r->diags.error_count() == 1);
  std::vector<std::string> msgs = Messages(r->diags);
  REQUIRE(msgs.size() == 1);
  CHECK(msgs[0].rfind("TCC0950 1:", 0) == 0);
}

TEST_CASE("plugin names become tcc identifiers", "[load][teaching]") {
  CHECK(load::TeachingIdentifier("pick and place") == "pick_and_place");
  CHECK(load::TeachingIdentifier("pick (YCB driver bit)") == "pick_YCB_driver_bit");
  CHECK(load::TeachingIdentifier("  ") == "t_");
  CHECK(load::TeachingIdentifier("2nd try") == "t_2nd_try");
  CHECK(load::TeachingIdentifier("ok-name_1") == "ok-name_1");
}
