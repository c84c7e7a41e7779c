// The task contexts (spec/skills.md "Task context", spec/infer.md): what the stages before
// resolution know about each task (its geometric parameters, CAD frames and inferred process
// parameters), and the composed skill the selection rules pick for it.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tcc/model/fuzzy.h"
#include "tcc/model/geometry.h"
#include "tcc/model/inference.h"
#include "tcc/model/project.h"
#include "tcc/model/resolved.h"
#include "tcc/model/selection.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::infer {

struct TaskContextInfo {
  model::TaskContext context;
  model::TaskSelection selection;
  /// The selected candidate, an index into the selection rule of the task's type; -1 when the
  /// task names its skill or no candidate applies.
  int candidate = -1;
};

struct TaskContexts {
  std::map<std::string, TaskContextInfo> tasks;

  /// The plain contexts resolution takes.
  std::map<std::string, model::TaskContext> ForResolve() const;
  /// How each task's skill was selected (for the infer report and the compile report).
  std::map<std::string, model::TaskSelection> Selections() const;
};

/// The context of every task of \p project: its geometry (from \p geometry, lib/infer's
/// InferTaskGeometry), its frames (grasp, placed_grasp, start_frame, target_frame), and, for
/// tasks without a `skill:`, the first selection candidate whose `when` holds. Selection
/// predicates that do not check are reported once. The selected candidates' process
/// parameters and parameter sources are InferParameters' to add.
TaskContexts SelectSkills(const model::Project& project,
                          const std::vector<model::TaskGeometry>& geometry,
                          DiagnosticEngine& diags);

/// The rule bases (`infer:`) of the candidates SelectSkills chose, in task order, each name
/// once: what InferParameters needs loaded.
std::vector<const model::InferSpec*> RuleBasesToLoad(const model::Project& project,
                                                     const TaskContexts& contexts);

/// Rule bases by their name as written (InferSpec::rulebase); nullopt for one that could not
/// be loaded (which was reported then).
using RuleBases = std::map<std::string, std::optional<model::FuzzyEngine>>;

/// Applies each selected candidate: its rule base, evaluated on the task's context, sets the
/// context symbols of its outputs (the inputs and the rules fired go to the selection's
/// trace), then its parameter sources are added. Rule-base variables that do not exist are
/// reported once (fuzzy-unknown-variable); a missing input or an output without a value is
/// inference-undefined, and the skill's defaults apply.
void InferParameters(const model::Project& project, const RuleBases& rule_bases,
                     TaskContexts& contexts, DiagnosticEngine& diags);

}  // namespace tcc::infer
