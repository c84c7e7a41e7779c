// The transfer stage (spec/motion.md): walks the resolved program in the order it runs,
// keeps track of where every part is and what the gripper holds, and plans every state marked
// `transfer` in the cell as it is at that step. The planned path goes into the state (its
// `via` poses), where the bundle, the URScript program and the pictures find it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tcc/model/bundle.h"
#include "tcc/model/graphs.h"
#include "tcc/model/project.h"
#include "tcc/model/resolved.h"
#include "tcc/motion/planner.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::motion {

struct TransferOptions {
  PlannerOptions planner;
  /// Where the tool is before the first task (the bundle's robot home).
  model::Pose home = bundle::Robot{}.home;
  /// Instances a human does: the robot does not move, their parts end assembled.
  std::set<std::string> by_human;
};

/// One planned (or unplanned) transfer.
struct Transfer {
  std::string task;      // the instance path
  std::string state;     // the state that makes the move
  std::string part;      // the part carried, empty for an empty gripper
  int step = 0;          // the task's place in the order, from 1
  bool planned = false;  // false: an end is known only at run time (TCC1072)
  /// What was planned (planned transfers): the body, the cell at that step, the ends. Its
  /// meshes are the project's and DefaultToolVolumes().
  TransferProblem problem;
  TransferPath path;
};

/// Plans the transfers of \p program's instances, run in \p order (instance paths), and
/// writes each path into its state. Errors: TCC1070 (no path), TCC1071 (an end is blocked);
/// warning TCC1072 (not planned). Returns every transfer in the order they run.
std::vector<Transfer> PlanTransfers(const model::Project& project, model::ResolvedProgram& program,
                                    const std::vector<std::string>& order,
                                    const TransferOptions& options, DiagnosticEngine& diags);

/// Which orders of the tasks have feasible transfers (`tcc plan --sequences count`, the
/// choice of order). An instance's transfers depend on the tasks done before it (their parts
/// assembled, the others where they start) and on the one just before (where the tool comes
/// from), so each answer is kept for that triple. Parts a task leaves held are not carried
/// into the next task here (PlanTransfers does carry them).
class OrderFeasibility {
 public:
  OrderFeasibility(const model::Project& project, const model::ResolvedProgram& program,
                   const TransferOptions& options);
  ~OrderFeasibility();
  OrderFeasibility(const OrderFeasibility&) = delete;
  OrderFeasibility& operator=(const OrderFeasibility&) = delete;

  /// Whether task \p next (an index of project.tasks) can run right after task \p last (-1:
  /// first) with the tasks of \p done (bit i: task i) done, every transfer of it planned.
  bool Feasible(uint64_t done, int last, int next);
  /// How many task walks (each planning a task's transfers) were made so far.
  size_t walks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The most task walks a count or a search makes before it gives up (each plans one task's
/// transfers in one cell state).
inline constexpr size_t kMaxOrderWalks = 500;

/// The number of orders of \p precedence's tasks (at most 63) that respect its edges and
/// whose every transfer is feasible; nullopt with the reason in \p why when the graph has a
/// cycle, too many tasks, or the count would need more than \p max_walks task walks.
std::optional<uint64_t> CountFeasibleOrders(const model::PrecedenceGraph& precedence,
                                            OrderFeasibility& feasibility, size_t max_walks,
                                            std::string* why);

/// An order of \p precedence's tasks whose every transfer is feasible: the first one a
/// depth-first search finds that tries the tasks in \p preferred's order first. Empty when
/// there is none or the search needs more than \p max_walks task walks.
std::vector<int> FeasibleOrder(const model::PrecedenceGraph& precedence,
                               OrderFeasibility& feasibility, const std::vector<int>& preferred,
                               size_t max_walks);

}  // namespace tcc::motion
