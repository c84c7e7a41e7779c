// Small, deterministic SVG drawings of graphs for the HTML report (no graphviz at compile time):
// directed graphs in layers by longest path, undirected ones on a circle.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace tcc::emit {

struct SvgGraph {
  std::vector<std::string> nodes;          // labels
  std::vector<std::pair<int, int>> edges;  // node indices
  std::vector<std::string> edge_labels;    // optional, one per edge
  bool directed = true;
};

/// A layered drawing (directed) or a circle (undirected). Cycles are drawn too: a node's layer
/// is its longest path from a source over the edges that do not close a cycle.
std::string GraphSvg(const SvgGraph& graph);

}  // namespace tcc::emit
