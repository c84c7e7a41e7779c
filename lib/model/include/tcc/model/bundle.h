// The skill bundle as data (spec/bundle.md): what bundle.json says, field for field. lib/emit
// builds it from the resolved program (BuildBundle) and writes it (the one writer); the runner
// reads it back into this type (the one reader) and then executes it. A test writes every
// example, reads it and writes it again: the bytes must not change. Fields the format lets a
// writer leave out are optional here, so that what is read is what was written; the runner's
// defaults are applied where it uses them, not when it reads.
#pragma once

#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tcc/model/expr.h"
#include "tcc/model/pose.h"
#include "tcc/model/value.h"
#include "tcc/support/source_loc.h"

namespace tcc::bundle {

/// The reserved outcomes every state has (RAFCON's model): errors end a state on `aborted`,
/// an enclosing block's observer ends it on `preempted`. Both may be wired like any other.
inline constexpr const char* kAborted = "aborted";
inline constexpr const char* kPreempted = "preempted";

/// The names a run-time expression may read besides the task's parameters, the flow
/// parameters and the parts' poses (spec/expressions.md "Run-time names"): what the runner
/// senses. Conditions and condition monitors of a skill's states may use them.
struct RuntimeName {
  const char* name;
  model::Type type;
};
const std::vector<RuntimeName>& RuntimeNames();

/// A configuration, parameter or condition value: a typed constant, or a run-time expression
/// (parsed and checked when the bundle is validated, evaluated when the state is entered).
/// Neither (an expression that did not compile) is written as null.
struct BValue {
  model::Type type;
  std::optional<model::Value> constant;
  std::string expr_text;
  std::shared_ptr<const model::Expr> expr;  // set for expressions that passed the checker
  SourceLoc loc;

  bool is_expr() const { return !constant.has_value(); }

  static BValue Constant(const model::Value& v) {
    BValue b;
    b.type = v.type;
    b.constant = v;
    return b;
  }
  static BValue Expression(const model::Type& type, std::string text) {
    BValue b;
    b.type = type;
    b.expr_text = std::move(text);
    return b;
  }
};

using Config = std::map<std::string, BValue>;

/// depth_reached fires this close (m) to its depth unless the monitor gives a `tolerance`.
inline constexpr double kDepthTolerance = 2e-3;
/// reached fires within this distance (m) of the goal unless the monitor gives a `tolerance`.
inline constexpr double kReachedTolerance = 1e-4;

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
  double threshold = 0;  // N or N*m, as written (a magnitude: the runner compares |value|)
  std::optional<double> tolerance;  // m: kReached, and the slack of kDepthReached
  double depth = 0;                 // m
  double seconds = 0;               // s
  std::optional<model::Vec3> axis;  // unit vector in the task frame
  std::string gripper_state;        // "open", "closed", "failed"
  BValue condition;                 // kCondition: a bool expression
  SourceLoc loc;

  /// The tolerance the runner uses: the written one, else the kind's default.
  double Tolerance() const {
    return tolerance.value_or(kind == Kind::kDepthReached ? kDepthTolerance : kReachedTolerance);
  }
};
std::string_view MonitorKindName(Monitor::Kind kind);

/// A transition call or an exit-handler call: `gripper` or `tool`, with plain arguments.
struct CallArg {
  enum class Kind { kString, kNumber, kBool };
  Kind kind = Kind::kString;
  std::string text;  // as written (the string, the number's text, "true")
  double number = 0;
  bool is_number = false;  // kNumber, kept for the runner's checks
  /// A vector or pose given to a call: written as the text of its JSON value (the runner
  /// reads that text back).
  std::optional<model::Value> constant;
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

/// attach or detach a model (spec/bundle.md "Model actions").
struct ModelAction {
  std::string action, model;
};

struct Fsm;

/// An action block (seed 004): an activity (an atomic skill, a dialog, or a nested FSM for
/// kind block), condition observers (monitors) and an exit handler that always runs. tcc
/// writes decision and command states for skills that have them; the runner reads them and
/// says it cannot execute them (bundle_check.cpp).
struct State {
  enum class Kind { kSkill, kDialog, kFinal, kBlock, kDecision, kCommand };
  std::string name;
  Kind kind = Kind::kSkill;
  std::string skill;  // kSkill
  Config config;      // kSkill: the atomic skill's configuration; kCommand: its arguments
  std::vector<Monitor> monitors;
  std::vector<ModelAction> model_actions;
  std::string outcome;  // kFinal
  std::string dialog;   // kDialog: the question
  /// kDialog: the answers offered, each an outcome (empty: continue, repeat, abort), and the
  /// one tcc-run --auto gives (empty: abort).
  std::vector<std::string> choices;
  std::string dialog_default;
  std::string command;                     // kCommand: the controller command
  std::string condition, then, otherwise;  // kDecision: a bool expression and the two targets
  std::vector<Call> exit_calls;
  std::vector<Condition> preconditions, postconditions;
  std::shared_ptr<Fsm> fsm;  // kBlock
  /// A transfer (spec/motion.md): a move lib/motion plans. `via` is its planned path, the tool
  /// poses (cell frame) it passes through, in order, before its goal; empty for a straight move.
  bool transfer = false;
  std::vector<model::Pose> via;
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
  bool output = false;  // written by its skill while the program runs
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

struct Agent {
  std::string name;
  std::string kind;  // robot, human
  std::vector<std::string> can;
  SourceLoc loc;
};

/// A controller command's signature, as the controller profile declares it.
struct CommandArg {
  std::string name, type;
  int length = 1;
  bool out = false;
};
struct Command {
  std::string name, returns;
  std::vector<CommandArg> args;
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

/// The plan's schedule: each task's start and end windows (s) from the STN.
struct ScheduleStep {
  std::string task, agent;
  double start_lo = 0, start_hi = 0, end_lo = 0, end_hi = 0;
};
struct Schedule {
  double makespan = 0;
  std::vector<ScheduleStep> steps;
};

struct Robot {
  /// Where the tool starts: above the cell origin, pointing down.
  model::Pose home = model::Pose::FromRpy(model::Vec3(0.3, 0, 0.4), std::numbers::pi, 0, 0);
  model::Pose tool_frame;
  double max_speed = 0.25, max_acceleration = 1.2, max_force = 150;
};

struct Bundle {
  int version = 1;
  std::string name;
  std::string source_hash;
  std::string controller_profile;
  std::vector<std::string> implements;  // empty: the controller lists nothing (all allowed)
  std::vector<Command> commands;
  std::vector<Part> parts;
  std::vector<Tool> tools;
  std::vector<Agent> agents;
  std::vector<Param> flow;
  Workflow workflow;
  std::vector<Task> tasks;
  std::optional<Schedule> schedule;
  Robot robot;
  SourceLoc loc;

  const Part* FindPart(std::string_view name) const;
  const Task* FindTask(std::string_view name) const;
  const Tool* FindTool(std::string_view name) const;
  const Param* FindFlow(std::string_view name) const;
};

}  // namespace tcc::bundle
