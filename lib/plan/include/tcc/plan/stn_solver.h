// STN consistency and schedules: Bellman–Ford with subtree disassembly on the distance graph.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "tcc/model/stn.h"
#include "tcc/plan/distance_graph.h"
#include "tcc/plan/stn_time.h"
#include "tcc/support/diagnostic_engine.h"

namespace tcc::plan {

/// A cycle of negative total weight in the distance graph, in the graph's own orientation
/// (edges[i].to == edges[i+1].from), starting at its lowest-numbered event. Its constraints
/// cannot all hold.
struct NegativeCycle {
  std::vector<DistanceEdge> edges;
  Ticks weight = 0;
  /// The events along the cycle, each once, starting with edges[0].from.
  std::vector<int> Events() const;
};

enum class SearchDirection {
  kForward,  // distances d(source, v): paths along the edges
  kReverse,  // distances d(v, source): paths against the edges
};

struct ShortestPaths {
  /// kInfinity where no path exists. Meaningless when a cycle was found.
  std::vector<Ticks> distance;
  std::optional<NegativeCycle> cycle;
};

/// Single-source shortest paths by FIFO Bellman–Ford with Tarjan's subtree disassembly: a
/// label that improves detaches its whole shortest-path subtree, so stale labels are never
/// propagated and a negative cycle is found the moment it closes in the tree. Worst case
/// O(n m), usually near linear on plan-shaped networks.
ShortestPaths BellmanFord(const DistanceGraph& graph, int source, SearchDirection direction);

/// A negative cycle among the events with within[v] != 0 (all events if \p within is empty),
/// found from a virtual source joined to every such event; nullopt if there is none.
std::optional<NegativeCycle> FindNegativeCycle(const DistanceGraph& graph,
                                               std::span<const char> within = {});

struct StnSchedule {
  bool consistent = false;
  /// EST(v) = -d(v, origin); -kInfinity when v may be arbitrarily early.
  std::vector<Ticks> earliest;
  /// LST(v) = d(origin, v); kInfinity when v may be arbitrarily late.
  std::vector<Ticks> latest;
  /// When inconsistent: one negative cycle (the first one found, deterministically).
  NegativeCycle cycle;
};

/// Consistency and both schedules, with event 0 as the origin: one pass on the graph, one on
/// the reversed graph, and a cycle search among the events neither pass reached.
StnSchedule SolveSchedule(const DistanceGraph& graph);

struct StnSolveOptions {
  /// Report stn-inconsistent (with a note on every constraint of the cycle).
  bool report_inconsistency = true;
};

struct StnSolveResult {
  std::vector<TickConstraint> constraints;  // the bounds in ticks, in constraint order
  DistanceGraph graph;
  StnSchedule schedule;
};

/// Converts and solves \p stn (which must have at least one event and valid endpoints).
/// nullopt when a bound cannot be represented (after reporting it).
std::optional<StnSolveResult> SolveStn(const model::Stn& stn, const StnSolveOptions& options,
                                       DiagnosticEngine& diags);

/// Reports stn-inconsistent for \p cycle at its first constraint, with a note at every
/// constraint on it saying which bound takes part.
void ReportNegativeCycle(const model::Stn& stn, const NegativeCycle& cycle,
                         DiagnosticEngine& diags);

/// "t(b) - t(a) <= 4" or "t(b) - t(a) >= 3" for the bound behind \p edge (seconds).
std::string DescribeBound(const model::Stn& stn, const DistanceEdge& edge);

/// \p schedule of \p stn in seconds: the windows, or the cycle with each edge's bound described.
model::StnSolution StnSolutionOf(const model::Stn& stn, const StnSchedule& schedule);

}  // namespace tcc::plan
