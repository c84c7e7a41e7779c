// `tcc check`: load each workflow and run every check that the landed stages provide.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tcc/load/project_loader.h"
#include "tcc/model/project.h"
#include "tcc/pipeline/plan.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::pipeline {

struct CheckOptions {
  load::LoadOptions load;
  /// Also run the assembly checks (geometry, directions, precedence: spec/geometry.md).
  bool assembly = true;
  AssemblyOptions assembly_options;
};

struct CheckedProject {
  std::string path;
  std::optional<model::Project> project;
};

/// Checks every file in \p paths; all diagnostics go to \p diags.
std::vector<CheckedProject> RunCheck(const std::vector<std::string>& paths,
                                     const CheckOptions& options, SourceManager& sources,
                                     DiagnosticEngine& diags);

}  // namespace tcc::pipeline
