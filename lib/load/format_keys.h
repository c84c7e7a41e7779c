// The keys each mapping of the tcc YAML formats may have, one table per object kind, in the
// order the did-you-mean hints consider them. spec/schema/{workflow,world}.schema.json list
// the same keys; tests/scripts/check_schema_keys.py fails when the two disagree, so change
// both together. Private to lib/load.
#pragma once

#include "tcc/model/task.h"

namespace tcc::load {

// ---- workflow files (spec/format.md) ------------------------------------------------------

// The top-level keys of format v1. Later format additions are optional keys, so files
// written today stay valid.
inline constexpr const char* kTopLevelKeys[] = {
    "tcc",      "name",      "description",   "import",   "parts",  "tasks",
    "cell",     "skills",    "atomic_skills", "profiles", "tables", "model_masters",
    "workflow", "workflows", "selection",     "ontology", "layout", "templates",
    "world",    "schedule",  "robots"};

inline constexpr const char* kPartKeys[] = {"cad",      "mesh", "fixed",    "pose",       "start",
                                            "material", "mass", "features", "placements", "master"};
/// `mesh: {file, unit}` (a plain string is the file).
inline constexpr const char* kMeshKeys[] = {"file", "unit", "scale"};

/// The keys of every task, whatever its type; kTaskRoles adds those of each type.
inline constexpr const char* kTaskKeys[] = {"type",  "after", "direction", "directions",
                                            "agent", "skill", "params",    "description"};

/// The keys naming what a task of one type works on.
struct TaskRoles {
  model::TaskType type;
  const char* moving;  // the part that moves (a feature reference); nullptr: none
  const char* target;  // what it goes into or onto; nullptr: none
  const char* tool;    // the tool a tool change takes (a name); nullptr: none
  const char* moves;   // says which side of a fit moves (spec/format.md); nullptr: none
  bool target_required;
  bool moving_needs_feature;
};
inline constexpr TaskRoles kTaskRoles[] = {
    {model::TaskType::kInsert, "peg", "hole", nullptr, "moves", true, true},
    {model::TaskType::kPlace, "part", "onto", nullptr, nullptr, true, true},
    {model::TaskType::kScrew, "screw", "hole", nullptr, "moves", true, true},
    {model::TaskType::kPress, "part", "onto", nullptr, "moves", true, false},
    {model::TaskType::kPickAndPlace, "part", "onto", nullptr, nullptr, false, false},
    {model::TaskType::kHold, "part", nullptr, nullptr, nullptr, false, false},
    {model::TaskType::kRecognize, "part", nullptr, nullptr, nullptr, false, false},
    {model::TaskType::kToolChange, nullptr, nullptr, "tool", nullptr, false, false},
};

inline constexpr const char* kCellKeys[] = {"controller", "tools", "agents", "table"};
inline constexpr const char* kToolKeys[] = {"kind", "station", "settings"};
inline constexpr const char* kAgentKeys[] = {"kind",  "can",  "durations",
                                             "model", "base", "tool_length"};
/// `table: {height}`: the work surface.
inline constexpr const char* kWorkSurfaceKeys[] = {"height"};
/// A robot model of `robots:` (spec/std/robots.yaml).
inline constexpr const char* kRobotKeys[] = {"description", "source",           "reach", "payload",
                                             "tcp_speed",   "tcp_acceleration", "force"};

/// A pose: {position, rpy | axis+angle | quaternion} (spec/format.md "Poses").
inline constexpr const char* kPoseKeys[] = {"position", "rpy", "axis", "angle", "quaternion"};

// ---- features, in workflow files and ARBench exports (spec/format.md "Features") ----------

inline constexpr const char* kFeatureKeys[] = {
    "label",        "placement",   "featureplacement", "part",      "shapetype", "positioning",
    "type",         "axis",        "radius",           "center",    "position",  "parameterrange",
    "paramerrange", "majorradius", "minorradius",      "semiangle", "focal",     "anglexu",
    "startpoint",   "endpoint",    "infinite",         "frame"};
/// An ARBench placement: {origin, rotation: {axis, angle}}.
inline constexpr const char* kArbenchPoseKeys[] = {"origin", "rotation"};
inline constexpr const char* kArbenchRotationKeys[] = {"axis", "angle"};

// ---- skills, profiles, masters, tables, selection (spec/skills.md) ------------------------

inline constexpr const char* kParamDeclKeys[] = {
    "type",   "unit",   "set",    "default", "min",         "max",   "teach", "hide",
    "hidden", "output", "derive", "display", "description", "model", "frame"};
inline constexpr const char* kDeriveKeys[] = {"table", "key", "column"};
/// A state's `then:`/`else:`/exit written as a mapping rather than a state name.
inline constexpr const char* kTransitionTargetKeys[] = {"to", "calls", "configure"};
inline constexpr const char* kTransitionCallKeys[] = {"call", "args"};
inline constexpr const char* kSkillStateKeys[] = {
    "kind",     "call", "args",     "next",          "exits",          "condition",
    "then",     "else", "outcome",  "model_actions", "display",        "layout",
    "transfer", "exit", "monitors", "preconditions", "postconditions", "default"};
/// A state's pre- or postcondition written as a mapping (a bare string is its condition).
inline constexpr const char* kConditionKeys[] = {"condition", "outcome", "after", "description"};
inline constexpr const char* kModelActionKeys[] = {"action", "model", "target"};
inline constexpr const char* kSkillKeys[] = {"description", "display",     "keywords", "images",
                                             "files",       "initialize",  "params",   "models",
                                             "states",      "transitions", "dialect"};
inline constexpr const char* kSkillModelKeys[] = {"master", "kind", "pose", "end_pose", "hide"};
inline constexpr const char* kSkillTransitionKeys[] = {"from", "to", "on", "calls", "configure"};
inline constexpr const char* kAtomicSkillKeys[] = {"description", "params",  "events",
                                                   "inputs",      "outputs", "monitors"};
inline constexpr const char* kProfileKeys[] = {"description", "implements", "commands"};
inline constexpr const char* kCommandKeys[] = {"display", "returns", "args"};
inline constexpr const char* kCommandArgKeys[] = {"name", "type", "length", "out", "unit"};
inline constexpr const char* kMasterKeys[] = {"file", "image", "frames"};
inline constexpr const char* kTableKeys[] = {"description", "key", "columns", "rows"};
inline constexpr const char* kCandidateKeys[] = {"skill", "when", "why", "infer", "params"};
inline constexpr const char* kInferKeys[] = {"rulebase", "inputs", "outputs"};

// ---- workflows (spec/workflows.md) --------------------------------------------------------

inline constexpr const char* kWorkflowNodeKeys[] = {
    "kind", "task",    "skill", "workflow", "condition", "then",       "else",
    "next", "outcome", "bind",  "models",   "params",    "description"};
inline constexpr const char* kWorkflowKeys[] = {"description", "params", "models", "nodes",
                                                "edges"};
inline constexpr const char* kFlowParamKeys[] = {"type", "unit", "value"};
inline constexpr const char* kFlowModelKeys[] = {"part", "master"};
inline constexpr const char* kEdgeKeys[] = {"from", "to", "when"};

// ---- anchoring: layout, templates, world files (spec/anchor.md) ---------------------------

inline constexpr const char* kRegionKeys[] = {"center", "size", "clearance"};
/// A layout region or template location: {area: ...} or {volume: ...}.
inline constexpr const char* kLocationKeys[] = {"area", "volume"};
inline constexpr const char* kTemplateKeys[] = {"type", "location", "part", "goal", "footprint"};
inline constexpr const char* kWorldKeys[] = {"tcc", "name", "description", "perceived"};
inline constexpr const char* kPerceivedKeys[] = {"type", "pose"};

// ---- schedule (spec/format.md) --------------------------------------------------------------

inline constexpr const char* kScheduleKeys[] = {"release", "deadline", "horizon", "sync", "tools"};
inline constexpr const char* kSyncKeys[] = {"from", "to", "min", "max"};

}  // namespace tcc::load
