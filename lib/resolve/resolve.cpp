// The entry points of resolution: the checks of the program, and ResolveProgram, which runs
// the parts resolver.h lists in order (spec/workflows.md "Resolution").
#include "tcc/resolve/resolve.h"

#include "tcc/resolve/robot_limits.h"
#include "tcc/support/strings.h"

#include "check_internal.h"
#include "resolver.h"

namespace tcc::resolve {

std::string SelectedProfile(const model::Project& project, const ResolveOptions& options) {
  if (!options.profile.empty()) return options.profile;
  if (!project.cell.controller.empty()) return project.cell.controller;
  return "sim";
}

bool CheckProgram(const model::Project& project, const ResolveOptions& options,
                  DiagnosticEngine& diags) {
  bool ok = CheckAtomicSkills(project, diags);
  for (const model::Skill& s : project.skills) ok &= CheckSkill(s, project, diags);
  if (project.workflow) ok &= CheckWorkflow(*project.workflow, project, diags);
  for (const model::Workflow& w : project.workflows) ok &= CheckWorkflow(w, project, diags);
  ok &= CheckSubworkflowCycles(project, diags);
  ok &= CheckSkillCallCycles(project, diags);
  ok &= CheckRobotModels(project, diags);
  std::string profile = SelectedProfile(project, options);
  if (!project.FindProfile(profile)) {
    std::vector<std::string> names;
    for (const auto& p : project.profiles) names.push_back(p.name);
    std::string guess = ClosestMatch(profile, names);
    Diagnostic& d = diags.Report(DiagCode::kUnknownProfile, project.cell.controller_loc,
                                 "unknown controller profile " + Quote(profile) +
                                     " (profiles: " + Join(names, ", ") + ")" +
                                     (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
    if (!guess.empty()) d.fix = FixHint{project.cell.controller_loc, guess};
    ok = false;
  }
  for (const model::Task& t : project.tasks) {
    if (!t.skill.empty() && !project.FindSkill(t.skill)) {
      std::vector<std::string> names;
      for (const auto& s : project.skills) names.push_back(s.name);
      std::string guess = ClosestMatch(t.skill, names);
      Diagnostic& d =
          diags.Report(DiagCode::kUnknownSkill, t.skill_loc,
                       "task " + Quote(t.name) + " names unknown skill " + Quote(t.skill) +
                           (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
      if (!guess.empty()) d.fix = FixHint{t.skill_loc, guess};
      ok = false;
    }
  }
  return ok;
}

model::ResolvedProgram ResolveProgram(const model::Project& project,
                                      const std::map<std::string, model::TaskContext>& contexts,
                                      const ResolveOptions& options, DiagnosticEngine& diags) {
  resolver::ResolverState s(project, contexts, options, diags);
  if (project.workflow) {
    // Pending instances keep pointers to their frame until ResolveInstance below, so every
    // frame, the main one included, is owned by the resolver rather than by a local.
    const resolver::Frame& main =
        resolver::NewFrame(s, resolver::Frame{&*project.workflow, "", "", nullptr, nullptr});
    resolver::DeclareFlow(s, main);
    resolver::Expand(s, main);
    s.flat.present = true;
    s.flat.initial = resolver::EntryOf(s, main);
    resolver::Flatten(s, main);
  } else {
    for (const model::Task& t : project.tasks)
      resolver::Instantiate(s, nullptr, nullptr, &t, t.name);
  }
  // Writers make flow parameters run-time values; resolve readers afterwards.
  for (resolver::Pending& p : s.pending) resolver::ResolveInstance(s, p);
  model::ResolvedProgram out;
  out.workflow = std::move(s.flat);
  // With every parameter known, the state machines' values can be checked and folded; after an
  // error they would only repeat it (a missing torque makes its monitor non-constant too).
  bool resolve_fsms = !diags.has_errors();
  for (resolver::Pending& p : s.pending) {
    if (const model::Skill* skill = resolve_fsms ? project.FindSkill(p.instance.skill) : nullptr) {
      p.instance.fsm = resolver::ResolveTaskFsm(project, *skill, p.instance, diags);
    }
    out.instances.push_back(std::move(p.instance));
  }
  // The robots' reach and limits, against the folded values (robot_limits.cpp).
  if (resolve_fsms && !diags.has_errors()) CheckRobotLimits(project, out, diags);
  for (auto& [path, f] : s.flow) {
    model::ResolvedFlowParam r;
    r.path = path;
    r.type = f.type;
    r.unit = f.unit;
    r.value = f.value;
    r.runtime = f.runtime;
    r.readers = f.readers;
    r.writers = f.writers;
    out.flow.push_back(std::move(r));
  }
  return out;
}

}  // namespace tcc::resolve
