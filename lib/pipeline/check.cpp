// CheckProject: the stages `tcc check` and `tcc compile` share, in pipeline order.
#include "tcc/pipeline/check.h"

#include <algorithm>
#include <set>

#include "tcc/infer/assembly_graphs.h"
#include "tcc/pipeline/anchor.h"
#include "tcc/pipeline/transfers.h"
#include "tcc/plan/anchor.h"
#include "tcc/resolve/resolve.h"

namespace tcc::pipeline {

namespace {

std::string Count(size_t n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

// The instances in the order they run: with a workflow, the program's order; else the plan's
// (its schedule), then the instances the plan does not schedule.
std::vector<std::string> RunOrder(const model::ResolvedProgram& program,
                                  const std::optional<model::Schedule>& schedule) {
  std::vector<std::string> order;
  if (!program.workflow.present && schedule) {
    for (const model::ScheduledTask& t : schedule->tasks) {
      for (const model::TaskInstance& i : program.instances) {
        if (i.task == t.name) {
          order.push_back(i.path);
          break;
        }
      }
    }
  }
  for (const model::TaskInstance& i : program.instances) {
    if (std::find(order.begin(), order.end(), i.path) == order.end()) order.push_back(i.path);
  }
  return order;
}

// The instances a human agent does (the schedule's assignment, else the task's `agent:`).
std::set<std::string> ByHuman(const model::Project& project, const model::ResolvedProgram& program,
                              const std::optional<model::Schedule>& schedule) {
  auto human = [&](const std::string& agent) {
    for (const model::Agent& a : project.cell.agents) {
      if (a.name == agent) return a.kind == model::Agent::Kind::kHuman;
    }
    return false;
  };
  std::set<std::string> out;
  for (const model::TaskInstance& i : program.instances) {
    if (i.task.empty()) continue;
    std::string agent = project.tasks[project.FindTask(i.task)].agent;
    if (schedule) {
      for (const model::ScheduledTask& t : schedule->tasks) {
        if (t.name == i.task) agent = t.agent;
      }
    }
    if (human(agent)) out.insert(i.path);
  }
  return out;
}

// The transfers (spec/motion.md), planned in the cell as it is at each step. When the plan's
// order has an impossible transfer and another order has none, that order is taken (a note
// says so) and the schedule made again for it.
void PlanProjectTransfers(CheckedProject& c, const CheckOptions& options, DiagnosticEngine& diags) {
  const model::Project& project = *c.analyzed.analysis.project;
  motion::TransferOptions to;
  to.planner = options.planner;
  to.by_human = ByHuman(project, *c.program, c.schedule);
  DiagnosticEngine first;
  model::ResolvedProgram planned = *c.program;
  std::vector<motion::Transfer> transfers =
      motion::PlanTransfers(project, planned, c.order, to, first);
  // Another order only when there is one.
  std::optional<std::string> orders = infer::CountSequences(c.analyzed.analysis.precedence);
  if (first.has_errors() && c.schedule && !c.program->workflow.present && orders != "1") {
    plan::PlanOptions po =
        WithFeasibleTransfers(c.analyzed.analysis, *c.program, plan::PlanOptions{}, diags);
    DiagnosticEngine quiet;  // the first plan reported its findings
    std::optional<model::Schedule> s =
        po.order.empty() ? std::nullopt : PlanSchedule(c.analyzed.analysis, po, quiet);
    if (s) {
      c.schedule = std::move(s);
      c.order = RunOrder(*c.program, c.schedule);
      to.by_human = ByHuman(project, *c.program, c.schedule);
      planned = *c.program;
      first = DiagnosticEngine();
      transfers = motion::PlanTransfers(project, planned, c.order, to, first);
    }
  }
  ReplayDiagnostics(first, diags);
  *c.program = std::move(planned);
  c.transfers = std::move(transfers);
}

}  // namespace

CheckedProject CheckProject(const std::string& path, const CheckOptions& options,
                            SourceManager& sources, DiagnosticEngine& diags) {
  CheckedProject c;
  c.path = path;
  size_t errors_before = diags.error_count(), warnings_before = diags.warning_count();
  bool fatal_before = diags.has_fatal();
  auto errors = [&] { return diags.error_count() - errors_before; };
  auto finish = [&] {
    c.errors = errors();
    c.warnings = diags.warning_count() - warnings_before;
    c.fatal = diags.has_fatal() && !fatal_before;
    return std::move(c);
  };
  std::optional<model::Project> project = load::LoadProject(path, options.load, sources, diags);
  // Every later stage needs a cleanly loaded project; it would only repeat the load's errors.
  if (!project || errors() || (diags.has_fatal() && !fatal_before)) return finish();
  if (options.stop_after == StopAfter::kLoad) {
    c.analyzed.analysis.project = std::move(project);
    c.stopped = true;
    return finish();
  }
  resolve::ResolveOptions ro;
  ro.profile = options.profile;
  bool program_ok = resolve::CheckProgram(*project, ro, diags);
  if (options.stop_after == StopAfter::kCheck) {
    c.analyzed.analysis.project = std::move(project);
    c.stopped = true;
    return finish();
  }
  // Anchoring (spec/anchor.md): templated parts start where the world file perceived them.
  // Without it their parts would be analysed where they were not seen.
  if (!project->templates.empty() && (!options.world.empty() || !project->world.empty())) {
    size_t before = diags.error_count();
    std::optional<AnchoredProject> anchored =
        AnchorProject(*project, options.world, sources, diags);
    if (!anchored || diags.error_count() != before) {
      c.analyzed.analysis.project = std::move(project);
      return finish();
    }
    project = plan::ApplyAnchoring(*project, anchored->world, anchored->anchoring);
  }
  // Program errors stop resolution, not the assembly checks: they are independent findings.
  if (!program_ok && !options.report_assembly) {
    c.analyzed.analysis.project = std::move(project);
    return finish();
  }
  size_t errors_before_analysis = diags.error_count();
  {
    // Without the assembly checks, resolution still needs the geometry, but its findings are
    // not reported.
    DiagnosticEngine quiet;
    c.analyzed.analysis.project = std::move(project);
    AnalyzeLoadedAssembly(c.analyzed.analysis, options.assembly,
                          options.report_assembly ? diags : quiet);
    c.analyzed.contexts = BuildTaskContexts(c.analyzed.analysis, sources, diags);
  }
  // The plan (spec/plan.md): the workflow's order against the precedence graph, the agents,
  // the schedule's names and every task's time window.
  if (options.report_assembly && !errors())
    c.schedule = PlanSchedule(c.analyzed.analysis, plan::PlanOptions{}, diags);
  // Resolving after an assembly error would only repeat it (a task without a direction).
  if (program_ok && diags.error_count() == errors_before_analysis) {
    c.program = resolve::ResolveProgram(*c.analyzed.analysis.project,
                                        c.analyzed.contexts.ForResolve(), ro, diags);
    c.stopped = options.stop_after == StopAfter::kResolve;
    c.order = RunOrder(*c.program, c.schedule);
    if (!c.stopped && options.plan_transfers && options.report_assembly && !errors())
      PlanProjectTransfers(c, options, diags);
  }
  return finish();
}

std::vector<CheckedProject> RunCheck(const std::vector<std::string>& paths,
                                     const CheckOptions& options, SourceManager& sources,
                                     DiagnosticEngine& diags) {
  std::vector<CheckedProject> out;
  for (const std::string& path : paths) out.push_back(CheckProject(path, options, sources, diags));
  return out;
}

std::string CheckSummary(const CheckedProject& c) {
  const model::Project* p = c.project();
  std::string s = c.path + ": ok";
  if (p) {
    s += ": " + Count(p->parts.size(), "part") + ", " + Count(p->tasks.size(), "task");
    // The number of task orders the precedence graph allows (`tcc plan --sequences count`),
    // when the assembly was checked and planned.
    if (!p->tasks.empty() && c.schedule) {
      std::optional<std::string> count = infer::CountSequences(c.analyzed.analysis.precedence);
      if (count)
        s += ", " + *count + " feasible sequence" + (*count == "1" ? "" : "s");
      else
        s += ", feasible sequences not counted (more than " +
             std::to_string(infer::kMaxCountedTasks) + " tasks)";
    }
  }
  return s + ", " + Count(c.warnings, "warning");
}

}  // namespace tcc::pipeline
