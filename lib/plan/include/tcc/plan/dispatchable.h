// The minimal dispatchable network (Muscettola, Morris & Tsamardinos, KR 1998) and dispatch.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "tcc/model/stn.h"
#include "tcc/plan/apsp.h"
#include "tcc/plan/distance_graph.h"

namespace tcc::plan {

/// A distance graph that can be executed by local propagation alone: dispatching any enabled
/// event inside its window and updating only its neighbours' windows never fails.
struct DispatchableNetwork {
  int event_count = 0;
  /// Edges (constraint = -1) sorted by (from, to); at most one per ordered pair.
  std::vector<DistanceEdge> edges;
  /// The leader of each event's rigid component (events whose distance is fixed:
  /// d(i, j) + d(j, i) == 0): its earliest member, the lowest-numbered among simultaneous ones.
  /// Only leaders have edges to other components; the others hang off them in a chain.
  std::vector<int> leader;
  /// The member before each event in its component's chain (ordered by time), or -1. A member
  /// executes after its predecessor, at the time the chain fixes.
  std::vector<int> follows;
};

/// From the all-pairs distances of a consistent network: rigid components become chains
/// hanging off their leaders, and of the edges between leaders those dominated by a triangle
/// (non-negative A->C by non-negative B->C, negative A->C by negative A->B, when
/// d(A,B) + d(B,C) == d(A,C)) are dropped. O(n^3).
DispatchableNetwork MinimalDispatchableNetwork(const DistanceMatrix& apsp);

/// Floyd–Warshall, then the above; nullopt when the network is inconsistent.
std::optional<DispatchableNetwork> MinimalDispatchableNetwork(const DistanceGraph& graph);

/// \p network's edges in seconds (what `tcc stn solve --dispatchable` prints).
model::DispatchableStn DispatchableStnOf(const DispatchableNetwork& network);

struct TimeWindow {
  Ticks lower = -kInfinity;
  Ticks upper = kInfinity;
};

/// Executes a dispatchable network event by event (the DISPATCH algorithm of the same paper):
/// an event is enabled when every event it must follow (the targets of its negative edges, and
/// its predecessor in a rigid chain) has executed; executing it at t narrows its neighbours'
/// windows only.
class Dispatcher {
 public:
  explicit Dispatcher(const DispatchableNetwork& network);

  bool IsEnabled(int v) const;
  bool executed(int v) const { return time_[v] != kInfinity; }
  /// When v executed (kInfinity if it has not).
  Ticks time(int v) const { return time_[v]; }
  const TimeWindow& window(int v) const { return window_[v]; }
  /// The time of the latest execution (-kInfinity before the first).
  Ticks now() const { return now_; }
  size_t executed_count() const { return executed_count_; }

  /// Executes v at t. False, changing nothing, when v is executed or not enabled, or t lies
  /// outside v's window or before now().
  bool Execute(int v, Ticks t);

 private:
  bool MustFollow(const DistanceEdge& e) const;

  const DispatchableNetwork& network_;
  std::vector<size_t> out_begin_;  // network_.edges grouped by from (already sorted)
  std::vector<DistanceEdge> in_;   // the edges grouped by to
  std::vector<size_t> in_begin_;
  std::vector<int> waiting_;  // per event: unexecuted events it must follow
  std::vector<Ticks> time_;
  std::vector<TimeWindow> window_;
  Ticks now_ = -kInfinity;
  size_t executed_count_ = 0;
};

struct GreedyDispatchOptions {
  /// 0: every event as early as possible. Otherwise a seeded random choice of the enabled
  /// event and of its time inside the allowed window (at most `max_wait` after now).
  uint64_t seed = 0;
  Ticks max_wait = 100 * kTicksPerSecond;
};

/// Dispatches every event, the origin first at time 0, always before the earliest deadline of
/// the enabled events. Returns the execution times, or nullopt if dispatch got stuck (which
/// a dispatchable network of a consistent STN never does; tests rely on that).
std::optional<std::vector<Ticks>> DispatchGreedily(const DispatchableNetwork& network,
                                                   const GreedyDispatchOptions& options = {});

}  // namespace tcc::plan
