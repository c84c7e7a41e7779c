// Simple temporal networks: events and interval constraints between their times (spec/stn.md).
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "tcc/support/source_loc.h"

namespace tcc::model {

/// Stands for an absent bound: min = -kStnUnbounded, max = +kStnUnbounded.
inline constexpr double kStnUnbounded = std::numeric_limits<double>::infinity();

/// A time point (the start or end of a step, the origin).
struct StnEvent {
  std::string name;
  SourceLoc loc;
};

/// min <= t(to) - t(from) <= max, in seconds. Either bound may be infinite (absent).
struct StnConstraint {
  int from = 0;
  int to = 0;
  double min = -kStnUnbounded;
  double max = kStnUnbounded;
  SourceLoc loc;      // the constraint as a whole
  SourceLoc min_loc;  // the lower bound's value (falls back to loc)
  SourceLoc max_loc;  // the upper bound's value (falls back to loc)
  /// What the constraint stands for, for messages: "duration of step 'insert_peg' (robot)".
  /// Empty: the constraint is described by its events alone.
  std::string origin;
};

/// events[0] is the origin, fixed at time 0. Constraint endpoints index into events.
struct Stn {
  std::vector<StnEvent> events;
  std::vector<StnConstraint> constraints;

  /// The index of the event named \p name, or -1 (linear; build a map for bulk lookups).
  int FindEvent(std::string_view name) const;
  /// Appends an event and returns its index.
  int AddEvent(std::string name, SourceLoc loc = {});
  /// Appends min <= t(to) - t(from) <= max and returns it for further details.
  StnConstraint& AddConstraint(int from, int to, double min, double max, std::string origin = {});
};

/// An edge of an STN's distance graph: t(to) - t(from) <= weight (seconds).
struct StnDistanceEdge {
  int from = 0;
  int to = 0;
  double weight = 0;
  int constraint = -1;  // the constraint behind the edge; -1 for a derived edge
  std::string bound;    // on a negative cycle: that constraint's bound, "t(b) - t(a) <= 4 s"
};

/// A cycle of negative total weight: its constraints cannot all hold.
struct StnCycle {
  std::vector<StnDistanceEdge> edges;  // edges[i].to == edges[i+1].from
  double weight = 0;
};

/// What solving an STN found (`tcc stn solve`), in seconds: both schedules, or a negative cycle.
struct StnSolution {
  bool consistent = false;
  /// Per event when consistent: the earliest and latest times (-inf / +inf when unbounded).
  std::vector<double> earliest, latest;
  StnCycle cycle;  // when inconsistent
};

/// The minimal dispatchable network of an STN: edges sorted by (from, to), at most one per
/// ordered pair of events.
struct DispatchableStn {
  std::vector<StnDistanceEdge> edges;
};

}  // namespace tcc::model
