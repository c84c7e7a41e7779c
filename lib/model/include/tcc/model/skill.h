// Skills (spec/skills.md): atomic skills, controller profiles, composed skills / task models,
// and model masters. A composed skill (seed 001) and a task model (seed 000) are one thing
// in tcc: a parameterized state machine whose call nodes run atomic skills or controller
// commands, with models, side effects and metadata.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tcc/model/expr.h"
#include "tcc/model/node.h"
#include "tcc/model/pose.h"
#include "tcc/model/value.h"
#include "tcc/support/source_loc.h"

namespace tcc::model {

/// Seed 004's parameter sets: the user must give or teach primary ones; secondary ones have
/// safe defaults that experienced users may tune; internal ones are fixed by the skill author.
enum class ParamSet { kPrimary, kSecondary, kInternal };
std::string_view ParamSetName(ParamSet s);

/// A derivation-table lookup (seed 004 iii): value = table[row given by param `key`][column].
struct Derivation {
  std::string table;
  std::string key;     // the parameter whose value selects the row
  std::string column;  // defaults to the parameter's own name
  SourceLoc loc;
};

struct ParamDecl {
  std::string name;
  SourceLoc loc;
  Type type;
  std::string unit;  // as written, for display ("N*m"); SI values inside
  ParamSet set = ParamSet::kSecondary;
  std::optional<ExprText> default_value;
  std::optional<double> min, max;  // SI, scalars only
  bool teach = false;              // may be taught at run time when no value is given
  bool hidden = false;             // kept out of user-facing views (teachingPlugin `hide`)
  bool output = false;             // written by the skill (a recognised pose)
  std::optional<Derivation> derive;
  std::string display_name;
  std::string description;
  std::string model;        // bound to a model instance's pose (teachingPlugin model_name)
  std::string model_frame;  // "" = the model's origin, else a frame of its master
};

struct Argument {
  std::string name;
  ExprText value;
  SourceLoc loc;  // of the key
};

/// A condition observer of an atomic skill (spec/bundle.md "monitor"): which event it raises,
/// what it observes, and its settings as expressions over the skill's configuration.
struct MonitorDecl {
  std::string event;
  std::string kind;  // reached, force_above, torque_above, depth_reached, timeout, collision, ...
  std::vector<Argument> args;
  SourceLoc loc;
  SourceLoc event_loc, kind_loc;  // of the values, for diagnostics
};

/// An atomic skill: a controller-level behaviour with configuration and events.
struct AtomicSkill {
  std::string name;
  SourceLoc loc;
  std::string description;
  std::vector<ParamDecl> params;
  std::vector<std::string> events;  // outcomes its monitors raise
  std::vector<MonitorDecl> monitors;
  std::vector<std::string> inputs, outputs;
  const ParamDecl* FindParam(std::string_view n) const;
};

/// A command as a controller registers it (teachingPlugin `registerCommand`).
struct CommandArg {
  std::string name;
  std::string type;  // "double", "int", "string"
  int length = 1;    // 3 for xyz, 6 for a frame, ...
  bool out = false;  // written back into the argument's task parameter
  SourceLoc loc;
};

struct CommandSignature {
  std::string name;
  SourceLoc loc;
  std::string display_name;
  std::string returns = "boolean";
  std::vector<CommandArg> args;
};

struct ControllerProfile {
  std::string name;
  SourceLoc loc;
  std::string description;
  std::vector<std::string> implements;  // atomic skills this controller runs
  std::vector<CommandSignature> commands;
  const CommandSignature* FindCommand(std::string_view n) const;
  bool Implements(std::string_view atomic) const;
};

struct ModelAction {
  enum class Kind { kAttach, kDetach } kind = Kind::kAttach;
  std::string model;
  ExprText target;  // the hand or gripper id expression
  SourceLoc loc;
};

/// A function call on a transition or in a state's exit handler (the gripper):
/// `{call: gripper, args: {action: close}}`.
struct TransitionCall {
  std::string call;
  std::vector<Argument> args;
  SourceLoc loc;
};

/// A state's pre- or postcondition (seed 004, spec/skills.md "Action blocks"): a bool
/// expression over the skill's parameters and the run-time names; when false the state ends on
/// `outcome` (default precondition_failed / postcondition_failed). A postcondition is checked
/// after the outcomes in `after` (default: every one that is not reserved).
struct ConditionDecl {
  ExprText expr;
  std::string outcome;
  SourceLoc outcome_loc;
  std::vector<std::string> after;
  std::vector<SourceLoc> after_locs;
  std::string description;
  SourceLoc loc;
};

/// A call state's activity is an atomic skill, a controller command, or another skill (a
/// composed skill calling a composed skill: a nested action block, seed 004 Fig. 3).
struct SkillNode {
  enum class Kind { kInitial, kFinal, kCall, kDecision, kMerge };
  std::string name;
  SourceLoc loc;
  Kind kind = Kind::kCall;
  std::string call;  // atomic skill or command
  SourceLoc call_loc;
  std::vector<Argument> args;       // by name
  ExprText condition;               // decisions
  std::string outcome = "success";  // final nodes
  std::vector<ModelAction> model_actions;
  /// `transfer: true`: a move through free space between two clear poses, which lib/motion
  /// plans around the cell's parts (spec/motion.md); other moves stay straight lines.
  bool transfer = false;
  std::string display_name;
  std::vector<double> layout;  // editor position (kept for teachingPlugin round trips)
  // The action block around the activity (seed 004): its exit handler's calls (run however the
  // state ends), its own condition observers (each event an outcome of the state), and its
  // pre- and postconditions.
  std::vector<TransitionCall> exit_calls;
  std::vector<MonitorDecl> monitors;
  std::vector<ConditionDecl> preconditions, postconditions;
  /// A wait_user state: the answer tcc-run --auto gives (empty: abort).
  std::string dialog_default;
  SourceLoc dialog_default_loc;
};

struct SkillTransition {
  std::string from, to;
  /// The event or outcome it fires on; empty: the default exit (a call's success, a merge,
  /// the initial node); "true"/"false" for decisions.
  std::string on;
  std::vector<TransitionCall> calls;
  std::vector<Argument> configure;  // reconfiguration of the next state
  SourceLoc loc;
};

struct ModelInstance {
  std::string name;
  SourceLoc loc;
  std::string master;
  std::string kind = "work";  // work | env | ee (teachingPlugin Work / Env. / E.E.)
  /// Where the task expects the model when it starts, and where it leaves it (expressions
  /// over the skill's parameters; empty: unknown). Used to check that consecutive tasks
  /// sharing a model agree (TCC0925).
  ExprText pose;
  ExprText end_pose;
  bool hidden = false;
};

struct Attachment {
  std::string name;
  SourceLoc loc;
};

struct Skill {
  std::string name;
  SourceLoc loc;
  std::string description;
  std::string display_name;
  std::vector<std::string> keywords;
  std::vector<Attachment> images, files;
  std::string initialize;  // teachingPlugin "exec env" text
  /// Imported from the teachingPlugin: bare numbers in angle positions are degrees there
  /// (spec/expressions.md "Dialects"); `dialect: teaching` in YAML.
  bool teaching_dialect = false;
  std::vector<ParamDecl> params;
  std::vector<ModelInstance> models;
  std::vector<SkillNode> nodes;
  std::vector<SkillTransition> transitions;

  const ParamDecl* FindParam(std::string_view n) const;
  const SkillNode* FindNode(std::string_view n) const;
  const ModelInstance* FindModel(std::string_view n) const;
};

/// A model master: a reusable 3D model with named frames (teachingPlugin model_master).
struct MasterFrame {
  std::string name;
  ExprText value;  // teachingPlugin: "origin + [x, y, z, R, P, Y]"
  Pose pose;       // evaluated, relative to the master's origin
  SourceLoc loc;
};

struct ModelMaster {
  std::string name;
  SourceLoc loc;
  std::string file;  // 3D model file (mesh, or the teachingPlugin's VRML)
  std::string image;
  std::vector<MasterFrame> frames;
};

}  // namespace tcc::model
