// The task contexts of an analysed assembly (spec/skills.md "Task context", spec/infer.md): the
// skill selection and process parameters of lib/infer, on the rule bases lib/load reads.
#pragma once

#include "tcc/infer/task_context.h"
#include "tcc/pipeline/plan.h"
#include "tcc/support/diagnostic_engine.h"
#include "tcc/support/source_manager.h"

namespace tcc::pipeline {

/// The context of every task of \p analysis.project with the skill its selection rules pick
/// (infer::SelectSkills), then the rule bases of the selected candidates read through
/// \p sources and evaluated (infer::InferParameters).
infer::TaskContexts BuildTaskContexts(const AssemblyAnalysis& analysis, SourceManager& sources,
                                      DiagnosticEngine& diags);

}  // namespace tcc::pipeline
