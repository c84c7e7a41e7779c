#include "fsm_check.h"

#include <map>
#include <set>

#include "tcc/support/strings.h"

namespace tcc::resolve {

bool CheckFsm(const std::vector<FsmNode>& nodes, const std::vector<FsmEdge>& edges,
              const FsmRules& rules, DiagnosticEngine& diags) {
  bool ok = true;
  std::map<std::string, const FsmNode*> by_name;
  std::vector<std::string> names;
  for (const FsmNode& n : nodes) {
    by_name[n.name] = &n;
    names.push_back(n.name);
  }
  std::map<std::string, std::vector<const FsmEdge*>> out, in;
  for (const FsmEdge& e : edges) {
    bool known = true;
    for (const std::string* end : {&e.from, &e.to}) {
      if (by_name.count(*end)) continue;
      known = false;
      std::string guess = ClosestMatch(*end, names);
      Diagnostic& d =
          diags.Report(DiagCode::kUnknownNode, e.loc,
                       rules.what + " has no node " + Quote(*end) +
                           (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
      if (!guess.empty()) d.fix = FixHint{e.loc, guess};
      ok = false;
    }
    if (!known) continue;
    out[e.from].push_back(&e);
    in[e.to].push_back(&e);
  }

  std::vector<const FsmNode*> initials;
  for (const FsmNode& n : nodes) {
    if (n.kind == FsmNode::Kind::kInitial) initials.push_back(&n);
  }
  const FsmNode* entry = nullptr;
  if (initials.empty() && rules.implicit_initial && !nodes.empty()) {
    entry = &nodes.front();
  } else if (initials.size() != 1) {
    SourceLoc at =
        initials.size() > 1 ? initials[1]->loc : (nodes.empty() ? SourceLoc{} : nodes.front().loc);
    Diagnostic& d = diags.Report(DiagCode::kInitialNode, at,
                                 rules.what + " has " + std::to_string(initials.size()) +
                                     " initial nodes; it needs exactly one");
    if (initials.size() > 1) d.notes.push_back({initials[0]->loc, "another initial node is here"});
    ok = false;
    if (!initials.empty()) entry = initials[0];
  } else {
    entry = initials[0];
  }

  for (const FsmNode& n : nodes) {
    const auto& exits = out[n.name];
    const auto& entries = in[n.name];
    switch (n.kind) {
      case FsmNode::Kind::kInitial:
        if (exits.size() != 1) {
          diags.Report(DiagCode::kInitialNode, n.loc,
                       "initial node " + Quote(n.name) + " of " + rules.what + " has " +
                           std::to_string(exits.size()) + " outgoing edges; it needs exactly one");
          ok = false;
        }
        if (!entries.empty()) {
          Diagnostic& d = diags.Report(
              DiagCode::kInitialNode, entries[0]->loc,
              "an edge leads into the initial node " + Quote(n.name) + " of " + rules.what);
          d.notes.push_back({n.loc, "the initial node"});
          ok = false;
        }
        break;
      case FsmNode::Kind::kFinal:
        if (!exits.empty()) {
          diags.Report(
              DiagCode::kFinalNodeExit, exits[0]->loc,
              "final node " + Quote(n.name) + " of " + rules.what + " has an outgoing edge");
          ok = false;
        }
        break;
      case FsmNode::Kind::kDecision: {
        int t = 0, f = 0, other = 0;
        for (const FsmEdge* e : exits) {
          if (e->label == "true")
            ++t;
          else if (e->label == "false")
            ++f;
          else
            ++other;
        }
        if (t != 1 || f != 1 || other != 0) {
          diags.Report(
              DiagCode::kDecisionExits, n.loc,
              "decision " + Quote(n.name) + " of " + rules.what + " has " + std::to_string(t) +
                  " true and " + std::to_string(f) + " false exit(s)" +
                  (other ? " and " + std::to_string(other) + " unconditional one(s)" : "") +
                  "; it needs exactly one of each ('then' and 'else')");
          ok = false;
        }
        break;
      }
      default: {
        std::set<std::string> labels;
        for (const FsmEdge* e : exits) {
          bool duplicate = !labels.insert(e->label).second;
          bool several = !rules.event_exits && exits.size() > 1;
          if (duplicate || (several && e != exits[0])) {
            Diagnostic& d = diags.Report(
                DiagCode::kMultipleExits, e->loc,
                Quote(n.name) + " in " + rules.what + " has more than one " +
                    (e->label.empty() ? std::string("exit") : "exit on " + Quote(e->label)) +
                    "; only decisions branch (add a decision node)");
            d.notes.push_back({exits[0]->loc, "the first exit"});
            ok = false;
            break;
          }
        }
        if (exits.empty()) {
          diags.Report(DiagCode::kNoExit, n.loc,
                       Quote(n.name) + " in " + rules.what +
                           " has no outgoing edge (end it with a final node)");
          ok = false;
        }
        break;
      }
    }
    if (rules.forbid_implicit_merge && n.kind != FsmNode::Kind::kMerge && entries.size() > 1) {
      Diagnostic& d = diags.Report(DiagCode::kImplicitMerge, entries[1]->loc,
                                   "two edges lead into " + Quote(n.name) + " in " + rules.what +
                                       "; join them with a node of kind merge");
      d.notes.push_back({entries[0]->loc, "the other edge"});
      ok = false;
    }
  }

  // Reachability from the entry.
  if (entry) {
    std::set<std::string> seen{entry->name};
    std::vector<std::string> stack{entry->name};
    while (!stack.empty()) {
      std::string n = stack.back();
      stack.pop_back();
      for (const FsmEdge* e : out[n]) {
        if (seen.insert(e->to).second) stack.push_back(e->to);
      }
    }
    for (const FsmNode& n : nodes) {
      if (!seen.count(n.name)) {
        diags.Report(DiagCode::kUnreachableNode, n.loc,
                     Quote(n.name) + " in " + rules.what + " can never be reached");
      }
    }
  }
  return ok;
}

}  // namespace tcc::resolve
