#include "tcc/pipeline/infer.h"

#include "tcc/emit/infer_writer.h"
#include "tcc/resolve/resolve.h"

namespace tcc::pipeline {

InferResult RunInfer(const std::string& path, const InferOptions& options, SourceManager& sources,
                     DiagnosticEngine& diags) {
  InferResult r;
  r.analysis = AnalyzeAssemblyFile(path, options.assembly, sources, diags);
  if (!r.analysis.project) return r;
  r.contexts = BuildTaskContexts(r.analysis, sources, diags);
  resolve::ResolveOptions ro;
  ro.profile = options.profile;
  if (resolve::CheckProgram(*r.analysis.project, ro, diags)) {
    r.program = resolve::ResolveProgram(*r.analysis.project, r.contexts.ForResolve(), ro, diags);
    r.resolved = true;
  }
  return r;
}

std::string RenderInfer(const InferResult& r, OutputFormat format, bool explain) {
  if (!r.analysis.project) return "";
  std::map<std::string, model::TaskContext> contexts = r.contexts.ForResolve();
  std::map<std::string, model::TaskSelection> selections = r.contexts.Selections();
  emit::InferReport report;
  report.project = &*r.analysis.project;
  report.geometry = &r.analysis.inference.tasks;
  report.contexts = &contexts;
  report.selections = &selections;
  report.program = r.resolved ? &r.program : nullptr;
  report.explain = explain;
  return emit::InferOutput(report, format);
}

}  // namespace tcc::pipeline
