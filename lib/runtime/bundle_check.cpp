// Semantic checks of a bundle that has been read: names, references, FSM structure, skill
// configurations and run-time expressions. Also the entry point ReadBundle.
#include <algorithm>
#include <set>

#include "tcc/runtime/bundle_reader.h"
#include "tcc/runtime/skills.h"
#include "tcc/support/strings.h"

#include "bundle_read.h"
#include "scope.h"

namespace tcc::runtime {

namespace {

using model::Type;
using model::ValueKind;

bool IsReserved(std::string_view outcome) { return outcome == kAborted || outcome == kPreempted; }

// Constant values and shorthands against the type a configuration key wants.
bool ConstantFits(const model::Value& v, const Type& want) {
  if (want.Accepts(v.type)) return true;
  return v.type.poly && v.type.kind == want.kind;
}

class Checker {
 public:
  Checker(Bundle& b, const BundleReadOptions& options, DiagnosticEngine& diags)
      : b_(b), options_(options), r_(diags, kBundleStyle) {}

  void Run() {
    Unique(b_.parts, "part");
    Unique(b_.tools, "tool");
    Unique(b_.tasks, "task");
    Unique(b_.flow, "flow parameter");
    SymbolTable workflow_scope = ScopeTypes(b_, nullptr);
    for (Param& f : b_.flow) CheckParamValue(f, workflow_scope, nullptr);
    CheckWorkflow(workflow_scope);
    for (Task& t : b_.tasks) CheckTask(t);
  }

 private:
  template <typename T>
  void Unique(const std::vector<T>& items, const char* what) {
    std::map<std::string, const T*> seen;
    for (const T& item : items) {
      auto [it, inserted] = seen.emplace(item.name, &item);
      if (inserted || item.name.empty()) continue;
      Diagnostic& d = r_.Report(DiagCode::kBundleDuplicateName, item.loc,
                                std::string(what) + " " + Quote(item.name) + " is defined twice");
      d.notes.push_back({it->second->loc, "first defined here"});
    }
  }

  void UnknownName(DiagCode code, const SourceLoc& at, const std::string& what,
                   const std::string& name, const std::vector<std::string>& candidates,
                   const std::string& where = "") {
    std::string guess = ClosestMatch(name, candidates);
    r_.Report(code, at,
              "unknown " + what + " " + Quote(name) + (where.empty() ? "" : " in " + where) +
                  (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
  }

  template <typename T>
  static std::vector<std::string> Names(const std::vector<T>& items) {
    std::vector<std::string> n;
    for (const T& i : items) n.push_back(i.name);
    return n;
  }

  void CheckExpr(BValue& v, const SymbolTable& scope) {
    if (!v.is_expr() || v.expr_text.empty()) return;
    v.expr = CheckRuntimeExpr(v.expr_text, v.loc, v.type, scope, r_);
  }

  void CheckParamValue(Param& p, const SymbolTable& scope, const Task* task) {
    if (p.value) {
      CheckExpr(*p.value, scope);
      return;
    }
    if (!p.binding.empty() || !task) return;  // bound, or a flow parameter written at run time
    if (p.teach) {
      if (!options_.teach) {
        r_.Report(DiagCode::kTeachRequired, p.loc,
                  "parameter " + Quote(p.name) + " of task " + Quote(task->name) +
                      " has no value and is taught at run time; run with --teach");
      }
      return;
    }
    r_.Report(DiagCode::kBundleMissingField, p.loc,
              "parameter " + Quote(p.name) + " has no 'value', 'expr', 'binding' or 'teach'");
  }

  void CheckWorkflow(const SymbolTable& scope) {
    Workflow& w = b_.workflow;
    Unique(w.nodes, "workflow node");
    std::vector<std::string> names = Names(w.nodes);
    auto ref = [&](const std::string& to, const SourceLoc& at, const char* what) {
      if (!to.empty() && !w.FindNode(to))
        UnknownName(DiagCode::kBundleUnknownState, at, "workflow node", to, names, what);
    };
    if (!w.initial.empty() && !w.FindNode(w.initial))
      UnknownName(DiagCode::kBundleUnknownState, w.loc, "initial workflow node", w.initial, names);
    for (WorkflowNode& n : w.nodes) {
      ref(n.next, n.loc, "'next'");
      ref(n.then, n.loc, "'then'");
      ref(n.otherwise, n.loc, "'else'");
      for (const auto& [outcome, to] : n.on) ref(to, n.loc, "'on'");
      switch (n.kind) {
        case WorkflowNode::Kind::kTask:
          if (n.task.empty()) {
            r_.Report(DiagCode::kBundleMissingField, n.loc,
                      "task node " + Quote(n.name) + " has no 'task'");
          } else if (!b_.FindTask(n.task)) {
            UnknownName(DiagCode::kBundleUnknownReference, n.loc, "task", n.task, Names(b_.tasks));
          }
          break;
        case WorkflowNode::Kind::kDecision:
          if (n.condition.expr_text.empty() || n.then.empty() || n.otherwise.empty()) {
            r_.Report(DiagCode::kBundleMissingField, n.loc,
                      "decision node " + Quote(n.name) + " needs 'condition', 'then' and 'else'");
          }
          CheckExpr(n.condition, scope);
          break;
        case WorkflowNode::Kind::kFinal:
          if (n.outcome.empty()) n.outcome = "success";
          break;
        default:
          break;
      }
    }
  }

  void CheckTask(Task& t) {
    Unique(t.params, "parameter");
    std::vector<std::string> parts = Names(b_.parts);
    if (!t.part.empty() && !b_.FindPart(t.part))
      UnknownName(DiagCode::kBundleUnknownReference, t.loc, "part", t.part, parts);
    if (!t.target.empty() && !b_.FindPart(t.target))
      UnknownName(DiagCode::kBundleUnknownReference, t.loc, "part", t.target, parts);
    SymbolTable scope = ScopeTypes(b_, &t);
    for (Param& p : t.params) {
      if (!p.binding.empty() && !b_.FindFlow(p.binding)) {
        UnknownName(DiagCode::kBundleUnknownReference, p.loc, "flow parameter", p.binding,
                    Names(b_.flow));
      }
      CheckParamValue(p, scope, &t);
    }
    CheckFsm(t, t.fsm, scope);
  }

  // The configuration keys every transition into `state` configures (they need not be in the
  // state's own config).
  std::set<std::string> ConfiguredOnEntry(const Fsm& f, const State& s) {
    std::set<std::string> keys;
    bool first = true;
    if (f.initial == s.name) return keys;
    for (const Transition& t : f.transitions) {
      if (t.to != s.name) continue;
      std::set<std::string> these;
      for (const auto& [k, v] : t.configure) these.insert(k);
      if (first) {
        keys = these;
        first = false;
      } else {
        std::set<std::string> both;
        for (const std::string& k : keys) {
          if (these.count(k)) both.insert(k);
        }
        keys = both;
      }
    }
    return keys;
  }

  void CheckFsm(const Task& task, Fsm& f, const SymbolTable& scope) {
    Unique(f.states, "state");
    std::vector<std::string> names = Names(f.states);
    if (!f.initial.empty() && !f.FindState(f.initial))
      UnknownName(DiagCode::kBundleUnknownState, f.loc, "initial state", f.initial, names);
    for (State& s : f.states) CheckState(task, f, s, scope);
    std::map<std::pair<std::string, std::string>, const Transition*> seen;
    for (Transition& t : f.transitions) {
      const State* from = f.FindState(t.from);
      const State* to = f.FindState(t.to);
      if (!t.from.empty() && !from)
        UnknownName(DiagCode::kBundleUnknownState, t.loc, "state", t.from, names, "'from'");
      if (!t.to.empty() && !to)
        UnknownName(DiagCode::kBundleUnknownState, t.loc, "state", t.to, names, "'to'");
      auto [it, inserted] = seen.emplace(std::make_pair(t.from, t.on), &t);
      if (!inserted) {
        Diagnostic& d = r_.Report(DiagCode::kBundleDuplicateTransition, t.loc,
                                  "a second transition from " + Quote(t.from) + " on " +
                                      Quote(t.on) + "; which one runs is ambiguous");
        d.notes.push_back({it->second->loc, "the first one"});
      }
      if (from) CheckOutcome(*from, t);
      CheckCalls(t.calls);
      if (to) CheckConfig(task, *to, t.configure, scope, false);
    }
    CheckReachable(f);
  }

  void CheckOutcome(const State& from, const Transition& t) {
    if (from.kind == State::Kind::kFinal) {
      r_.Report(DiagCode::kBundleInvalidValue, t.loc,
                "final state " + Quote(from.name) + " has no outcomes to leave it on");
      return;
    }
    if (from.kind == State::Kind::kBlock || IsReserved(t.on)) return;
    std::vector<std::string> outcomes;
    if (from.kind == State::Kind::kDialog) outcomes = DialogChoices(from);
    if (const SkillInfo* info = FindAtomicSkill(from.skill)) {
      outcomes = info->outcomes;
      if (info->moves) outcomes.push_back("collision");
    }
    for (const Monitor& m : from.monitors) outcomes.push_back(m.event);
    for (const Condition& c : from.preconditions) outcomes.push_back(c.outcome);
    for (const Condition& c : from.postconditions) outcomes.push_back(c.outcome);
    std::vector<std::string> unique;
    for (const std::string& o : outcomes) {
      if (std::find(unique.begin(), unique.end(), o) == unique.end()) unique.push_back(o);
    }
    outcomes = unique;
    for (const std::string& o : outcomes) {
      if (o == t.on) return;
    }
    if (from.kind == State::Kind::kSkill && !FindAtomicSkill(from.skill)) return;
    std::string guess = ClosestMatch(t.on, outcomes);
    r_.Report(DiagCode::kBundleUnknownOutcome, t.loc,
              "state " + Quote(from.name) + " never ends on " + Quote(t.on) +
                  "; its outcomes are " + Join(outcomes, ", ") +
                  (guess.empty() ? "" : " (did you mean " + Quote(guess) + "?)"));
  }

  void CheckState(const Task& task, const Fsm& f, State& s, const SymbolTable& scope) {
    for (Monitor& m : s.monitors) {
      if (IsReserved(m.event)) {
        r_.Report(DiagCode::kBundleReservedOutcome, m.loc,
                  "monitor event " + Quote(m.event) +
                      " is a reserved outcome; every state has 'aborted' and 'preempted' already, "
                      "name the event after what it observes");
      }
      if (m.kind == Monitor::Kind::kCondition) CheckExpr(m.condition, scope);
    }
    for (Condition& c : s.preconditions) CheckExpr(c.expr, scope);
    for (Condition& c : s.postconditions) CheckExpr(c.expr, scope);
    CheckCalls(s.exit_calls);
    if (s.kind == State::Kind::kDialog) CheckDialog(s);
    if (s.kind == State::Kind::kBlock && s.fsm) {
      CheckFsm(task, *s.fsm, scope);
      return;
    }
    if (s.kind == State::Kind::kDecision || s.kind == State::Kind::kCommand) {
      // The bundle may hold them (tcc writes what the skill says); this runner has no
      // executor for them yet, and says so before anything moves.
      r_.Report(r_.style().invalid, s.loc,
                "state " + Quote(s.name) + " is a " + std::string(StateKindName(s.kind)) +
                    " state; tcc-run does not execute " + std::string(StateKindName(s.kind)) +
                    " states inside a skill yet");
      return;
    }
    if (s.kind != State::Kind::kSkill) return;
    const SkillInfo* info = FindAtomicSkill(s.skill);
    if (!info) {
      UnknownName(DiagCode::kBundleUnknownSkill, s.loc, "atomic skill", s.skill,
                  AtomicSkillNames());
      return;
    }
    if (!b_.implements.empty() &&
        std::find(b_.implements.begin(), b_.implements.end(), s.skill) == b_.implements.end()) {
      r_.Report(DiagCode::kBundleUnknownSkill, s.loc,
                "controller profile " + Quote(b_.controller_profile) +
                    " does not implement atomic skill " + Quote(s.skill));
    }
    std::set<std::string> on_entry = ConfiguredOnEntry(f, s);
    for (const ConfigKey& k : info->config) {
      if (k.required && !s.config.count(k.name) && !on_entry.count(k.name)) {
        r_.Report(DiagCode::kBundleMissingConfig, s.loc,
                  "state " + Quote(s.name) + " (" + s.skill + ") has no configuration value " +
                      Quote(k.name) + " (" + k.summary + ")");
      }
    }
    CheckConfig(task, s, s.config, scope, true);
    bool force = s.skill == "cylinder_insert" || s.skill == "press" || s.skill == "screw_in";
    bool has_timeout = s.config.count("timeout") > 0;
    for (const Monitor& m : s.monitors) has_timeout |= m.kind == Monitor::Kind::kTimeout;
    if (force && !has_timeout) {
      r_.Report(DiagCode::kBundleStateNeverEnds, s.loc,
                "state " + Quote(s.name) + " (" + s.skill +
                    ") has no timeout; if it jams nothing ends it but --max-time");
    }
  }

  void CheckConfig(const Task& task, const State& s, Config& config, const SymbolTable& scope,
                   bool own) {
    const SkillInfo* info = FindAtomicSkill(s.skill);
    if (s.kind != State::Kind::kSkill || !info) return;
    std::vector<std::string> keys;
    for (const ConfigKey& k : info->config) keys.push_back(k.name);
    for (auto& [key, v] : config) {
      const ConfigKey* k = info->FindKey(key);
      if (!k) {
        std::string guess = ClosestMatch(key, keys);
        r_.Report(DiagCode::kBundleUnknownKey, v.loc,
                  std::string(own ? "" : "configure: ") + s.skill + " has no configuration value " +
                      Quote(key) + (guess.empty() ? "" : "; did you mean " + Quote(guess) + "?"));
        continue;
      }
      if (v.is_expr()) {
        v.type = k->type;
        CheckExpr(v, scope);
        continue;
      }
      if (!ConstantFits(*v.constant, k->type)) {
        r_.Report(DiagCode::kBundleInvalidValue, v.loc,
                  Quote(key) + " must be " + WithArticle(k->type.ToString()) + ", not " +
                      WithArticle(v.constant->type.ToString()));
        continue;
      }
      CheckConstant(task, s, key, v);
    }
  }

  void CheckConstant(const Task& task, const State& s, const std::string& key, const BValue& v) {
    const std::string& str = v.constant->str;
    if (s.skill == "gripper" && key == "action" && str != "open" && str != "close") {
      r_.Report(DiagCode::kBundleInvalidValue, v.loc,
                "gripper action must be open or close, not " + Quote(str));
    } else if (s.skill == "recognize" && key == "part" && !b_.FindPart(str)) {
      UnknownName(DiagCode::kBundleUnknownReference, v.loc, "part", str, Names(b_.parts));
    } else if (s.skill == "recognize" && key == "result" && !task.FindParam(str)) {
      UnknownName(DiagCode::kBundleUnknownReference, v.loc, "task parameter", str,
                  Names(task.params));
    } else if (s.skill == "tool_change" && key == "tool" && !b_.FindTool(str)) {
      UnknownName(DiagCode::kBundleUnknownReference, v.loc, "tool", str, Names(b_.tools));
    }
  }

  // A dialog's answers are dialog outcomes, and its default one of them.
  void CheckDialog(const State& s) {
    const std::vector<std::string>& all = DialogOutcomes();
    for (const std::string& c : s.choices) {
      if (std::find(all.begin(), all.end(), c) == all.end()) {
        r_.Report(DiagCode::kBundleInvalidValue, s.loc,
                  "dialog " + Quote(s.name) + " offers " + Quote(c) + "; a dialog's answers are " +
                      Join(all, ", "));
      }
    }
    std::vector<std::string> choices = DialogChoices(s);
    if (!s.dialog_default.empty() &&
        std::find(choices.begin(), choices.end(), s.dialog_default) == choices.end()) {
      r_.Report(DiagCode::kBundleInvalidValue, s.loc,
                "the default answer " + Quote(s.dialog_default) + " of dialog " + Quote(s.name) +
                    " is not one of its choices " + Join(choices, ", "));
    }
  }

  void CheckCalls(const std::vector<Call>& calls) {
    for (const Call& c : calls) {
      if (c.call == "gripper") {
        auto a = c.args.find("action");
        if (a == c.args.end() || (a->second.text != "open" && a->second.text != "close")) {
          r_.Report(DiagCode::kBundleInvalidValue, c.loc,
                    "a gripper call needs args.action open or close");
        }
      } else if (c.call == "retract") {
        auto a = c.args.find("distance");
        if (a == c.args.end() || !a->second.is_number || a->second.number <= 0 ||
            a->second.number > 0.5) {
          r_.Report(DiagCode::kBundleInvalidValue, c.loc,
                    "a retract call needs args.distance, a number of metres in (0, 0.5]");
        }
      } else if (c.call == "tool") {
        auto a = c.args.find("tool");
        if (a == c.args.end()) {
          r_.Report(DiagCode::kBundleMissingField, c.loc, "a tool call needs args.tool");
        } else if (!b_.FindTool(a->second.text)) {
          UnknownName(DiagCode::kBundleUnknownReference, c.loc, "tool", a->second.text,
                      Names(b_.tools));
        }
      }
    }
  }

  void CheckReachable(const Fsm& f) {
    if (!f.FindState(f.initial)) return;
    std::set<std::string> seen = {f.initial};
    std::vector<std::string> todo = {f.initial};
    while (!todo.empty()) {
      std::string s = todo.back();
      todo.pop_back();
      for (const Transition& t : f.transitions) {
        if (t.from == s && seen.insert(t.to).second) todo.push_back(t.to);
      }
    }
    for (const State& s : f.states) {
      if (!seen.count(s.name)) {
        r_.Report(DiagCode::kBundleUnreachableState, s.loc,
                  "no transition leads to state " + Quote(s.name) + " from " + Quote(f.initial));
      }
    }
  }

  Bundle& b_;
  const BundleReadOptions& options_;
  Reader r_;
};

}  // namespace

std::optional<Bundle> ReadBundle(const model::Node& root, const BundleReadOptions& options,
                                 DiagnosticEngine& diags) {
  size_t errors_before = diags.error_count();
  Bundle b;
  BundleReader reader(diags);
  reader.Top(root, &b);
  if (diags.error_count() == errors_before && root.is_mapping() && root.Find("bundle")) {
    Checker(b, options, diags).Run();
  }
  if (diags.error_count() != errors_before || diags.has_fatal()) return std::nullopt;
  return b;
}

}  // namespace tcc::runtime
