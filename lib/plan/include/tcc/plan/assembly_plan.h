// The plan of an analysed assembly (spec/plan.md): the sequence of its tasks, their agents and
// time windows (the plan's STN solved), and execution events replayed on it.
#pragma once

#include <optional>
#include <vector>

#include "tcc/model/geometry.h"
#include "tcc/model/graphs.h"
#include "tcc/model/plan.h"
#include "tcc/model/project.h"
#include "tcc/plan/allocation.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::plan {

enum class SequenceObjective { kNone, kToolChanges, kTravel, kMakespan };

struct PlanOptions {
  /// What the order minimises. kNone: the default order (topological, ties by task
  /// definition order); kMakespan: order and agents together.
  SequenceObjective cost = SequenceObjective::kMakespan;
  AllocationOptions allocation;
  /// Also the agents and windows of every task (the plan's STN solved). Without, only the
  /// sequence (with its agents for kMakespan, whose order comes from the allocation).
  bool schedule = true;
  /// The order to take (task indices, every task once, respecting the precedence graph), as
  /// a workflow's would be: the order whose transfers lib/motion found feasible. Empty: the
  /// plan chooses.
  std::vector<int> order;
};

/// The plan of \p project's tasks under \p precedence (its direct edges), the cell's agents and
/// the `schedule:` section; \p geometry gives the task frames the travel cost measures. When
/// the main workflow runs every task, its order is the sequence (after checking it against
/// the precedence graph: sequence-order-violation names each violated edge and why it
/// exists). The allocation is exact up to allocation.max_exact_tasks tasks; an inconsistent
/// STN is reported (stn-inconsistent, every constraint of the negative cycle with its YAML
/// location). nullopt when the precedence graph has a cycle and after errors.
std::optional<model::Plan> BuildPlan(const model::Project& project,
                                     const model::PrecedenceGraph& precedence,
                                     const std::vector<model::TaskGeometry>& geometry,
                                     const PlanOptions& options, DiagnosticEngine& diags);

/// Replays execution events (`done`, `takeover`) on the dispatch STN of \p built (a plan with
/// a schedule) and gives the windows after each. Events that do not fit the plan
/// (dispatch-bad-event: an unknown task or agent, an agent that cannot do the task, a bad
/// time) are skipped, and events the plan cannot absorb (dispatch-refused) change nothing.
/// nullopt when the plan's STN cannot be executed.
std::optional<std::vector<model::DispatchStep>> ReplayDispatch(
    const model::Project& project, const model::Plan& built,
    const std::vector<model::DispatchEvent>& events, DiagnosticEngine& diags);

}  // namespace tcc::plan
