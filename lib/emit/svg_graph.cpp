#include "tcc/emit/svg_graph.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "tcc/support/strings.h"
#include "tcc/support/text_escape.h"

namespace tcc::emit {

namespace {

constexpr double kNodeW = 150, kNodeH = 30, kGapX = 30, kGapY = 60, kMargin = 20;

std::string Num(double x) { return FormatFixed(x, 1); }

// Longest-path layers over the edges that go forward in a depth-first order (so cycles end).
std::vector<int> Layers(const SvgGraph& g) {
  size_t n = g.nodes.size();
  std::vector<std::vector<int>> out(n);
  for (const auto& [a, b] : g.edges) out[a].push_back(b);
  std::vector<int> state(n, 0), order;
  std::vector<std::pair<int, int>> forward;
  // Iterative DFS: back edges (to a node on the stack) are dropped.
  for (size_t s = 0; s < n; ++s) {
    if (state[s]) continue;
    std::vector<std::pair<int, size_t>> stack{{static_cast<int>(s), 0}};
    state[s] = 1;
    while (!stack.empty()) {
      auto& [v, i] = stack.back();
      if (i < out[v].size()) {
        int w = out[v][i++];
        if (state[w] == 1) continue;  // back edge
        forward.emplace_back(v, w);
        if (state[w] == 0) {
          state[w] = 1;
          stack.push_back({w, 0});
        }
      } else {
        state[v] = 2;
        order.push_back(v);
        stack.pop_back();
      }
    }
  }
  std::reverse(order.begin(), order.end());
  std::vector<int> layer(n, 0);
  std::vector<std::vector<int>> fwd(n);
  for (const auto& [a, b] : forward) fwd[a].push_back(b);
  for (int v : order) {
    for (int w : fwd[v]) layer[w] = std::max(layer[w], layer[v] + 1);
  }
  return layer;
}

}  // namespace

std::string GraphSvg(const SvgGraph& g) {
  size_t n = g.nodes.size();
  std::vector<double> x(n), y(n);
  double width = 2 * kMargin, height = 2 * kMargin;
  if (g.directed) {
    std::vector<int> layer = Layers(g);
    std::map<int, int> count;
    for (size_t v = 0; v < n; ++v) {
      int col = count[layer[v]]++;
      x[v] = kMargin + col * (kNodeW + kGapX) + kNodeW / 2;
      y[v] = kMargin + layer[v] * (kNodeH + kGapY) + kNodeH / 2;
    }
    for (const auto& [l, c] : count) {
      width = std::max(width, 2 * kMargin + c * (kNodeW + kGapX) - kGapX);
      height = std::max(height, 2 * kMargin + (l + 1) * (kNodeH + kGapY) - kGapY);
    }
  } else {
    double count = static_cast<double>(std::max<size_t>(n, 1));
    double r = std::max(80.0, count * (kNodeW * 0.6) / (2 * M_PI));
    for (size_t v = 0; v < n; ++v) {
      double a = 2 * M_PI * static_cast<double>(v) / count - M_PI / 2;
      x[v] = kMargin + kNodeW / 2 + r + r * std::cos(a);
      y[v] = kMargin + kNodeH / 2 + r + r * std::sin(a);
    }
    width = 2 * kMargin + kNodeW + 2 * r;
    height = 2 * kMargin + kNodeH + 2 * r;
  }
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Num(width) +
                  "\" height=\"" + Num(height) + "\" viewBox=\"0 0 " + Num(width) + " " +
                  Num(height) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  if (g.directed) {
    s += "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" "
         "markerWidth=\"7\" markerHeight=\"7\" "
         "orient=\"auto-start-reverse\"><path d=\"M 0 0 L 10 5 L 0 10 z\" "
         "fill=\"#555\"/></marker></defs>\n";
  }
  for (size_t e = 0; e < g.edges.size(); ++e) {
    auto [a, b] = g.edges[e];
    double x1 = x[a], y1 = y[a], x2 = x[b], y2 = y[b];
    if (g.directed) {  // from the bottom of the source to the top of the target
      y1 += y2 >= y1 ? kNodeH / 2 : -kNodeH / 2;
      y2 += y2 >= y[a] ? -kNodeH / 2 : kNodeH / 2;
    }
    s += "<line x1=\"" + Num(x1) + "\" y1=\"" + Num(y1) + "\" x2=\"" + Num(x2) + "\" y2=\"" +
         Num(y2) + "\" stroke=\"#555\"" + (g.directed ? " marker-end=\"url(#arrow)\"" : "") +
         "/>\n";
    if (e < g.edge_labels.size() && !g.edge_labels[e].empty()) {
      s += "<text x=\"" + Num((x1 + x2) / 2 + 4) + "\" y=\"" + Num((y1 + y2) / 2) +
           "\" fill=\"#333\">" + XmlEscape(g.edge_labels[e]) + "</text>\n";
    }
  }
  for (size_t v = 0; v < n; ++v) {
    s += "<rect x=\"" + Num(x[v] - kNodeW / 2) + "\" y=\"" + Num(y[v] - kNodeH / 2) +
         "\" width=\"" + Num(kNodeW) + "\" height=\"" + Num(kNodeH) +
         "\" rx=\"5\" fill=\"#eef3fb\" stroke=\"#36c\"/>\n";
    std::string label = g.nodes[v].size() > 24 ? g.nodes[v].substr(0, 23) + "…" : g.nodes[v];
    s += "<text x=\"" + Num(x[v]) + "\" y=\"" + Num(y[v] + 4) + "\" text-anchor=\"middle\">" +
         XmlEscape(label) + "</text>\n";
  }
  s += "</svg>\n";
  return s;
}

}  // namespace tcc::emit
