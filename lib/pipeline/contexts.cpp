// Skill selection, then the rule bases it needs loaded, then process parameters.
#include "tcc/load/fuzzy.h"
#include "tcc/pipeline/task_context.h"

namespace tcc::pipeline {

infer::TaskContexts BuildTaskContexts(const AssemblyAnalysis& analysis, SourceManager& sources,
                                      DiagnosticEngine& diags) {
  if (!analysis.project) return {};
  const model::Project& project = *analysis.project;
  infer::TaskContexts contexts = infer::SelectSkills(project, analysis.inference.tasks, diags);
  infer::RuleBases rule_bases;
  for (const model::InferSpec* spec : infer::RuleBasesToLoad(project, contexts))
    rule_bases[spec->rulebase] = load::LoadRuleBase(*spec, sources, diags);
  infer::InferParameters(project, rule_bases, contexts, diags);
  return contexts;
}

}  // namespace tcc::pipeline
