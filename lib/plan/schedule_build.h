// Internal to lib/plan: the plan of an analysed assembly while it is built (sequence, agents,
// STN), shared by schedule_build.cpp, schedule_stn.cpp and dispatch_replay.cpp.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "tcc/model/plan.h"
#include "tcc/model/project.h"
#include "tcc/plan/allocation.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::plan {

/// The plan (the model::Plan it becomes) and what building it needs.
struct PlanBuild : model::Plan {
  model::ScheduleSpec spec;                    // with task indices resolved
  std::vector<std::vector<int>> predecessors;  // per task (direct precedence edges)
  /// Parallel to predecessors: why the edge exists, and where (for STN messages).
  std::vector<std::vector<std::pair<std::string, SourceLoc>>> predecessor_why;
  plan::AllocationProblem allocation;
  std::vector<SourceLoc> duration_locs;  // per (task, agent): where its bounds come from
};

/// The STN of \p build's order and agents: durations, releases, precedence, one agent's tasks
/// in order, deadlines, sync, and (when finite) the horizon on every end. Fills
/// build.duration_constraint.
model::Stn BuildPlanStn(const model::Project& project, PlanBuild& build, double horizon);

/// Builds build.stn, solves it (reporting a negative cycle) and fills build.schedule.
bool SolveWindows(const model::Project& project, PlanBuild& build, DiagnosticEngine& diags);

/// Duration bounds of task t of \p p when agent a (of \p b's agents) does it.
void AgentDuration(const model::Project& p, const model::Plan& b, int t, int a, double* lo,
                   double* hi);

}  // namespace tcc::plan
