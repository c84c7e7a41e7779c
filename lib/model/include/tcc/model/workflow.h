// Workflows (spec/workflows.md): a state machine of tasks with decisions, merges and
// sub-workflows; flow parameters shared by name between task parameters; model nodes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tcc/model/expr.h"
#include "tcc/model/skill.h"
#include "tcc/model/value.h"
#include "tcc/support/source_loc.h"

namespace tcc::model {

struct FlowParam {
  std::string name;
  SourceLoc loc;
  Type type;
  std::string unit;
  std::optional<ExprText> value;  // initial value
};

/// A model node: a physical object of the workflow (a part, or an instance of a master).
struct FlowModel {
  std::string name;
  SourceLoc loc;
  std::string part;    // the part it is
  std::string master;  // or a master it instantiates
};

/// `task_param: flow_param` or `task_param: model.frame` on a task node.
struct Binding {
  std::string param;   // the task (or sub-workflow) parameter
  std::string source;  // flow parameter, model node, model.frame, or an expression
  SourceLoc loc;
};

struct WorkflowNode {
  enum class Kind { kInitial, kFinal, kTask, kDecision, kMerge, kSubworkflow };
  std::string name;
  SourceLoc loc;
  Kind kind = Kind::kTask;
  std::string task;      // kTask: a task of `tasks:`
  std::string skill;     // kTask without `task`: a skill instantiated directly
  std::string workflow;  // kSubworkflow
  SourceLoc ref_loc;
  ExprText condition;               // kDecision
  std::string outcome = "success";  // kFinal
  std::vector<Binding> bindings;    // params
  std::vector<Binding> models;      // skill model instance -> model node / part
  std::vector<Argument> params;     // explicit values on this node (by name)
};

struct WorkflowEdge {
  std::string from, to;
  enum class When { kAlways, kTrue, kFalse } when = When::kAlways;
  SourceLoc loc;
};

struct Workflow {
  std::string name;
  SourceLoc loc;
  std::string description;
  std::vector<FlowParam> params;  // flow parameters; for a sub-workflow also its interface
  std::vector<FlowModel> models;
  std::vector<WorkflowNode> nodes;
  std::vector<WorkflowEdge> edges;

  const WorkflowNode* FindNode(std::string_view n) const;
  const FlowParam* FindParam(std::string_view n) const;
};

}  // namespace tcc::model
