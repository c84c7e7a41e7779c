// `tcc resolve`: load, check, and resolve every task parameter (spec/resolve.md).
#pragma once

#include <map>
#include <optional>
#include <string>

#include "tcc/load/project_loader.h"
#include "tcc/model/project.h"
#include "tcc/model/resolved.h"
#include "tcc/pipeline/plan.h"
#include "tcc/pipeline/task_context.h"
#include "tcc/resolve/resolve.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::pipeline {

struct ResolveRunOptions {
  load::LoadOptions load;
  resolve::ResolveOptions resolve;
  AssemblyOptions assembly;  // its `load` is not used
};

struct ResolveResult {
  std::optional<model::Project> project;
  model::ResolvedProgram program;
  infer::TaskContexts contexts;
  std::string profile;
  bool resolved = false;  // false when loading or checking failed first
};

/// What resolution needs beyond the project: its assembly analysis (geometry, directions,
/// precedence) and every task's context with the selected skill.
struct AnalyzedProject {
  AssemblyAnalysis analysis;  // owns the project
  infer::TaskContexts contexts;
};

/// Analyses the cleanly loaded \p project (moved in) and builds the task contexts.
AnalyzedProject AnalyzeProject(model::Project project, const AssemblyOptions& options,
                               SourceManager& sources, DiagnosticEngine& diags);

ResolveResult RunResolve(const std::string& path, const ResolveRunOptions& options,
                         SourceManager& sources, DiagnosticEngine& diags);

}  // namespace tcc::pipeline
