// STN consistency, earliest and latest schedules, and the inconsistency report.
#include "tcc/plan/stn_solver.h"

#include "tcc/support/strings.h"

namespace tcc::plan {

StnSchedule SolveSchedule(const DistanceGraph& graph) {
  StnSchedule out;
  int n = graph.event_count();
  if (n == 0) {
    out.consistent = true;
    return out;
  }
  ShortestPaths from_origin = BellmanFord(graph, 0, SearchDirection::kForward);
  if (from_origin.cycle) {
    out.cycle = std::move(*from_origin.cycle);
    return out;
  }
  ShortestPaths to_origin = BellmanFord(graph, 0, SearchDirection::kReverse);
  if (to_origin.cycle) {
    out.cycle = std::move(*to_origin.cycle);
    return out;
  }
  // A cycle through an event that either pass reached would have been found by that pass, so
  // any other cycle lies among the events that neither reached.
  std::vector<char> unreached(n, 0);
  bool any = false;
  for (int v = 0; v < n; ++v) {
    if (from_origin.distance[v] == kInfinity && to_origin.distance[v] == kInfinity) {
      unreached[v] = 1;
      any = true;
    }
  }
  if (any) {
    if (std::optional<NegativeCycle> cycle = FindNegativeCycle(graph, unreached)) {
      out.cycle = std::move(*cycle);
      return out;
    }
  }
  out.consistent = true;
  out.latest = std::move(from_origin.distance);
  out.earliest.resize(n);
  for (int v = 0; v < n; ++v) {
    Ticks d = to_origin.distance[v];
    out.earliest[v] = d == kInfinity ? -kInfinity : -d;
  }
  return out;
}

std::optional<StnSolveResult> SolveStn(const model::Stn& stn, const StnSolveOptions& options,
                                       DiagnosticEngine& diags) {
  std::optional<std::vector<TickConstraint>> constraints = ConvertStn(stn, diags);
  if (!constraints) return std::nullopt;
  StnSolveResult out;
  out.constraints = std::move(*constraints);
  out.graph = DistanceGraph(static_cast<int>(stn.events.size()), out.constraints);
  out.schedule = SolveSchedule(out.graph);
  if (!out.schedule.consistent && options.report_inconsistency) {
    ReportNegativeCycle(stn, out.schedule.cycle, diags);
  }
  return out;
}

std::string DescribeBound(const model::Stn& stn, const DistanceEdge& edge) {
  const model::StnConstraint& c = stn.constraints[edge.constraint];
  std::string difference = "t(" + stn.events[c.to].name + ") - t(" + stn.events[c.from].name + ")";
  Ticks bound = edge.upper ? edge.weight : -edge.weight;
  std::string text =
      difference + (edge.upper ? " <= " : " >= ") + FormatDouble(TicksToSeconds(bound)) + " s";
  return c.origin.empty() ? text : c.origin + ": " + text;
}

model::StnSolution StnSolutionOf(const model::Stn& stn, const StnSchedule& schedule) {
  model::StnSolution out;
  out.consistent = schedule.consistent;
  for (Ticks t : schedule.earliest) out.earliest.push_back(TicksToSeconds(t));
  for (Ticks t : schedule.latest) out.latest.push_back(TicksToSeconds(t));
  for (const DistanceEdge& e : schedule.cycle.edges) {
    out.cycle.edges.push_back(
        {e.from, e.to, TicksToSeconds(e.weight), e.constraint, DescribeBound(stn, e)});
  }
  out.cycle.weight = TicksToSeconds(schedule.cycle.weight);
  return out;
}

namespace {

constexpr size_t kMaxCycleNotes = 100;
constexpr size_t kMaxCycleNamesInMessage = 12;

const SourceLoc& BoundLoc(const model::StnConstraint& c, bool upper) {
  const SourceLoc& loc = upper ? c.max_loc : c.min_loc;
  return loc.valid() ? loc : c.loc;
}

}  // namespace

void ReportNegativeCycle(const model::Stn& stn, const NegativeCycle& cycle,
                         DiagnosticEngine& diags) {
  if (cycle.edges.empty()) return;
  std::vector<std::string> names;
  for (int v : cycle.Events()) {
    if (names.size() == kMaxCycleNamesInMessage) {
      names.push_back("...");
      break;
    }
    names.push_back(stn.events[v].name);
  }
  names.push_back(stn.events[cycle.edges.front().from].name);
  const DistanceEdge& first = cycle.edges.front();
  size_t count = cycle.edges.size();
  Diagnostic& d = diags.Report(
      DiagCode::kStnInconsistent, BoundLoc(stn.constraints[first.constraint], first.upper),
      "the temporal constraints are inconsistent: " + std::to_string(count) +
          (count == 1 ? " bound" : " bounds") + " around the cycle " + Join(names, " -> ") +
          " sum to " + FormatDouble(TicksToSeconds(cycle.weight)) + " s, below zero");
  for (size_t i = 0; i < count; ++i) {
    if (i == kMaxCycleNotes) {
      d.notes.push_back({SourceLoc{}, "and " + std::to_string(count - i) + " more bounds"});
      break;
    }
    const DistanceEdge& e = cycle.edges[i];
    d.notes.push_back({BoundLoc(stn.constraints[e.constraint], e.upper), DescribeBound(stn, e)});
  }
}

}  // namespace tcc::plan
