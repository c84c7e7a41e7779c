#include "tcc/pipeline/plan.h"

#include <chrono>

#include "tcc/infer/assembly_graphs.h"

namespace tcc::pipeline {

AssemblyAnalysis AnalyzeAssemblyFile(const std::string& path, const AssemblyOptions& options,
                                     SourceManager& sources, DiagnosticEngine& diags) {
  AssemblyAnalysis a;
  auto start = std::chrono::steady_clock::now();
  size_t errors_before = diags.error_count();
  a.project = load::LoadProject(path, options.load, sources, diags);
  a.timings.push_back(
      {"load", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
  // The analysis builds on a project that loaded cleanly; with errors there is nothing to show.
  if (a.project && (diags.error_count() > errors_before || diags.has_fatal())) a.project.reset();
  if (!a.project) return a;
  AnalyzeLoadedAssembly(a, options, diags);
  return a;
}

void AnalyzeLoadedAssembly(AssemblyAnalysis& a, const AssemblyOptions& options,
                           DiagnosticEngine& diags) {
  const model::Project& project = *a.project;
  a.inference = infer::InferTaskGeometry(project, options.inference, diags);
  a.facts = geometry::AnalyzeAssembly(project, a.inference.motions, options.geometry, diags);
  infer::ApplyDirections(project, a.facts, a.inference);
  a.liaison = infer::BuildLiaisonGraph(project, a.facts);
  a.precedence = infer::BuildPrecedenceGraph(project, a.inference.motions, a.facts, diags);
}

std::string RenderGraph(const AssemblyAnalysis& a, GraphKind kind, OutputFormat format) {
  if (!a.project) return "";
  if (kind == GraphKind::kLiaison) return emit::LiaisonOutput(*a.project, a.liaison, format);
  return emit::PrecedenceOutput(*a.project, a.precedence, a.inference.tasks, format);
}

std::string RenderSequenceCount(const AssemblyAnalysis& a, OutputFormat format) {
  if (!a.project) return "";
  std::optional<std::string> count = infer::CountSequences(a.precedence);
  std::string why;
  if (!count) {
    why = !a.precedence.acyclic()
              ? "the precedence graph has a cycle"
              : "more than " + std::to_string(infer::kMaxCountedTasks) + " tasks";
  }
  return emit::SequenceCountOutput(a.precedence.tasks.size(), count.value_or(""), why, format);
}

std::string RenderTaskGeometry(const AssemblyAnalysis& a, OutputFormat format) {
  if (!a.project) return "";
  return emit::TaskGeometryOutput(*a.project, a.inference.tasks, format);
}

}  // namespace tcc::pipeline
