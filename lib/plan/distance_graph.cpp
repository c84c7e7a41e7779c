// Building the distance graph of an STN and converting its bounds to exact ticks.
#include "tcc/plan/distance_graph.h"

#include <cmath>

#include "tcc/support/strings.h"

namespace tcc::plan {

namespace {

// Calls fn on the distance edges of \p constraints in constraint order (each one's upper
// bound, then its lower bound).
template <typename Fn>
void ForEachEdge(std::span<const TickConstraint> constraints, Fn fn) {
  for (size_t i = 0; i < constraints.size(); ++i) {
    const TickConstraint& c = constraints[i];
    int index = static_cast<int>(i);
    if (c.max != kInfinity) fn(DistanceEdge{c.from, c.to, c.max, index, true});
    if (c.min != -kInfinity) fn(DistanceEdge{c.to, c.from, -c.min, index, false});
  }
}

// Counting sort of the edges by one endpoint: stable, so constraint order is kept per event.
// The edges are generated again for each pass rather than kept in a list of their own.
void GroupBy(std::span<const TickConstraint> constraints, int n, bool by_from,
             std::vector<DistanceEdge>* grouped, std::vector<size_t>* begin) {
  begin->assign(static_cast<size_t>(n) + 1, 0);
  ForEachEdge(constraints,
              [&](const DistanceEdge& e) { ++(*begin)[(by_from ? e.from : e.to) + 1]; });
  for (int v = 0; v < n; ++v) (*begin)[v + 1] += (*begin)[v];
  std::vector<size_t> next(begin->begin(), begin->end() - 1);
  grouped->resize(begin->back());
  ForEachEdge(constraints,
              [&](const DistanceEdge& e) { (*grouped)[next[by_from ? e.from : e.to]++] = e; });
}

}  // namespace

DistanceGraph::DistanceGraph(int event_count, std::span<const TickConstraint> constraints)
    : event_count_(event_count) {
  GroupBy(constraints, event_count, /*by_from=*/true, &edges_, &out_begin_);
  GroupBy(constraints, event_count, /*by_from=*/false, &reversed_, &in_begin_);
}

std::span<const DistanceEdge> DistanceGraph::Out(int v) const {
  return {edges_.data() + out_begin_[v], edges_.data() + out_begin_[v + 1]};
}

std::span<const DistanceEdge> DistanceGraph::In(int v) const {
  return {reversed_.data() + in_begin_[v], reversed_.data() + in_begin_[v + 1]};
}

namespace {

bool ConvertBound(const model::StnConstraint& c, double seconds, const SourceLoc& loc,
                  const char* which, Ticks* ticks, DiagnosticEngine& diags) {
  const SourceLoc& where = loc.valid() ? loc : c.loc;
  bool lower = which[1] == 'i';  // "min"
  switch (SecondsToTicks(seconds, ticks)) {
    case TickConversion::kExact:
      // An infinite bound means "absent" only on its own side: min = +inf is unsatisfiable.
      if (*ticks == (lower ? kInfinity : -kInfinity)) break;
      return true;
    case TickConversion::kRounded:
      diags.Report(DiagCode::kStnBoundRounded, where,
                   std::string(which) + " " + FormatDouble(seconds) +
                       " s is not a whole number of microseconds; it is rounded to " +
                       FormatDouble(TicksToSeconds(*ticks)) + " s");
      return true;
    case TickConversion::kOutOfRange:
      break;
  }
  diags.Report(DiagCode::kStnTimeOutOfRange, where,
               std::string(which) + " " + FormatDouble(seconds) +
                   " s is outside the range of exact STN times (at most about 2.3e12 s, "
                   "73,000 years, in absolute value)");
  return false;
}

}  // namespace

std::optional<std::vector<TickConstraint>> ConvertStn(const model::Stn& stn,
                                                      DiagnosticEngine& diags) {
  std::vector<TickConstraint> out;
  out.reserve(stn.constraints.size());
  bool ok = true;
  // Every path length is a sum of distinct edge weights, so bounding the sum of all of them
  // bounds every intermediate value of the solvers.
  Ticks total = 0;
  bool total_reported = false;
  for (const model::StnConstraint& c : stn.constraints) {
    TickConstraint t{c.from, c.to, -kInfinity, kInfinity};
    bool min_ok = ConvertBound(c, c.min, c.min_loc, "min", &t.min, diags);
    bool max_ok = ConvertBound(c, c.max, c.max_loc, "max", &t.max, diags);
    if (!min_ok || !max_ok) {
      ok = false;
      continue;
    }
    for (Ticks b : {t.min, t.max}) {
      if (!IsFinite(b)) continue;
      Ticks magnitude = b < 0 ? -b : b;
      if (total > kMaxTotalTicks - magnitude) {
        if (!total_reported) {
          diags.Report(DiagCode::kStnTimeOutOfRange, c.loc,
                       "the bounds of this network sum to more than about 2.3e12 s in "
                       "absolute value, beyond exact STN arithmetic");
        }
        total_reported = true;
        ok = false;
      } else {
        total += magnitude;
      }
    }
    out.push_back(t);
  }
  if (!ok) return std::nullopt;
  return out;
}

}  // namespace tcc::plan
