// FIFO Bellman–Ford with Tarjan's subtree disassembly, and negative-cycle extraction.
#include <algorithm>

#include "tcc/plan/stn_solver.h"

namespace tcc::plan {

std::vector<int> NegativeCycle::Events() const {
  std::vector<int> out;
  out.reserve(edges.size());
  for (const DistanceEdge& e : edges) out.push_back(e.from);
  return out;
}

namespace {

// The shortest-path tree is kept as a preorder thread (a doubly linked list with a sentinel)
// plus depths, so the subtree of v is v followed by the run of nodes deeper than v. Invariant:
// every node in the tree has label == parent's label + edge weight, so labels are lengths of
// simple paths and never overflow (ConvertStn bounds their sum).
class SubtreeBellmanFord {
 public:
  SubtreeBellmanFord(const DistanceGraph& graph, SearchDirection direction,
                     std::span<const char> within)
      : graph_(graph),
        reverse_(direction == SearchDirection::kReverse),
        within_(within),
        n_(graph.event_count()),
        label_(n_, kInfinity),
        parent_(n_, -1),
        parent_edge_(n_, nullptr),
        next_(n_ + 1),
        prev_(n_ + 1),
        depth_(n_ + 1, 0),
        in_tree_(n_, 0),
        queued_(n_, 0),
        queue_(std::max(n_, 1)) {
    head_ = n_;
    next_[head_] = prev_[head_] = head_;
    depth_[head_] = -1;  // shallower than every root, so subtree scans stop at the sentinel
  }

  void AddSource(int v) {
    label_[v] = 0;
    depth_[v] = 0;
    in_tree_[v] = 1;
    InsertAfter(prev_[head_], v);  // append: roots follow each other in the thread
    Push(v);
  }

  std::optional<NegativeCycle> Run() {
    while (count_ > 0) {
      int u = Pop();
      if (!in_tree_[u]) continue;  // detached: its label is stale and will be improved again
      std::span<const DistanceEdge> edges = reverse_ ? graph_.In(u) : graph_.Out(u);
      for (const DistanceEdge& e : edges) {
        int v = reverse_ ? e.from : e.to;
        if (!within_.empty() && !within_[v]) continue;
        Ticks candidate = label_[u] + e.weight;
        if (candidate >= label_[v]) continue;
        if (in_tree_[v] && Detach(v, u)) return ExtractCycle(u, v, e);
        label_[v] = candidate;
        parent_[v] = u;
        parent_edge_[v] = &e;
        depth_[v] = depth_[u] + 1;
        in_tree_[v] = 1;
        InsertAfter(u, v);
        if (!queued_[v]) Push(v);
      }
    }
    return std::nullopt;
  }

  std::vector<Ticks> TakeLabels() { return std::move(label_); }

 private:
  void InsertAfter(int at, int v) {
    next_[v] = next_[at];
    prev_[v] = at;
    prev_[next_[at]] = v;
    next_[at] = v;
  }

  // Removes v's subtree from the tree; true (and nothing is changed) if u lies in it, which
  // means the edge u->v closes a cycle of negative weight.
  bool Detach(int v, int u) {
    if (v == u) return true;
    int end = next_[v];
    while (depth_[end] > depth_[v]) {
      if (end == u) return true;
      end = next_[end];
    }
    for (int x = v; x != end; x = next_[x]) in_tree_[x] = 0;
    int before = prev_[v];
    next_[before] = end;
    prev_[end] = before;
    return false;
  }

  NegativeCycle ExtractCycle(int u, int v, const DistanceEdge& closing) {
    NegativeCycle cycle;
    cycle.edges.push_back(closing);
    for (int x = u; x != v; x = parent_[x]) cycle.edges.push_back(*parent_edge_[x]);
    // Collected against the search direction; the graph's orientation is the reverse of that
    // for a forward search and the same for a reverse search.
    if (!reverse_) std::reverse(cycle.edges.begin(), cycle.edges.end());
    auto lowest = std::min_element(
        cycle.edges.begin(), cycle.edges.end(),
        [](const DistanceEdge& a, const DistanceEdge& b) { return a.from < b.from; });
    std::rotate(cycle.edges.begin(), lowest, cycle.edges.end());
    for (const DistanceEdge& e : cycle.edges) cycle.weight += e.weight;
    return cycle;
  }

  // A ring buffer of at most n events (queued_ keeps each in it once); it wraps by comparison,
  // not by a division on every push and pop.
  void Push(int v) {
    queued_[v] = 1;
    size_t at = first_ + count_;
    if (at >= queue_.size()) at -= queue_.size();
    queue_[at] = v;
    ++count_;
  }

  int Pop() {
    int v = queue_[first_];
    if (++first_ == queue_.size()) first_ = 0;
    --count_;
    queued_[v] = 0;
    return v;
  }

  const DistanceGraph& graph_;
  bool reverse_;
  std::span<const char> within_;
  int n_;
  std::vector<Ticks> label_;
  std::vector<int> parent_;
  std::vector<const DistanceEdge*> parent_edge_;
  std::vector<int> next_, prev_, depth_;
  std::vector<char> in_tree_, queued_;
  std::vector<int> queue_;
  size_t first_ = 0, count_ = 0;
  int head_ = 0;
};

}  // namespace

ShortestPaths BellmanFord(const DistanceGraph& graph, int source, SearchDirection direction) {
  SubtreeBellmanFord solver(graph, direction, {});
  solver.AddSource(source);
  ShortestPaths out;
  out.cycle = solver.Run();
  out.distance = solver.TakeLabels();
  return out;
}

std::optional<NegativeCycle> FindNegativeCycle(const DistanceGraph& graph,
                                               std::span<const char> within) {
  SubtreeBellmanFord solver(graph, SearchDirection::kForward, within);
  for (int v = 0; v < graph.event_count(); ++v) {
    if (within.empty() || within[v]) solver.AddSource(v);
  }
  return solver.Run();
}

}  // namespace tcc::plan
