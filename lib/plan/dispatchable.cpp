// The minimal dispatchable network: rigid components as chains, dominated edges removed.
#include "tcc/plan/dispatchable.h"

#include <algorithm>

namespace tcc::plan {

namespace {

// i and j are rigidly tied when the minimal network fixes t(j) - t(i).
bool Rigid(const DistanceMatrix& d, int i, int j) {
  return d(i, j) != kInfinity && d(j, i) != kInfinity && d(i, j) + d(j, i) == 0;
}

// The triangle rules on the APSP graph: A->C is implied by dispatching through B.
bool Dominated(const DistanceMatrix& d, const std::vector<int>& leaders, int a, int c) {
  Ticks ac = d(a, c);
  for (int b : leaders) {
    if (b == a || b == c) continue;
    Ticks ab = d(a, b), bc = d(b, c);
    if (ab == kInfinity || bc == kInfinity || ab + bc != ac) continue;
    if (ac >= 0 ? bc >= 0 : ab < 0) return true;
  }
  return false;
}

}  // namespace

DispatchableNetwork MinimalDispatchableNetwork(const DistanceMatrix& d) {
  int n = d.size();
  DispatchableNetwork out;
  out.event_count = n;
  out.leader.assign(n, -1);
  out.follows.assign(n, -1);
  std::vector<int> leaders;
  std::vector<char> grouped(n, 0);
  for (int i = 0; i < n; ++i) {
    if (grouped[i]) continue;
    std::vector<int> group{i};
    grouped[i] = 1;
    for (int j = i + 1; j < n; ++j) {
      if (!grouped[j] && Rigid(d, i, j)) {
        grouped[j] = 1;
        group.push_back(j);
      }
    }
    // The chain runs in time order (offsets from i are exact), so every member waits for the
    // one before it and the leader is the earliest: no member can run ahead of the window
    // its leader's constraints impose. Two rigid edges per neighbour pair replace k(k-1).
    std::stable_sort(group.begin(), group.end(), [&](int x, int y) { return d(i, x) < d(i, y); });
    leaders.push_back(group.front());
    for (size_t k = 0; k < group.size(); ++k) {
      out.leader[group[k]] = group.front();
      if (k == 0) continue;
      int a = group[k - 1], b = group[k];
      out.follows[b] = a;
      out.edges.push_back({a, b, d(a, b), -1, true});
      out.edges.push_back({b, a, d(b, a), -1, true});
    }
  }
  for (int a : leaders) {
    for (int c : leaders) {
      if (a == c || d(a, c) == kInfinity || Dominated(d, leaders, a, c)) continue;
      out.edges.push_back({a, c, d(a, c), -1, true});
    }
  }
  std::sort(out.edges.begin(), out.edges.end(), [](const DistanceEdge& x, const DistanceEdge& y) {
    return x.from != y.from ? x.from < y.from : x.to < y.to;
  });
  return out;
}

std::optional<DispatchableNetwork> MinimalDispatchableNetwork(const DistanceGraph& graph) {
  std::optional<DistanceMatrix> apsp = FloydWarshall(graph);
  if (!apsp) return std::nullopt;
  return MinimalDispatchableNetwork(*apsp);
}

model::DispatchableStn DispatchableStnOf(const DispatchableNetwork& network) {
  model::DispatchableStn out;
  for (const DistanceEdge& e : network.edges)
    out.edges.push_back({e.from, e.to, TicksToSeconds(e.weight), e.constraint, {}});
  return out;
}

}  // namespace tcc::plan
