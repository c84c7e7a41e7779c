#include "tcc/pipeline/check.h"

#include "tcc/pipeline/resolve.h"
#include "tcc/resolve/resolve.h"

namespace tcc::pipeline {

std::vector<CheckedProject> RunCheck(const std::vector<std::string>& paths,
                                     const CheckOptions& options, SourceManager& sources,
                                     DiagnosticEngine& diags) {
  std::vector<CheckedProject> out;
  for (const std::string& path : paths) {
    CheckedProject cp;
    cp.path = path;
    size_t errors_before = diags.error_count();
    cp.project = load::LoadProject(path, options.load, sources, diags);
    // The program and assembly checks need a cleanly loaded project; they would only repeat
    // its errors. Resolution runs when there is a program to resolve: a workflow, or tasks
    // that all have (or get) a skill.
    if (cp.project && diags.error_count() == errors_before && !diags.has_fatal()) {
      resolve::ResolveOptions ro;
      bool program_ok = resolve::CheckProgram(*cp.project, ro, diags);
      if (options.assembly || program_ok) {
        size_t errors_before_analysis = diags.error_count();
        // Without the assembly checks, resolution still needs the geometry, but its findings
        // are not reported.
        DiagnosticEngine quiet;
        AnalyzedProject a;
        a.analysis.project = std::move(cp.project);
        AnalyzeLoadedAssembly(a.analysis, options.assembly_options,
                              options.assembly ? diags : quiet);
        a.contexts = BuildTaskContexts(a.analysis, sources, diags);
        cp.project = std::move(a.analysis.project);
        // Resolving after an assembly error would only repeat it (a task without a direction).
        if (program_ok && diags.error_count() == errors_before_analysis) {
          bool all_skills = !cp.project->tasks.empty();
          for (const model::Task& t : cp.project->tasks) {
            auto it = a.contexts.tasks.find(t.name);
            all_skills &= !t.skill.empty() ||
                          (it != a.contexts.tasks.end() && !it->second.context.skill.empty());
          }
          if (cp.project->workflow || all_skills)
            resolve::ResolveProgram(*cp.project, a.contexts.ForResolve(), ro, diags);
        }
      }
    }
    out.push_back(std::move(cp));
  }
  return out;
}

}  // namespace tcc::pipeline
