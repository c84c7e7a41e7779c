// `tcc infer`: load a workflow, analyse its assembly, build the task contexts (skill selection,
// fuzzy process parameters) and resolve every parameter, for the report of spec/infer.md.
#pragma once

#include <string>

#include "tcc/model/resolved.h"
#include "tcc/pipeline/plan.h"
#include "tcc/pipeline/task_context.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::pipeline {

struct InferOptions {
  AssemblyOptions assembly;
  std::string profile;
};

struct InferResult {
  AssemblyAnalysis analysis;  // `project` empty when the workflow did not load cleanly
  infer::TaskContexts contexts;
  model::ResolvedProgram program;
  bool resolved = false;  // false when the program checks failed
};

InferResult RunInfer(const std::string& path, const InferOptions& options, SourceManager& sources,
                     DiagnosticEngine& diags);

/// The report in text or JSON; with \p explain, the candidates tried and the rules fired.
std::string RenderInfer(const InferResult& result, OutputFormat format, bool explain);

}  // namespace tcc::pipeline
