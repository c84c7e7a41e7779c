// Sequences and schedules of assembly tasks: the `schedule:` section of a workflow (release
// times, deadlines, synchronisation, tools) and the plan tcc derives (spec/plan.md).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "tcc/support/source_loc.h"

namespace tcc::model {

/// `release: {task: 10 s}` (the task starts no earlier) or `deadline: {task: 2 min}` (the task
/// ends no later), in seconds from the plan's start.
struct TaskTimeBound {
  std::string task;
  SourceLoc task_loc;  // the key
  double seconds = 0;
  SourceLoc loc;  // the value
  int task_index = -1;
};

/// One end of a synchronisation constraint: `task.start`, `task.end` or `origin`.
struct ScheduleEventRef {
  std::string task;  // empty: the origin
  bool end = false;
  SourceLoc loc;
  int task_index = -1;
};

/// `{from: a.end, to: b.start, min: 0 s, max: 5 s}`: min <= t(to) - t(from) <= max.
struct SyncConstraint {
  ScheduleEventRef from, to;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  SourceLoc loc, min_loc, max_loc;
};

/// `tools: {task: tool}`: the tool (gripper) a task needs, for the tool_changes cost.
struct TaskTool {
  std::string task;
  SourceLoc task_loc;
  std::string tool;
  SourceLoc loc;
  int task_index = -1;
};

/// The `schedule:` section (spec/format.md "schedule").
struct ScheduleSpec {
  SourceLoc loc;  // invalid: the workflow has no schedule section
  std::vector<TaskTimeBound> releases;
  std::vector<TaskTimeBound> deadlines;
  double horizon = std::numeric_limits<double>::infinity();  // every task ends by this
  SourceLoc horizon_loc;
  std::vector<SyncConstraint> sync;
  std::vector<TaskTool> tools;
};

/// An order of the assembly tasks and what it costs.
struct Sequence {
  std::vector<int> order;  // task indices
  std::string cost;        // "none", "tool_changes", "travel" or "makespan"
  double value = 0;        // the cost of `order` (0 for "none")
  /// How it was found: "topological" (the default order), "dp" (exact dynamic programming),
  /// "branch_and_bound" (exact), "heuristic".
  std::string method;
  bool exact = true;  // `order` is optimal for `cost` (always true for "none")
};

/// One task in a schedule. Times in seconds from the plan's start; latest_* are +infinity
/// when nothing bounds them.
struct ScheduledTask {
  int task = -1;
  std::string name;
  std::string type;   // task type name
  std::string agent;  // the agent that does it
  double duration_min = 0, duration_max = 0;
  double earliest_start = 0, latest_start = 0;
  double earliest_end = 0, latest_end = 0;
};

struct ScheduleAgent {
  std::string name;
  std::string kind;  // "robot" or "human"
};

/// A plan with agents: who does what, and the window of each start and end.
struct Schedule {
  Sequence sequence;                  // the dispatch order
  std::vector<ScheduleAgent> agents;  // in cell order
  std::vector<ScheduledTask> tasks;   // in sequence order
  /// With every duration at its minimum / maximum, the earliest end of the last task.
  double makespan_min = 0, makespan_max = 0;
  double horizon = 0;  // the bound on every task's end used for the latest times
  /// "branch_and_bound" (exact: the least makespan_max over capable agents) or "greedy".
  std::string allocation;
  bool allocation_exact = true;
};

/// An execution event replayed on a plan (`tcc plan --dispatch`, spec/plan.md "Dispatch").
struct DispatchEvent {
  std::string kind;  // "done" or "takeover"
  std::string task, agent;
  SourceLoc loc, task_loc, agent_loc, time_loc;
  double time = 0;  // seconds; NaN when the file gives no number
};

/// One replayed execution event and the windows after it (`tcc plan --dispatch`).
struct DispatchStep {
  std::string event;  // "done" or "takeover"
  std::string task, agent;
  double time = 0;
  bool accepted = true;              // false: refused, nothing changed
  std::vector<ScheduledTask> tasks;  // in sequence order
};

}  // namespace tcc::model
