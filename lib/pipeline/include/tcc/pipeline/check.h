// `tcc check`: every check `tcc compile` runs, short of writing the outputs (CheckProject is
// the front of RunCompile, so a project that checks clean compiles without errors).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tcc/load/project_loader.h"
#include "tcc/model/project.h"
#include "tcc/model/resolved.h"
#include "tcc/model/schedule.h"
#include "tcc/motion/transfers.h"
#include "tcc/pipeline/plan.h"
#include "tcc/pipeline/resolve.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::pipeline {

/// The stage after which CheckProject (and so RunCompile) ends (`tcc compile --stop-after`),
/// in pipeline order; kNone runs every stage.
enum class StopAfter { kNone, kLoad, kCheck, kResolve };

struct CheckOptions {
  load::LoadOptions load;
  /// Report the assembly checks (geometry, directions, precedence: spec/geometry.md) and plan
  /// the schedule. Off (`tcc check --no-assembly`), the geometry is still analysed for
  /// resolution, but its findings are not reported and no plan is made.
  bool report_assembly = true;
  AssemblyOptions assembly;  // its `load` is not used
  /// The controller profile (empty: the cell's).
  std::string profile;
  /// The world file templated parts are anchored to; empty: the workflow's `world:`.
  std::string world;
  StopAfter stop_after = StopAfter::kNone;
  /// Plan every transfer (spec/motion.md); off (`--no-transfers`), transfers stay straight
  /// lines and nothing checks them.
  bool plan_transfers = true;
  motion::PlannerOptions planner;
};

/// One checked workflow: what RunCompile writes its outputs from.
struct CheckedProject {
  std::string path;
  /// The project (anchored when it has templates and a world), its assembly analysis and
  /// task contexts; analyzed.analysis.project is empty when the file did not load.
  AnalyzedProject analyzed;
  std::optional<model::Schedule> schedule;        // the plan's, when it could be made
  std::optional<model::ResolvedProgram> program;  // set when resolution ran
  std::vector<motion::Transfer> transfers;        // planned into `program`, in run order
  std::vector<std::string> order;                 // the instances in the order they run
  bool stopped = false;                           // ended at options.stop_after
  size_t errors = 0, warnings = 0;                // reported while checking this file
  bool fatal = false;                             // a fatal diagnostic was reported for it

  const model::Project* project() const {
    return analyzed.analysis.project ? &*analyzed.analysis.project : nullptr;
  }
  bool clean() const { return errors == 0 && !fatal; }
};

/// Load, program checks, anchoring, assembly analysis, plan and resolution of \p path: every
/// stage `tcc compile` runs before it writes. A stage runs only when the stages it builds on
/// found nothing, so an error is reported once, not again as its consequences.
CheckedProject CheckProject(const std::string& path, const CheckOptions& options,
                            SourceManager& sources, DiagnosticEngine& diags);

/// Checks every file in \p paths; all diagnostics go to \p diags.
std::vector<CheckedProject> RunCheck(const std::vector<std::string>& paths,
                                     const CheckOptions& options, SourceManager& sources,
                                     DiagnosticEngine& diags);

/// The line `tcc check` prints for a clean file (spec/cli.md "tcc check"):
/// `PATH: ok: 2 parts, 1 task, 1 feasible sequence, 0 warnings`.
std::string CheckSummary(const CheckedProject& checked);

}  // namespace tcc::pipeline
