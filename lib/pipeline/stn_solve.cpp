// `tcc stn solve`: load (lib/load), solve (lib/plan), write (lib/emit).
#include "tcc/emit/stn_writer.h"
#include "tcc/load/stn.h"
#include "tcc/pipeline/stn.h"
#include "tcc/plan/dispatchable.h"
#include "tcc/plan/stn_solver.h"

namespace tcc::pipeline {

StnSolveOutput RunStnSolve(const std::string& path, const StnSolveOptions& options,
                           SourceManager& sources, DiagnosticEngine& diags) {
  StnSolveOutput out;
  std::optional<model::Stn> stn = load::LoadStnFile(path, sources, diags);
  if (!stn) return out;
  std::optional<plan::StnSolveResult> solved = plan::SolveStn(*stn, {}, diags);
  if (!solved) return out;
  out.loaded = true;
  out.consistent = solved->schedule.consistent;
  bool json = options.format == StnOutputFormat::kJson;
  if (!out.consistent || !options.dispatchable) {
    model::StnSolution solution = plan::StnSolutionOf(*stn, solved->schedule);
    // The graph and the schedule in ticks are done with; the writer's text reuses their memory
    // (fresh pages are what a large STN spends most of its time on).
    solved.reset();
    out.text = json ? emit::StnSolutionJson(*stn, solution) : emit::StnSolutionText(*stn, solution);
  } else if (stn->events.size() > options.dispatchable_limit) {
    out.loaded = false;  // nothing to print: the request itself cannot be served
    diags.Report(DiagCode::kStnTooLarge, stn->events.front().loc,
                 "the minimal dispatchable network takes O(n^3) time; this STN has " +
                     std::to_string(stn->events.size()) + " events, more than the limit of " +
                     std::to_string(options.dispatchable_limit) + " (--dispatchable-limit)");
  } else {
    std::optional<plan::DispatchableNetwork> network =
        plan::MinimalDispatchableNetwork(solved->graph);
    // SolveSchedule proved consistency, so Floyd–Warshall cannot fail here.
    if (network) {
      model::DispatchableStn d = plan::DispatchableStnOf(*network);
      out.text = json ? emit::DispatchableJson(*stn, d) : emit::DispatchableText(*stn, d);
    }
  }
  return out;
}

}  // namespace tcc::pipeline
