// The plan of an assembly (spec/plan.md): what lib/plan makes of the precedence graph, the
// cell's agents and the `schedule:` section, for `tcc plan`, `tcc compile` and dispatch.
#pragma once

#include <array>
#include <vector>

#include "tcc/model/schedule.h"
#include "tcc/model/stn.h"

namespace tcc::model {

struct Plan {
  Sequence sequence;
  /// The agents, when the plan has them (a schedule, or the makespan cost, which orders the
  /// tasks by their allocation).
  std::vector<ScheduleAgent> agents;  // the cell's agents (or one implicit robot)
  std::vector<int> agent_of;          // per task
  /// Per task and agent (task * agents.size() + agent): 1 when the agent can do the task.
  std::vector<char> allowed;
  /// With a schedule: the STN of the order and agents, with the horizon on every end.
  Stn stn;
  /// The same without the default horizon (only a `schedule.horizon`): execution may run
  /// later than the worst case planned, as long as no written constraint is broken.
  Stn dispatch_stn;
  std::vector<int> duration_constraint;  // per task: its duration constraint in stn
  /// The agent-order constraints of stn: {constraint, earlier task, later task}.
  std::vector<std::array<int, 3>> agent_order;
  Schedule schedule;
};

}  // namespace tcc::model
