// Structural checks shared by skills and workflows: the teachingPlugin's pre-run validity list
// (one initial node with one exit and no entry, finals without exits, decisions with one true
// and one false exit, single exits elsewhere, no implicit merges) plus unknown targets and
// unreachable nodes.
#pragma once

#include <string>
#include <vector>

#include "tcc/support/diagnostic_engine.h"

namespace tcc::resolve {

struct FsmNode {
  std::string name;
  SourceLoc loc;
  enum class Kind { kInitial, kFinal, kDecision, kMerge, kOther } kind = Kind::kOther;
};

struct FsmEdge {
  std::string from, to;
  std::string label;  // "" (default exit), "true", "false", or an event
  SourceLoc loc;
};

struct FsmRules {
  std::string what;               // "skill 'grasp_and_insert'", "workflow 'main'"
  bool implicit_initial = false;  // no initial node: the first node is the entry
  bool event_exits = false;       // other nodes may have one exit per distinct event
  bool forbid_implicit_merge = false;
};

/// Reports every structural problem; returns false when an error was reported.
bool CheckFsm(const std::vector<FsmNode>& nodes, const std::vector<FsmEdge>& edges,
              const FsmRules& rules, DiagnosticEngine& diags);

}  // namespace tcc::resolve
