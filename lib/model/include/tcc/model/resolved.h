// The resolved program (spec/resolve.md): every task instance of the workflow with the value
// of every parameter of its skill and where that value came from.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tcc/model/bundle.h"
#include "tcc/model/skill.h"
#include "tcc/model/value.h"
#include "tcc/support/source_loc.h"

namespace tcc::model {

/// A value the stages before resolution know about a task (its "task context"): geometry,
/// CAD frames, inferred process parameters. `source` is its provenance
/// ("geometry:insert_littlerotor.clearance", "fuzzy:peg_in_hole rules 3,7", "cad:...").
struct ContextValue {
  Value value;
  std::string source;
};

/// What the pipeline hands to resolution for one task: its context and the selected skill.
struct TaskContext {
  std::map<std::string, ContextValue> symbols;
  std::string skill;                   // selected (or given) composed skill
  std::string selection_reason;        // "clearance <= 0.5 mm"
  std::vector<Argument> skill_params;  // skill parameter -> context expression (selection rule)
  /// Why each selection candidate did not apply (notes for "no skill selected").
  std::vector<std::pair<SourceLoc, std::string>> rejected;
};

struct ResolvedParam {
  std::string name;
  Type type;
  std::string unit;
  ParamSet set = ParamSet::kSecondary;
  enum class State { kValue, kRuntime, kTaught, kMissing } state = State::kMissing;
  std::optional<Value> value;  // kValue
  std::string expr;            // kRuntime: the residual expression, evaluated by the runner
  /// "explicit", "flow:<name>", "table:<table> <row>", "inferred:<source>", "default", "teach".
  std::string source;
  std::string binding;  // the flow parameter it is bound to, if any
  bool hidden = false;
  bool output = false;
  SourceLoc loc;  // where the value was written
};

struct ResolvedModel {
  std::string name;   // the skill's model instance
  std::string bound;  // the part or workflow model it stands for
};

struct TaskInstance {
  std::string path;  // "insert_littlerotor", or "screw_a/drive" inside a sub-workflow
  std::string task;  // the task of `tasks:` (empty for a skill node)
  std::string skill;
  std::string selection_reason;
  SourceLoc loc;  // the workflow node, or the task
  std::vector<ResolvedParam> params;
  std::vector<ResolvedModel> models;
  /// The skill's state machine with every value checked and folded (lib/resolve), as the
  /// bundle carries it; empty when the skill is unknown.
  std::optional<bundle::Fsm> fsm;

  const ResolvedParam* Find(std::string_view n) const {
    for (const auto& p : params) {
      if (p.name == n) return &p;
    }
    return nullptr;
  }
};

struct ResolvedFlowParam {
  std::string path;  // "wing_pose", "screw_a/torque"
  Type type;
  std::string unit;
  std::optional<Value> value;
  bool runtime = false;                       // written by a task while the program runs
  std::vector<std::string> readers, writers;  // "task.param"
};

/// The workflow with its sub-workflows expanded into one state machine over task instances
/// (what the bundle's `workflow` is). Node names are instance paths ("screw_a/pick").
struct FlatNode {
  std::string name;
  enum class Kind { kTask, kDecision, kMerge, kFinal } kind = Kind::kTask;
  std::string instance;             // kTask
  std::string condition;            // kDecision, with flow parameters renamed to their paths
  std::string outcome = "success";  // kFinal
  std::string next, then_node, else_node;
};

struct FlatWorkflow {
  bool present = false;  // false: the project gives no workflow (the plan makes one)
  std::string initial;
  std::vector<FlatNode> nodes;
};

struct ResolvedProgram {
  std::vector<TaskInstance> instances;
  std::vector<ResolvedFlowParam> flow;
  FlatWorkflow workflow;
};

}  // namespace tcc::model
