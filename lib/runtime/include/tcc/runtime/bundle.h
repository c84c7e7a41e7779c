// The skill bundle as the runner sees it (spec/bundle.md): parts, the workflow FSM, and each
// task's composed-skill FSM of action blocks, with typed values and checked expressions.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tcc/model/expr.h"
#include "tcc/model/pose.h"
#include "tcc/model/value.h"
#include "tcc/support/source_loc.h"

namespace tcc::runtime {

/// The reserved outcomes every state has (RAFCON's model): errors end a state on `aborted`,
/// an enclosing block's observer ends it on `preempted`. Both may be wired like any other.
inline constexpr const char* kAborted = "aborted";
inline constexpr const char* kPreempted = "preempted";

/// A configuration, parameter or condition value: a typed constant, or a run-time expression
/// (parsed and checked when the bundle is validated, evaluated when the state is entered).
struct BValue {
  model::Type type;
  std::optional<model::Value> constant;
  std::string expr_text;
  std::shared_ptr<const model::Expr> expr;  // set for expressions that passed the checker
  SourceLoc loc;

  bool is_expr() const { return !constant.has_value(); }
};

using Config = std::map<std::string, BValue>;

/// depth_reached fires this close (m) to its depth unless the monitor gives a `tolerance`.
inline constexpr double kDepthTolerance = 2e-3;

struct Monitor {
  enum class Kind {
    kReached,
    kForceAbove,
    kTorqueAbove,
    kDepthReached,
    kTimeout,
    kCollision,
    kGripper,
    kCondition
  };
  std::string event;
  Kind kind = Kind::kTimeout;
  double threshold = 0;             // N or N*m (magnitudes)
  double tolerance = 0;             // m: kReached, and the slack of kDepthReached
  double depth = 0;                 // m
  double seconds = 0;               // s
  std::optional<model::Vec3> axis;  // unit vector in the task frame
  std::string gripper_state;        // "open", "closed", "failed"
  BValue condition;                 // kCondition: a bool expression
  SourceLoc loc;
};
std::string_view MonitorKindName(Monitor::Kind kind);

/// A transition call or an exit-handler call: `gripper` or `tool`.
struct CallArg {
  std::string text;
  double number = 0;
  bool is_number = false;
};
struct Call {
  std::string call;
  std::map<std::string, CallArg> args;
  SourceLoc loc;
};

/// A pre- or postcondition: a bool expression; when false the state ends on `outcome`.
/// Postconditions are checked after the outcomes in `after` (default: every outcome except
/// the reserved ones).
struct Condition {
  BValue expr;
  std::string outcome;
  std::vector<std::string> after;
  SourceLoc loc;
};

struct Fsm;

/// An action block (seed 004): an activity (an atomic skill, a dialog, or a nested FSM for
/// kind block), condition observers (monitors) and an exit handler that always runs.
struct State {
  enum class Kind { kSkill, kDialog, kFinal, kBlock };
  std::string name;
  Kind kind = Kind::kSkill;
  std::string skill;  // kSkill
  Config config;
  std::vector<Monitor> monitors;
  std::string outcome;  // kFinal
  std::string dialog;   // kDialog: the question
  std::vector<Call> exit_calls;
  std::vector<Condition> preconditions, postconditions;
  std::shared_ptr<Fsm> fsm;  // kBlock
  SourceLoc loc;
};
std::string_view StateKindName(State::Kind kind);

struct Transition {
  std::string from, on, to;
  std::vector<Call> calls;
  Config configure;
  SourceLoc loc;
};

struct Fsm {
  std::string initial;
  std::vector<State> states;
  std::vector<Transition> transitions;
  SourceLoc loc;

  const State* FindState(std::string_view name) const;
  const Transition* FindTransition(std::string_view from, std::string_view on) const;
};

struct Param {
  std::string name;
  model::Type type;
  std::string unit;
  std::string set;  // primary, secondary, internal
  std::string source;
  std::optional<BValue> value;  // a constant or an expression; empty for taught ones
  bool teach = false;
  bool hidden = false;
  std::string binding;  // the flow parameter it is bound to
  SourceLoc loc;
};

struct Task {
  std::string name, type, skill, agent, part, target;
  std::vector<Param> params;
  Fsm fsm;
  SourceLoc loc;

  const Param* FindParam(std::string_view name) const;
};

/// An extension of the draft (spec/bundle.md "Cylinders"): a cylindrical feature along its
/// frame's z axis from `z_min` to `z_max`, a shaft (peg) or a hole. The simulator uses these
/// pairs analytically where meshes are too coarse for a 0.05 mm clearance.
struct Cylinder {
  std::string feature;
  double radius = 0;
  double z_min = 0, z_max = 0;
  bool hole = false;
  bool blind = false;   // holes: the z_max end is closed
  double chamfer = -1;  // holes: entry chamfer width (m), < 0 for the simulator's default
  SourceLoc loc;
};

struct Part {
  std::string name;
  std::string mesh;  // relative to the bundle folder, empty when none
  bool fixed = false;
  model::Pose start, assembled;
  std::map<std::string, model::Pose> features;
  std::vector<Cylinder> cylinders;
  SourceLoc loc, mesh_loc;
};

struct Tool {
  std::string name, kind;
  std::optional<model::Pose> station;
  SourceLoc loc;
};

struct WorkflowNode {
  enum class Kind { kInitial, kTask, kDecision, kMerge, kFinal };
  std::string name;
  Kind kind = Kind::kTask;
  std::string task;
  BValue condition;
  std::string outcome;  // finals
  std::string next, then, otherwise;
  std::map<std::string, std::string> on;
  SourceLoc loc;
};

struct Workflow {
  std::string initial;
  std::vector<WorkflowNode> nodes;
  SourceLoc loc;
  const WorkflowNode* FindNode(std::string_view name) const;
};

struct Robot {
  model::Pose home, tool_frame;
  double max_speed = 0.25, max_acceleration = 1.2, max_force = 150;
};

struct Bundle {
  int version = 1;
  std::string name;
  std::string source_hash;
  std::string controller_profile;
  std::vector<std::string> implements;  // empty: the controller lists nothing (all allowed)
  std::vector<Part> parts;
  std::vector<Tool> tools;
  std::vector<Param> flow;
  Workflow workflow;
  std::vector<Task> tasks;
  Robot robot;
  SourceLoc loc;

  const Part* FindPart(std::string_view name) const;
  const Task* FindTask(std::string_view name) const;
  const Tool* FindTool(std::string_view name) const;
  const Param* FindFlow(std::string_view name) const;
};

}  // namespace tcc::runtime
