#include "tcc/pipeline/transfers.h"

#include "tcc/emit/formats.h"
#include "tcc/pipeline/task_context.h"
#include "tcc/resolve/resolve.h"
#include "tcc/support/strings.h"

namespace tcc::pipeline {

void ReplayDiagnostics(const DiagnosticEngine& from, DiagnosticEngine& to) {
  for (const Diagnostic& d : from.Sorted()) {
    Diagnostic& r = to.Report(d.severity, d.code, d.loc, d.message);
    r.notes = d.notes;
    r.fix = d.fix;
  }
}

std::optional<model::ResolvedProgram> ResolveForTransfers(const AssemblyAnalysis& a,
                                                          SourceManager& sources,
                                                          std::string* why_not) {
  DiagnosticEngine quiet;
  resolve::ResolveOptions ro;
  if (!a.project || !resolve::CheckProgram(*a.project, ro, quiet)) {
    *why_not = "the program has errors (tcc check shows them)";
    return std::nullopt;
  }
  infer::TaskContexts contexts = BuildTaskContexts(a, sources, quiet);
  model::ResolvedProgram program =
      resolve::ResolveProgram(*a.project, contexts.ForResolve(), ro, quiet);
  if (quiet.has_errors()) {
    *why_not = "the program does not resolve (tcc check shows why)";
    return std::nullopt;
  }
  return program;
}

std::string RenderSequenceCount(const AssemblyAnalysis& a, bool transfers, SourceManager& sources,
                                DiagnosticEngine& diags, OutputFormat format) {
  if (!a.project) return "";
  if (transfers && a.precedence.acyclic()) {
    std::string why;
    std::optional<model::ResolvedProgram> program = ResolveForTransfers(a, sources, &why);
    if (program) {
      motion::OrderFeasibility feasibility(*a.project, *program, motion::TransferOptions{});
      std::optional<uint64_t> count =
          motion::CountFeasibleOrders(a.precedence, feasibility, motion::kMaxOrderWalks, &why);
      if (count) {
        return emit::SequenceCountOutput(a.precedence.tasks.size(), std::to_string(*count), "",
                                         format);
      }
    }
    diags.Report(Severity::kNote, DiagCode::kTransferNotPlanned, SourceLoc{},
                 "the count does not check transfers: " + why +
                     "; it is the number of orders the precedence graph allows");
  }
  return RenderSequenceCount(a, format);
}

plan::PlanOptions WithFeasibleTransfers(const AssemblyAnalysis& a,
                                        const model::ResolvedProgram& program,
                                        const plan::PlanOptions& options, DiagnosticEngine& diags) {
  if (!a.project || program.workflow.present || !options.order.empty()) return options;
  DiagnosticEngine quiet;
  plan::PlanOptions first = options;
  first.schedule = false;
  std::optional<model::Sequence> planned = PlanSequence(a, first, quiet);
  if (!planned) return options;
  const std::vector<int>& order = planned->order;
  motion::OrderFeasibility feasibility(*a.project, program, motion::TransferOptions{});
  uint64_t done = 0;
  int last = -1, blocked = -1;
  for (int t : order) {
    if (t >= 64) return options;
    if (!feasibility.Feasible(done, last, t)) {
      blocked = t;
      break;
    }
    done |= uint64_t{1} << t;
    last = t;
  }
  if (blocked < 0) return options;
  std::vector<int> better =
      motion::FeasibleOrder(a.precedence, feasibility, order, motion::kMaxOrderWalks);
  if (better.empty()) return options;
  std::vector<std::string> names;
  names.reserve(better.size());
  for (int t : better) names.push_back(a.project->tasks[t].name);
  const model::Task& task = a.project->tasks[blocked];
  diags.Report(Severity::kNote, DiagCode::kTransferImpossible, task.loc,
               "in the order the plan prefers, a transfer of task " + Quote(task.name) +
                   " is impossible; tcc takes the order " + Join(names, ", ") +
                   ", whose transfers are all feasible");
  plan::PlanOptions out = options;
  out.order = better;
  return out;
}

}  // namespace tcc::pipeline
