#include "tcc/emit/fsm_dot.h"

#include "tcc/support/text_escape.h"

namespace tcc::emit {

std::string WorkflowDot(const std::string& name, const model::FlatWorkflow& wf,
                        const std::vector<std::string>& order) {
  std::string out =
      "digraph " + DotQuote(name + " workflow") +
      " {\n  rankdir=TB;\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n";
  out += "  \"(start)\" [shape=circle, label=\"\", width=0.25, style=filled, fillcolor=black];\n";
  if (!wf.present) {
    std::string prev = "(start)";
    for (const std::string& n : order) {
      out += "  " + DotQuote(n) + ";\n  " + DotQuote(prev) + " -> " + DotQuote(n) + ";\n";
      prev = n;
    }
    out +=
        "  \"(end)\" [shape=doublecircle, label=\"\", width=0.2, style=filled, fillcolor=black];\n";
    out += "  " + DotQuote(prev) + " -> \"(end)\";\n}\n";
    return out;
  }
  for (const model::FlatNode& n : wf.nodes) {
    switch (n.kind) {
      case model::FlatNode::Kind::kTask:
        out += "  " + DotQuote(n.name) + ";\n";
        break;
      case model::FlatNode::Kind::kDecision:
        out += "  " + DotQuote(n.name) +
               " [shape=diamond, style=\"\", label=" + DotQuote(n.condition) + "];\n";
        break;
      case model::FlatNode::Kind::kMerge:
        out += "  " + DotQuote(n.name) + " [shape=diamond, style=\"\", label=\"\"];\n";
        break;
      case model::FlatNode::Kind::kFinal:
        out +=
            "  " + DotQuote(n.name) + " [shape=doublecircle, label=" + DotQuote(n.outcome) + "];\n";
        break;
    }
  }
  if (!wf.initial.empty()) out += "  \"(start)\" -> " + DotQuote(wf.initial) + ";\n";
  for (const model::FlatNode& n : wf.nodes) {
    if (!n.next.empty()) out += "  " + DotQuote(n.name) + " -> " + DotQuote(n.next) + ";\n";
    if (!n.then_node.empty())
      out += "  " + DotQuote(n.name) + " -> " + DotQuote(n.then_node) + " [label=\"true\"];\n";
    if (!n.else_node.empty())
      out += "  " + DotQuote(n.name) + " -> " + DotQuote(n.else_node) + " [label=\"false\"];\n";
  }
  return out + "}\n";
}

std::string SkillDot(const model::Skill& skill) {
  std::string out =
      "digraph " + DotQuote(skill.name) +
      " {\n  rankdir=TB;\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n";
  std::string initial;
  for (const model::SkillNode& n : skill.nodes) {
    if (n.kind == model::SkillNode::Kind::kInitial) initial = n.name;
  }
  if (initial.empty() && !skill.nodes.empty()) {
    out += "  \"(start)\" [shape=circle, label=\"\", width=0.25, style=filled, fillcolor=black];\n";
    out += "  \"(start)\" -> " + DotQuote(skill.nodes.front().name) + ";\n";
  }
  for (const model::SkillNode& n : skill.nodes) {
    switch (n.kind) {
      case model::SkillNode::Kind::kCall:
        out += "  " + DotQuote(n.name) + " [label=" + DotQuote(n.name + "\n" + n.call) + "];\n";
        break;
      case model::SkillNode::Kind::kFinal:
        out +=
            "  " + DotQuote(n.name) + " [shape=doublecircle, label=" + DotQuote(n.outcome) + "];\n";
        break;
      case model::SkillNode::Kind::kDecision:
        out += "  " + DotQuote(n.name) +
               " [shape=diamond, style=\"\", label=" + DotQuote(n.condition.text) + "];\n";
        break;
      case model::SkillNode::Kind::kMerge:
        out += "  " + DotQuote(n.name) + " [shape=diamond, style=\"\", label=\"\"];\n";
        break;
      case model::SkillNode::Kind::kInitial:
        out += "  " + DotQuote(n.name) +
               " [shape=circle, label=\"\", width=0.25, style=filled, fillcolor=black];\n";
        break;
    }
  }
  for (const model::SkillTransition& t : skill.transitions) {
    std::string label = t.on.empty() ? "" : "e_" + t.on;
    for (const auto& c : t.calls) {
      std::string args;
      for (const auto& a : c.args) args += (args.empty() ? "" : ", ") + a.value.text;
      label += "\n/ " + c.call + "(" + args + ")";
    }
    out += "  " + DotQuote(t.from) + " -> " + DotQuote(t.to);
    if (!label.empty()) out += " [label=" + DotQuote(label) + "]";
    out += ";\n";
  }
  return out + "}\n";
}

}  // namespace tcc::emit
