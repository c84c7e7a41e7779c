// The transfer stage (spec/motion.md): walks the resolved program in the order it runs,
// keeps track of where every part is and what the gripper holds, and plans every state marked
// `transfer` in the cell as it is at that step. The planned path goes into the state (its
// `via` poses), where the bundle, the URScript program and the pictures find it.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "tcc/model/bundle.h"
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
  std::string task;   // the instance path
  std::string state;  // the state that makes the move
  std::string part;   // the part carried, empty for an empty gripper
  int step = 0;       // the task's place in the order, from 1
  bool planned = false;  // false: an end is known only at run time (TCC1072)
  TransferPath path;
};

/// Plans the transfers of \p program's instances, run in \p order (instance paths), and
/// writes each path into its state. Errors: TCC1070 (no path), TCC1071 (an end is blocked);
/// warning TCC1072 (not planned). Returns every transfer in the order they run.
std::vector<Transfer> PlanTransfers(const model::Project& project,
                                    model::ResolvedProgram& program,
                                    const std::vector<std::string>& order,
                                    const TransferOptions& options, DiagnosticEngine& diags);

}  // namespace tcc::motion
